#!/usr/bin/env bash
# Transports (issue 6): MQTT containers through a private Mosquitto broker, side by side with the
# same ping-pong on Paho alone and with batching off; HTTP MTP between platforms. $1 = the build
# directory. The second run pins the benchmark and its broker to one CPU (taskset -c 0): the
# software's own cost, without the cost of waking an idle virtual CPU on every thread hand-off.
set -euo pipefail
build="${1:?usage: transport.sh BUILD_DIR}"
cmake --build "$build" -j2 --target transport_bench >/dev/null
echo "== default placement"
"$build/bench/transport_bench" --round-trips 5000 --messages 100000
echo "== pinned to one CPU (taskset -c 0)"
taskset -c 0 "$build/bench/transport_bench" --round-trips 5000 --messages 100000
