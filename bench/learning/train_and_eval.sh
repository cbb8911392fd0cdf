#!/usr/bin/env bash
# The learners' tables of bench/RESULTS.md (issue 28): `coral mpe train --algo ALGO --scenario
# SCENARIO --seed K` at its defaults for every algorithm and scenario given, seeds 0, 1, 2, each
# run's policies (one per role) evaluated greedily over 2 000 episodes (`coral mpe eval`; a
# continuous policy's actions implied). Not part of `make bench` (the actor-critics' table is
# about 40 core-minutes, MAPPO's about 20). One training at a time.
# Usage: bench/learning/train_and_eval.sh BUILD_DIR OUT_DIR "ALGO…" SCENARIO…
#   e.g. … build runs/ac "maddpg matd3 masac" simple_spread_v3 simple_speaker_listener_v4 simple_reference_v3
#        … build runs/ppo mappo simple_speaker_listener_v4 simple_reference_v3
set -euo pipefail
usage='usage: train_and_eval.sh BUILD_DIR OUT_DIR "ALGO…" SCENARIO…'
build="${1:?$usage}"
out="${2:?$usage}"
read -r -a algos <<<"${3:?$usage}"
shift 3
[ $# -gt 0 ] || { echo "$usage" >&2; exit 2; }
coral="$build/coral"
mkdir -p "$out"
for scenario in "$@"; do
  for algo in "${algos[@]}"; do
    for seed in 0 1 2; do
      run="$out/${scenario}_${algo}_$seed"
      start=$SECONDS
      "$coral" mpe train --algo "$algo" --scenario "$scenario" --seed "$seed" --out "$run" \
        --json >"$run.train.json"
      policies=()
      for file in "$run"/policy*.json; do
        name="$(basename "$file" .json)"
        if [ "$name" = policy ]; then policies+=(--policy "$file");
        else policies+=(--policy "${name#policy_}=$file"); fi
      done
      echo "$scenario $algo seed $seed trained in $((SECONDS - start)) s: $(cat "$run.train.json")"
      echo "$scenario $algo seed $seed eval $("$coral" mpe eval --scenario "$scenario" \
        "${policies[@]}" --episodes 2000 --json)"
    done
  done
done
