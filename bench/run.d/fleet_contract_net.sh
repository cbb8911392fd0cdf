#!/usr/bin/env bash
# The fleet by Contract Net (issue 16), called by bench/run with the build folder: missions of
# N robots on N goals in virtual time with the built-in goal-assigned policy (Hungarian beside the
# greedy allocation), one Contract Net round at 64 robots in one container, and the same fleets
# with every robot agent a `coral robot` process over a Mosquitto broker.
set -euo pipefail
build="${1:-build}"
here="$(cd "$(dirname "$0")/.." && pwd)"
echo "## The fleet: Contract Net missions and rounds (issue 16)"
echo
"$build/bench/fleet_bench" "$here/../data/policies/fleet_assigned.json" --rounds "${ROUNDS:-21}"
echo
/usr/bin/python3 "$here/fleet_mqtt.py" "$build" --robots ${MQTT_ROBOTS:-16 64} --runs "${RUNS:-5}"
