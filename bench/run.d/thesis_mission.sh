#!/usr/bin/env bash
# The thesis' mission for teams of 2 … 64 robots with each policy option of `coral demo --policy`
# (issue 34), called by bench/run with the build folder: 20 seeds per row, virtual time, camera
# noise none, then high for the shared policy alone.
set -euo pipefail
build="${1:-build}"
echo "## The thesis' mission with any team (issue 34)"
"$build/bench/thesis_mission_bench" --seeds 20
echo
"$build/bench/thesis_mission_bench" --seeds 20 --noise high --maac-up-to 0 2 8 16 64
