#!/usr/bin/env bash
# The fleet-arena table of bench/RESULTS.md (issue 15): MAPPO/IPPO on `coral arena train --task
# assigned` with and without the shield, each policy evaluated at N = 2 … 64 (sampling, 3000-step
# timeout, 100 episodes), and the thesis' MAAC/HQ on their landmarks task. Not part of `make
# bench` (about 70 core-minutes); runs two trainings at a time. Each row starts from --preset
# thesis and names what it changes.
# Usage: bench/learning/fleet_arena.sh BUILD_DIR OUT_DIR
set -euo pipefail
build="${1:?usage: fleet_arena.sh BUILD_DIR OUT_DIR}"
out="${2:?usage: fleet_arena.sh BUILD_DIR OUT_DIR}"
coral="$build/coral"
mkdir -p "$out"
common=(--task assigned --max-steps 500 --shaping --seed 1)
run() {  # NAME SIZES… -- TRAIN ARGS…
  local name="$1"; shift
  local sizes=()
  while [ "$1" != "--" ]; do sizes+=("$1"); shift; done
  shift
  local start=$SECONDS
  "$coral" arena train --preset thesis "$@" --json --out "$out/$name" > "$out/$name.train.json"
  echo "$name: trained in $((SECONDS - start)) s: $(cat "$out/$name.train.json")"
  for n in "${sizes[@]}"; do
    echo "$name N=$n $("$coral" arena eval --policy "$out/$name/policy.json" --robots "$n" \
      --max-steps 3000 --episodes 100 --json)"
  done
}
all=(2 4 8 16 32 64)
run mappo_shield_goal8_8 "${all[@]}" -- --algo mappo --robots 8 --shield --goal-scale 8 \
  --steps 16000000 "${common[@]}" &
run mappo_shield_goal8_16 "${all[@]}" -- --algo mappo --robots 16 --curriculum 4,8 --shield \
  --goal-scale 8 --steps 24000000 "${common[@]}" &
wait
run mappo_shield_goal8_32 8 16 32 64 -- --algo mappo --robots 32 --curriculum 8,16 --shield \
  --goal-scale 8 --steps 36000000 "${common[@]}" &
run mappo_any_goal8_4 8 16 32 64 -- --algo mappo --robots 4 --curriculum 2 --shield --goal-scale 8 \
  --steps 12000000 --task any --max-steps 500 --shaping --seed 1 &
wait
run mappo_shield_8 "${all[@]}" -- --algo mappo --robots 8 --shield --steps 16000000 "${common[@]}" &
run mappo_shield_16 "${all[@]}" -- --algo mappo --robots 16 --curriculum 4,8 --shield \
  --steps 24000000 "${common[@]}" &
wait
run mappo_shield_32 8 16 32 64 -- --algo mappo --robots 32 --curriculum 8,16 --shield \
  --steps 36000000 "${common[@]}" &
run ippo_shield_16 8 16 32 64 -- --algo ippo --robots 16 --curriculum 4,8 --shield \
  --steps 24000000 "${common[@]}" &
wait
run mappo_shield_64 8 16 32 64 -- --algo mappo --robots 64 --curriculum 8,16,32 --shield \
  --steps 48000000 "${common[@]}" &
run mappo_penalty100_8 8 16 32 64 -- --algo mappo --robots 8 --collision-reward -100 \
  --steps 16000000 "${common[@]}" &
wait
run mappo_penalty100_16 8 16 32 64 -- --algo mappo --robots 16 --curriculum 4,8 \
  --collision-reward -100 --steps 24000000 "${common[@]}" &
run mappo_shaping10_8 8 16 32 64 -- --algo mappo --robots 8 --shaping-scale 10 \
  --steps 16000000 "${common[@]}" &
wait
run ippo_penalty100_8 8 16 32 64 -- --algo ippo --robots 8 --collision-reward -100 \
  --steps 16000000 "${common[@]}" &
run mappo_any_8 8 16 32 64 -- --algo mappo --robots 8 --shield --steps 16000000 --task any \
  --max-steps 500 --shaping --seed 1 &
wait
for algo in maac hq; do
  for n in 2 4 8 16; do
    echo "thesis $algo N=$n $("$coral" arena train --task landmarks --robots "$n" --algo "$algo" \
      --episodes 5000 --seed 1 --json --out "$out/thesis_${algo}_$n")"
  done
done
