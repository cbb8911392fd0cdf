#!/usr/bin/env bash
# coral.mpe from Python vs MPE2 (issue 17), called by bench/run with the build folder:
#   bash bench/run.d/python_bindings.sh BUILD [MPE2_PYTHONPATH]
# parallel_env (dicts) of MPE2 and of coral.mpe, and coral.mpe's vector_env at E = 1, 64, 1024,
# at N = 3 and 8, interleaved, best of REPEATS (default 3) runs of PY_SECONDS (default 2) each:
# agent-steps per second and the ratios to MPE2 (bench/python_bindings.py). MPE2 runs only when a
# PYTHONPATH reaching MPE2's, PettingZoo's and Gymnasium's sources is given (second argument or
# MPE2_PATH; see tools/mpe2_check.py); nothing of MPE2 is in this repository.
set -euo pipefail
build="${1:-build}"
mpe2_path="${2:-${MPE2_PATH:-}}"
here="$(cd "$(dirname "$0")/.." && pwd)"
echo "## Python bindings: coral.mpe from a Python loop vs MPE2"
echo
/usr/bin/python3 "$here/python_bindings.py" --build "$build" --mpe2 "$mpe2_path" \
  --seconds "${PY_SECONDS:-2}" --repeats "${REPEATS:-3}"
