#!/usr/bin/env bash
# Function approximation and DQN (issue 3), called by bench/run with the build folder:
#  1. the thesis' DQN update (2700-40-40-4, single sample) in coral and in PyTorch, side by side;
#  2. the full faithful 20 000-episode DQN run (the thesis: 37 hours);
#  3. 100 000 episodes of linear Sarsa through the command line.
set -euo pipefail
build="${1:-build}"
echo "## Function approximation and DQN (issue 3)"
"$build/bench/dqn_bench" --updates "${DQN_BENCH_UPDATES:-3000000}" --torch-updates "${DQN_TORCH_UPDATES:-30000}" \
  --python /usr/bin/python3 ${DQN_BENCH_FULL:---full}
out="$(mktemp -d)"
"$build/coral" grid learn --algo linear-sarsa --episodes 100000 --seed 1 --out "$out/linear-sarsa" \
  | grep -E "^linear-sarsa:|success"
rm -rf "$out"
