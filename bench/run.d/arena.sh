#!/usr/bin/env bash
# The benchmark application (issue 7), called by bench/run with the build folder:
#  1. MAAC on the arena, 5000 episodes per task: `coral arena train` against bench/marl_numpy.py
#     (same task, features and updates), side by side: time per step and the ratio (target ≥ 50×);
#  2. mission wall time: `coral demo` in virtual time (speed 0) for a few seeds and noise levels,
#     simulated seconds against wall seconds (training excluded).
set -euo pipefail
build="${1:-build}"
here="$(cd "$(dirname "$0")/.." && pwd)"
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT
echo "## Benchmark application (issue 7)"
echo
echo "MAAC on the arena (SPEC §4), 5000 episodes, seed 0, coral vs numpy, one core each:"
echo
echo "| task | coral ns/step | numpy ns/step | numpy / coral | coral steps | coral 5000 episodes (s) | coral success (200 starts) | numpy last-200 success |"
echo "|---|---:|---:|---:|---:|---:|---:|---:|"
for task in landmarks stations; do
  coral_json="$("$build/coral" arena train --task "$task" --episodes 5000 --seed 0 --out "$out/$task" --json)"
  numpy_json="$(/usr/bin/python3 "$here/marl_numpy.py" maac 5000 0 "$task")"
  python3 - "$coral_json" "$numpy_json" <<'PY'
import json, sys
c, n = json.loads(sys.argv[1]), json.loads(sys.argv[2])
cns = c["wall_seconds"] / c["steps"] * 1e9
print(f"| {c['task']} | {cns:.0f} | {n['ns_per_step']:.0f} | {n['ns_per_step'] / cns:.0f}x | {c['steps']} | "
      f"{c['wall_seconds']:.3f} | {100 * c['evaluation']['success_rate']:.1f} % | {100 * n['final_block_success']:.1f} % |")
PY
done
echo
echo "Whole mission (broker + 2 robot agents in the robots container, simulated Spheros, camera over UDP),"
echo "virtual time (\`coral demo --speed 0\`), landmarks then stations:"
echo
echo "| noise | seed | result | simulated s | wall s | sim / wall | ACL messages | actions |"
echo "|---|---:|---|---:|---:|---:|---:|---:|"
for noise in none low high; do
  for seed in 0 1 2; do
    text="$("$build/coral" demo --speed 0 --quiet --noise "$noise" --seed "$seed" --out "$out/demo" 2>&1 || true)"
    python3 - "$noise" "$seed" "$text" <<'PY'
import re, sys
noise, seed, text = sys.argv[1], sys.argv[2], sys.argv[3]
m = re.search(r"simulated ([\d.]+) s in ([\d.]+) s of wall time; (\d+) ACL messages; (\d+) actions", text)
ok = "succeeded" if "mission succeeded" in text else "failed"
if m:
    sim, wall = float(m.group(1)), float(m.group(2))
    print(f"| {noise} | {seed} | {ok} | {sim:.1f} | {wall:.2f} | {sim / max(wall, 1e-9):.0f}x | {m.group(3)} | {m.group(4)} |")
else:
    print(f"| {noise} | {seed} | {ok} | – | – | – | – | – |")
PY
  done
done
echo
echo "At --speed 1 (what make demo runs) the same mission takes its simulated time in wall time (about 20 s)."
