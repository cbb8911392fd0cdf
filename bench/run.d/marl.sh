#!/usr/bin/env bash
# Multi-agent learning (issue 4), called by bench/run with the build folder:
#  1. each method for 5000 episodes on the two-agent grid, coral vs numpy (bench/marl_numpy.py:
#     same features, updates and cap), side by side: time per environment step and the ratio;
#  2. N agents (hysteretic Q, local features, 30×30): time per step and the last block for
#     N = 2, 4, 8, 16.
set -euo pipefail
build="${1:-build}"
here="$(cd "$(dirname "$0")/.." && pwd)"
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT
echo "## Multi-agent learning (issue 4)"
echo
echo "| method | coral ns/step | numpy ns/step | coral / numpy | coral 5000 episodes (s) | coral last block | numpy last block |"
echo "|---|---:|---:|---:|---:|---:|---:|"
for algo in cq hq maac; do
  coral_json="$("$build/coral" marl train --algo "$algo" --episodes 5000 --seeds 1 --threads 1 --out "$out/$algo" --json)"
  numpy_json="$(/usr/bin/python3 "$here/marl_numpy.py" "$algo" 5000 0)"
  python3 - "$coral_json" "$numpy_json" "$out/$algo/seed-0/summary.json" <<'PY'
import json, sys
c, n, s = json.loads(sys.argv[1]), json.loads(sys.argv[2]), json.load(open(sys.argv[3]))
print(f"| {c['algo']} | {c['ns_per_step']:.0f} | {n['ns_per_step']:.0f} | {n['ns_per_step'] / c['ns_per_step']:.0f}x | "
      f"{s['wall_seconds']:.3f} | {c['final_block']['mean']:.2f} ({100 * c['final_block']['success_rate']:.1f} %) | "
      f"{n['final_block_mean']:.2f} ({100 * n['final_block_success']:.1f} %) |")
PY
done
echo
echo "N agents and N goals on 30×30, hysteretic Q with the local features, 5000 episodes, 1 seed:"
echo
echo "| agents | ns/step | steps | last block mean ± std | last block success |"
echo "|---:|---:|---:|---:|---:|"
for n in 2 4 8 16; do
  json="$("$build/coral" marl train --algo hq --agents "$n" --features local --episodes 5000 --seeds 1 --first-seed 1 \
          --threads 1 --out "$out/n$n" --json)"
  python3 - "$json" <<'PY'
import json, sys
j = json.loads(sys.argv[1]); f = j["final_block"]
print(f"| {j['agents']} | {j['ns_per_step']:.0f} | {j['steps']} | {f['mean']:.1f} ± {f['std']:.1f} | {100 * f['success_rate']:.1f} % |")
PY
  if [ "$n" = 4 ]; then cp "$out/n4/blocks.csv" "${MARL_CURVE_OUT:-/dev/null}" 2>/dev/null || true; fi
done
