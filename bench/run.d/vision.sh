#!/usr/bin/env bash
# Camera vision (issue 18): the LED tracker's fps at 640x480 and 1280x720 on one core, frame →
# datagram latency, accuracy on the test clips, beside the straightforward full-frame tracker in
# C++ and in Python (python3-opencv). $1 = the build directory.
set -euo pipefail
build="${1:?usage: vision.sh BUILD_DIR}"
here="$(cd "$(dirname "$0")/.." && pwd)"
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT
cmake --build "$build" -j2 --target vision_bench >/dev/null
"$build/bench/vision_bench" --out "$out" --seconds "${BENCH_SECONDS:-2}"
echo
for clip in speed_640x480 speed_1280x720; do
  /usr/bin/python3 "$here/vision_baseline.py" "$out/$clip" 8 "${BENCH_SECONDS:-2}"
done
