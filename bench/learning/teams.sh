#!/usr/bin/env bash
# Teams of bench/RESULTS.md (issue 28): simple_tag's predators (adversary) trained against the
# scripted prey (`--opponent agent=scripted`) and both teams trained together, with QMIX
# (discrete actions) and MADDPG (continuous; the scripted prey's choices as one-hot actions),
# 500 000 environment steps, seeds 0, 1, 2; then every pair of team policies played against each
# other (`coral mpe eval --policy adversary=… --policy agent=…`, 1 000 episodes): the cross-play
# table. Not part of `make bench` (about 30 core-minutes).
# Usage: bench/learning/teams.sh BUILD_DIR OUT_DIR
set -euo pipefail
build="${1:?usage: teams.sh BUILD_DIR OUT_DIR}"
out="${2:?usage: teams.sh BUILD_DIR OUT_DIR}"
coral="$build/coral"
mkdir -p "$out"
for algo in qmix maddpg; do
  for seed in 0 1 2; do
    for how in vs_scripted together; do
      run="$out/tag_${algo}_${how}_$seed"
      opponent=()
      [ "$how" = vs_scripted ] && opponent=(--opponent agent=scripted)
      start=$SECONDS
      "$coral" mpe train --algo "$algo" --scenario simple_tag_v3 "${opponent[@]}" --seed "$seed" \
        --out "$run" --json >"$run.train.json"
      echo "tag $algo $how seed $seed trained in $((SECONDS - start)) s: $(cat "$run.train.json")"
    done
  done
done
play() {  # ALGO PREDATORS PREY: one line of the cross-play
  local continuous=()
  [ "$1" = maddpg ] && continuous=(--option continuous_actions=true)
  echo "cross $1 adversary=$2 agent=$3 $("$coral" mpe eval --scenario simple_tag_v3 \
    "${continuous[@]}" --policy "adversary=$2" --policy "agent=$3" --episodes 1000 --json)"
}
for algo in qmix maddpg; do
  for seed in 0 1 2; do
    vs="$out/tag_${algo}_vs_scripted_$seed" co="$out/tag_${algo}_together_$seed"
    for prey in scripted random "$co/policy_agent.json"; do
      for predators in "$vs/policy_adversary.json" "$co/policy_adversary.json"; do
        play "$algo" "$predators" "$prey"
      done
    done
  done
  for prey in scripted random; do
    for predators in scripted random; do play "$algo" "$predators" "$prey"; done
  done
  for seed in 0 1 2; do
    for predators in scripted random; do
      play "$algo" "$predators" "$out/tag_${algo}_together_$seed/policy_agent.json"
    done
  done
done
