#!/usr/bin/env bash
# The off-policy updates (issue 28), called by bench/run with the build folder: seconds per update
# of `coral mpe train --algo qmix|maddpg` on simple_spread N = 3 (its summary's update_seconds /
# updates; minibatches of 256 transitions) beside the same update written in PyTorch
# (bench/off_policy_torch.py: same networks, losses, Adam and clipping; OpenBLAS), on 1 and 2
# threads, and the whole training run's environment steps per second. coral's learner runs on one
# thread (its --threads step the environments). Each runner is measured REPEATS times (default 3),
# interleaved, and its best run is kept (shared machines).
set -euo pipefail
build="${1:-build}"
here="$(cd "$(dirname "$0")/.." && pwd)"
repeats="${REPEATS:-3}"
steps="${STEPS:-40000}"
py=/usr/bin/python3
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT
echo "## Off-policy updates: coral vs PyTorch (simple_spread, N = 3, minibatch 256)"
echo
echo "| algo | threads | coral s/update | PyTorch s/update | PyTorch / coral | coral run env-steps/s |"
echo "|---|---:|---:|---:|---:|---:|"
for algo in qmix maddpg; do
  for threads in 1 2; do
    best_coral="" best_torch="" best_rate=""
    for _ in $(seq "$repeats"); do
      "$build/coral" mpe train --algo "$algo" --steps "$steps" --warmup 2000 \
        --threads "$threads" --seed 1 --out "$out/run" --json >"$out/coral.json"
      read -r c rate < <("$py" -c 'import json,sys; s=json.load(open(sys.argv[1]))
print(s["update_seconds"] / s["updates"], s["env_steps"] / s["seconds"])' "$out/coral.json")
      # PyTorch's best of two set-ups: OpenBLAS's pool as wide as torch's, or one BLAS thread.
      t=$(for blas in "$threads" 1; do
        OPENBLAS_NUM_THREADS=$blas "$py" "$here/off_policy_torch.py" --algo "$algo" \
          --threads "$threads"
      done | "$py" -c 'import json,sys; print(min(json.loads(l)["seconds_per_update"] for l in sys.stdin))')
      best_coral=$("$py" -c "print(min(x for x in [$c, ${best_coral:-1e9}]))")
      best_torch=$("$py" -c "print(min(x for x in [$t, ${best_torch:-1e9}]))")
      best_rate=$("$py" -c "print(max(x for x in [$rate, ${best_rate:-0}]))")
    done
    "$py" -c "
a, th, c, t, r = '$algo', $threads, $best_coral, $best_torch, $best_rate
print(f'| {a} | {th} | {c * 1e3:.3f} ms | {t * 1e3:.3f} ms | {t / c:.1f}x | {r:,.0f} |')"
  done
done
