#!/usr/bin/env bash
# MAPPO on the learners' interface (algos/marl/ppo_learner.h) in bench/RESULTS.md (issue 28): the
# bare `coral mpe train --algo mappo --scenario NAME` (3 000 000 environment steps) on
# simple_speaker_listener and simple_reference, seeds 0, 1, 2, each evaluated greedily over
# 2 000 episodes. Not part of `make bench` (about 20 core-minutes).
# Usage: bench/learning/ppo_interface.sh BUILD_DIR OUT_DIR [SCENARIO…]
set -euo pipefail
build="${1:?usage: ppo_interface.sh BUILD_DIR OUT_DIR [SCENARIO…]}"
out="${2:?usage: ppo_interface.sh BUILD_DIR OUT_DIR [SCENARIO…]}"
shift 2
scenarios=("$@")
[ ${#scenarios[@]} -gt 0 ] || scenarios=(simple_speaker_listener_v4 simple_reference_v3)
coral="$build/coral"
mkdir -p "$out"
for scenario in "${scenarios[@]}"; do
  for seed in 0 1 2; do
    run="$out/${scenario}_mappo_$seed"
    start=$SECONDS
    "$coral" mpe train --algo mappo --scenario "$scenario" --seed "$seed" --out "$run" \
      --json >"$run.train.json"
    policies=()
    for file in "$run"/policy*.json; do
      name="$(basename "$file" .json)"
      if [ "$name" = policy ]; then policies+=(--policy "$file");
      else policies+=(--policy "${name#policy_}=$file"); fi
    done
    echo "$scenario mappo seed $seed trained in $((SECONDS - start)) s: $(cat "$run.train.json")"
    echo "$scenario mappo seed $seed eval $("$coral" mpe eval --scenario "$scenario" \
      "${policies[@]}" --episodes 2000 --json)"
  done
done
