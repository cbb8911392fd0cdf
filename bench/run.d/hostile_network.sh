#!/usr/bin/env bash
# A hostile network (issue 19): the ACC on net::HttpServer beside the previous cpp-httplib server
# (same handler) with 0, 50 and 500 slowloris connections, 1000 idle connections and an
# oversize request; the camera feed's receiver with and without the key. $1 = the build directory.
set -euo pipefail
build="${1:?usage: hostile_network.sh BUILD_DIR}"
cmake --build "$build" -j2 --target hostile_network_bench >/dev/null
"$build/bench/hostile_network_bench" --round-trips 200 --baseline-round-trips 5
