#!/usr/bin/env bash
# Robot agents cost no thread (issue 13), called by bench/run with the build folder:
# `coral demo --speed 0` (virtual time) with 2 and 8 simulated robots, policies trained first
# (5000 and 40 000 MAAC episodes per task) and loaded, so that only the mission runs: the process's peak thread count and peak resident
# memory (sampled from /proc every 5 ms) and the mission's wall time.
# Usage: bench/run.d/fleet.sh BUILD [BASELINE_CORAL] — with a second coral binary (e.g. one built
# from an earlier commit), both are measured side by side in this run.
set -euo pipefail
build="${1:-build}"
baseline="${2:-}"
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT
echo "## Fleet: threads and memory of coral demo against the number of robots (issue 13)"
echo
echo "| coral | robots | result | peak threads | peak RSS (MB) | simulated s | mission wall s |"
echo "|---|---:|---|---:|---:|---:|---:|"
for robots in 2 8; do
  # Train once (with this build), then measure runs that load the policies. Eight robots need
  # 40 000 MAAC episodes per task to learn the mission (bench/RESULTS.md, issue 4).
  episodes=$([ "$robots" -gt 2 ] && echo 40000 || echo 5000)
  "$build/coral" demo --robots "$robots" --episodes "$episodes" --speed 0 --quiet \
    --out "$out/train$robots" >/dev/null 2>&1 || true
  policies=(--policy-landmarks "$out/train$robots/train-landmarks/policy.json"
            --policy-stations "$out/train$robots/train-stations/policy.json")
  for binary in "$build/coral" ${baseline:+"$baseline"}; do
    label="$( [ "$binary" = "$build/coral" ] && echo this || echo baseline )"
    python3 - "$label" "$robots" "$binary" demo --robots "$robots" --speed 0 --quiet \
      --out "$out/run" "${policies[@]}" <<'PY'
import re, subprocess, sys, time
label, robots, command = sys.argv[1], sys.argv[2], sys.argv[3:]
process = subprocess.Popen(command, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
threads = rss = 0
while process.poll() is None:
    try:
        with open(f"/proc/{process.pid}/status") as status:
            for line in status:
                if line.startswith("Threads:"):
                    threads = max(threads, int(line.split()[1]))
                elif line.startswith("VmHWM:"):
                    rss = max(rss, int(line.split()[1]))
    except (FileNotFoundError, ProcessLookupError):
        break
    time.sleep(0.005)
text = process.communicate()[0]
m = re.search(r"simulated ([\d.]+) s in ([\d.]+) s of wall time", text)
ok = "succeeded" if "mission succeeded" in text else "failed"
sim, wall = (m.group(1), m.group(2)) if m else ("–", "–")
print(f"| {label} | {robots} | {ok} | {threads} | {rss / 1024:.1f} | {sim} | {wall} |")
PY
  done
done
