#!/usr/bin/env bash
# Every MPE2 scenario's speed, coral beside MPE2, called by bench/run with the build folder:
#   bash bench/run.d/mpe_scenarios.sh BUILD [MPE2_PYTHONPATH]
# For each scenario at MPE2's defaults (discrete actions, max_cycles 25), side by side in one run:
# MPE2's parallel_env (bench/mpe2_scenario_speed.py, Debian's /usr/bin/python3, one core) and
# `coral mpe bench --scenario NAME --json` with 1 environment on 1 thread and 1024 on 1 and 2
# threads: agent-steps per second, coral / MPE2, 2 threads / 1 thread. Each runner REPEATS times
# (default 3), interleaved, the best kept. MPE2 runs only when a PYTHONPATH to MPE2's,
# PettingZoo's and Gymnasium's sources is given (second argument, or MPE2_PATH); MPE2_SECONDS
# (default 3) is its time per run.
set -euo pipefail
build="${1:-build}"
mpe2_path="${2:-${MPE2_PATH:-}}"
here="$(cd "$(dirname "$0")/.." && pwd)"
seconds="${MPE2_SECONDS:-3}"
repeats="${REPEATS:-3}"
scenarios="${SCENARIOS:-simple_v3 simple_adversary_v3 simple_crypto_v3 simple_push_v3 simple_reference_v3 simple_speaker_listener_v4 simple_spread_v3 simple_tag_v3 simple_world_comm_v3 collect_treasure_v1 simple_formation_v1 simple_line_v1}"
echo "## Every MPE2 scenario: coral vs MPE2"
echo
if [ -z "$mpe2_path" ]; then
  echo "MPE2 skipped: no PYTHONPATH to MPE2/PettingZoo/Gymnasium (give it as the second argument or MPE2_PATH)."
  echo
fi
echo "| scenario | agents | MPE2 agent-steps/s | coral 1 env | coral / MPE2 | coral 1024 envs | 1024 envs, 2 threads | 2 threads / 1 |"
echo "|---|---:|---:|---:|---:|---:|---:|---:|"
for s in $scenarios; do
  runs=()
  for _ in $(seq "$repeats"); do
    if [ -n "$mpe2_path" ]; then
      runs+=("mpe2 $(PYTHONPATH="$mpe2_path" /usr/bin/python3 "$here/mpe2_scenario_speed.py" "$s" "$seconds")")
    fi
    runs+=("1:1 $("$build/coral" mpe bench --scenario "$s" --envs 1 --threads 1 --steps 400000 --json)")
    for threads in 1 2; do
      runs+=("1024:$threads $("$build/coral" mpe bench --scenario "$s" --envs 1024 --threads "$threads" --steps 400 --json)")
    done
  done
  printf '%s\n' "${runs[@]}" | python3 "$here/mpe_scenario_table.py" "$s"
done
