#!/usr/bin/env bash
# Transports (issue 6): MQTT containers through a private Mosquitto broker, HTTP MTP between
# platforms. $1 = the build directory.
set -euo pipefail
build="${1:?usage: transport.sh BUILD_DIR}"
cmake --build "$build" -j2 --target transport_bench >/dev/null
"$build/bench/transport_bench" --round-trips 5000 --messages 100000
