#!/usr/bin/env bash
# The off-policy actor-critics of bench/RESULTS.md (issue 28): `coral mpe train --algo
# maddpg|matd3|masac` at its defaults (500 000 environment steps, continuous actions) on
# simple_spread (N = 3), simple_speaker_listener and simple_reference, seeds 0, 1, 2, each policy
# evaluated greedily over 2 000 episodes (`coral mpe eval`; the file's continuous actions are
# implied). Not part of `make bench` (about 40 core-minutes); one training at a time.
# Usage: bench/learning/actor_critic.sh BUILD_DIR OUT_DIR [ALGO…]
set -euo pipefail
build="${1:?usage: actor_critic.sh BUILD_DIR OUT_DIR [ALGO…]}"
out="${2:?usage: actor_critic.sh BUILD_DIR OUT_DIR [ALGO…]}"
shift 2
algos=("${@:-maddpg matd3 masac}")
read -r -a algos <<<"${algos[*]}"
coral="$build/coral"
mkdir -p "$out"
for scenario in simple_spread_v3 simple_speaker_listener_v4 simple_reference_v3; do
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
