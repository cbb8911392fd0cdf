#!/usr/bin/env bash
# MPE simple_spread_v3 speed, called by bench/run with the build folder:
#   bash bench/run.d/mpe.sh BUILD [MPE2_PYTHONPATH]
# At N = 3 and N = 8, side by side in one run: MPE2 itself (bench/mpe2_speed.py: parallel_env,
# max_cycles 25, random discrete actions, Debian's /usr/bin/python3 on one core) and
# `coral mpe bench --agents N --json` with 1 env on 1 thread, and 256 and 1024 envs on 1 and 2
# threads: agent-steps per second, coral / MPE2, and 2 threads / 1 thread.
# Each runner is measured REPEATS times (default 3), interleaved, and its best run is kept: the
# machines are shared, and the best run is the one least disturbed by others.
# MPE2 runs only when a PYTHONPATH reaching MPE2's, PettingZoo's and Gymnasium's sources is given
# (second argument, or MPE2_PATH; see tools/mpe2_check.py for how they are fetched); nothing of
# MPE2 is in this repository. MPE2_SECONDS (default 3) is its time per run.
set -euo pipefail
build="${1:-build}"
mpe2_path="${2:-${MPE2_PATH:-}}"
here="$(cd "$(dirname "$0")/.." && pwd)"
seconds="${MPE2_SECONDS:-3}"
repeats="${REPEATS:-3}"
echo "## MPE simple_spread_v3: coral vs MPE2"
echo
if [ -z "$mpe2_path" ]; then
  echo "MPE2 skipped: no PYTHONPATH to MPE2/PettingZoo/Gymnasium (give it as the second argument or MPE2_PATH)."
  echo
fi
echo "| agents | runner | envs | threads | agent-steps/s | env-steps/s | coral / MPE2 | 2 threads / 1 thread |"
echo "|---:|---|---:|---:|---:|---:|---:|---:|"
for n in 3 8; do
  runs=()
  for _ in $(seq "$repeats"); do
    if [ -n "$mpe2_path" ]; then
      runs+=("mpe2 $(PYTHONPATH="$mpe2_path" /usr/bin/python3 "$here/mpe2_speed.py" "$n" "$seconds")")
    fi
    runs+=("1:1 $("$build/coral" mpe bench --agents "$n" --envs 1 --threads 1 --steps 2000000 --json)")
    for envs in 256 1024; do
      for threads in 1 2; do
        runs+=("$envs:$threads $("$build/coral" mpe bench --agents "$n" --envs "$envs" \
          --threads "$threads" --steps $((2560000 / envs)) --json)")
      done
    done
  done
  printf '%s\n' "${runs[@]}" | python3 "$here/mpe_table.py" "$n"
done
