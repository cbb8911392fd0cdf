#!/usr/bin/env bash
# MPE simple_spread_v3 speed, called by bench/run with the build folder:
#   bash bench/run.d/mpe.sh BUILD [MPE2_PYTHONPATH]
# At N = 3 and N = 8, side by side in one run: MPE2 itself (bench/mpe2_speed.py: parallel_env,
# max_cycles 25, random discrete actions, Debian's /usr/bin/python3 on one core) and
# `coral mpe bench --agents N --json` with 1 env on 1 thread, 256 envs on 1 thread and 256 envs
# on 2 threads: agent-steps per second, coral / MPE2, and 2 threads / 1 thread (256 envs).
# MPE2 runs only when a PYTHONPATH reaching MPE2's, PettingZoo's and Gymnasium's sources is given
# (second argument, or MPE2_PATH; see tools/mpe2_check.py for how they are fetched); nothing of
# MPE2 is in this repository. MPE2_SECONDS (default 5) is its time per N; MPE_BENCH_STEPS, if set,
# is passed to coral as --steps.
set -euo pipefail
build="${1:-build}"
mpe2_path="${2:-${MPE2_PATH:-}}"
here="$(cd "$(dirname "$0")/.." && pwd)"
seconds="${MPE2_SECONDS:-5}"
echo "## MPE simple_spread_v3: coral vs MPE2"
echo
if ! "$build/coral" mpe --help 2>/dev/null | grep -qE '^ +bench( |$)'; then
  echo "skipped: $build/coral has no \`mpe bench\` subcommand"
  exit 0
fi
if [ -z "$mpe2_path" ]; then
  echo "MPE2 skipped: no PYTHONPATH to MPE2/PettingZoo/Gymnasium (give it as the second argument or MPE2_PATH)."
  echo
fi
steps=()
[ -n "${MPE_BENCH_STEPS:-}" ] && steps=(--steps "$MPE_BENCH_STEPS")
echo "| agents | runner | envs | threads | agent-steps/s | env-steps/s | coral / MPE2 | 2 threads / 1 thread |"
echo "|---:|---|---:|---:|---:|---:|---:|---:|"
for n in 3 8; do
  mpe2_json=null
  if [ -n "$mpe2_path" ]; then
    mpe2_json="$(PYTHONPATH="$mpe2_path" /usr/bin/python3 "$here/mpe2_speed.py" "$n" "$seconds")"
  fi
  one="$("$build/coral" mpe bench --agents "$n" --envs 1 --threads 1 "${steps[@]}" --json)"
  many="$("$build/coral" mpe bench --agents "$n" --envs 256 --threads 1 "${steps[@]}" --json)"
  two="$("$build/coral" mpe bench --agents "$n" --envs 256 --threads 2 "${steps[@]}" --json)"
  python3 - "$n" "$mpe2_json" "$one" "$many" "$two" <<'PY'
import json, sys
n, mpe2 = sys.argv[1], json.loads(sys.argv[2])
one, many, two = (json.loads(a) for a in sys.argv[3:6])
base = mpe2["agent_steps_per_s"] if mpe2 else None
def row(runner, envs, threads, j, scaling=""):
    ratio = f"{j['agent_steps_per_s'] / base:,.0f}×" if base and runner == "coral" else ("1×" if base else "–")
    print(f"| {n} | {runner} | {envs} | {threads} | {j['agent_steps_per_s']:,.0f} | {j['env_steps_per_s']:,.0f} | "
          f"{ratio} | {scaling} |")
if mpe2:
    row("MPE2 (Python)", 1, 1, mpe2)
else:
    print(f"| {n} | MPE2 (Python) | 1 | 1 | skipped | skipped | – | |")
for j in (one, many):
    row("coral", j["envs"], j["threads"], j)
row("coral", two["envs"], two["threads"], two, f"{two['agent_steps_per_s'] / many['agent_steps_per_s']:.2f}×")
PY
done
