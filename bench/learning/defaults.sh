#!/usr/bin/env bash
# "Defaults that learn" of bench/RESULTS.md (issue 26): the bare training commands, with no
# option but the team's size (and --out), and their evaluations: `coral mpe train --agents 3|5`
# then `coral mpe eval` (1000 episodes), `coral arena train --task assigned|any` then `coral arena
# eval` at 16, 32 and 64 robots (300 episodes, seed 7, 3000-step timeout, as the fleet table). And
# `coral mpe train --agents 3 --preset paper`, what the bare command gave before. Not part of
# `make bench` (about 15 core-minutes); one training at a time, so the wall times are one core's.
# Usage: bench/learning/defaults.sh BUILD_DIR OUT_DIR
set -euo pipefail
build="${1:?usage: defaults.sh BUILD_DIR OUT_DIR}"
out="${2:?usage: defaults.sh BUILD_DIR OUT_DIR}"
coral="$build/coral"
mkdir -p "$out"
timed() {  # NAME COMMAND…: runs it, prints NAME, its wall seconds and its JSON line
  local name="$1"; shift
  local start=$SECONDS
  "$@" --json --out "$out/$name" > "$out/$name.train.json"
  echo "$name trained in $((SECONDS - start)) s: $(cat "$out/$name.train.json")"
}
for n in 3 5; do
  timed "spread$n" "$coral" mpe train --agents "$n"
  echo "spread$n eval $("$coral" mpe eval --policy "$out/spread$n/policy.json" --agents "$n" \
    --episodes 1000 --json)"
done
timed spread3_paper "$coral" mpe train --agents 3 --preset paper
echo "spread3_paper eval $("$coral" mpe eval --policy "$out/spread3_paper/policy.json" --agents 3 \
  --episodes 1000 --json)"
for task in assigned any; do
  timed "$task" "$coral" arena train --task "$task"
  for n in 16 32 64; do
    echo "$task N=$n $("$coral" arena eval --policy "$out/$task/policy.json" --robots "$n" \
      --max-steps 3000 --episodes 300 --seed 7 --json)"
  done
done
