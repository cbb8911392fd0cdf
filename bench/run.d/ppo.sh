#!/usr/bin/env bash
# The MAPPO update (issue 15), called by bench/run with the build folder: seconds per update of
# `coral mpe train` (its summary's update_seconds / updates) beside the same update written in
# PyTorch (bench/ppo_torch.py: same networks, loss, Adam and clipping; OpenBLAS), at N = 3 and 8
# (128 environments × 25 steps, 5 epochs of one full batch), on 1 and 2 threads. Each runner is
# measured REPEATS times (default 3), interleaved, and its best run is kept (shared machines).
set -euo pipefail
build="${1:-build}"
here="$(cd "$(dirname "$0")/.." && pwd)"
repeats="${REPEATS:-3}"
updates="${UPDATES:-20}"
py=/usr/bin/python3
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT
echo "## MAPPO update: coral vs PyTorch"
echo
echo "| agents | samples per update | threads | coral s/update | PyTorch s/update | PyTorch / coral |"
echo "|---:|---:|---:|---:|---:|---:|"
for n in 3 8; do
  for threads in 1 2; do
    best_coral="" best_torch=""
    for _ in $(seq "$repeats"); do
      "$build/coral" mpe train --preset paper --algo mappo --agents "$n" --steps $((updates * 3200)) --epochs 5 \
        --threads "$threads" --seed 1 --out "$out/run" --json >"$out/coral.json"
      c=$("$py" -c 'import json,sys; s=json.load(open(sys.argv[1])); print(s["update_seconds"]/s["updates"])' "$out/coral.json")
      # PyTorch's best of two set-ups: OpenBLAS's pool as wide as torch's, or one BLAS thread
      # (on a loaded machine the two pools can fight).
      t=$(for blas in "$threads" 1; do
        OPENBLAS_NUM_THREADS=$blas "$py" "$here/ppo_torch.py" --agents "$n" --epochs 5 \
          --updates "$updates" --threads "$threads"
      done | "$py" -c 'import json,sys; print(min(json.loads(l)["seconds_per_update"] for l in sys.stdin))')
      best_coral=$("$py" -c "print(min(x for x in [$c, ${best_coral:-1e9}]))")
      best_torch=$("$py" -c "print(min(x for x in [$t, ${best_torch:-1e9}]))")
    done
    "$py" -c "
n, th, c, t = $n, $threads, $best_coral, $best_torch
print(f'| {n} | {128 * 25 * n} | {th} | {c:.4f} | {t:.4f} | {t / c:.1f}x |')"
  done
done
