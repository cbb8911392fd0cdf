#!/usr/bin/env bash
# Opt-in interoperability check and benchmark against a real JADE platform (not run by CI).
#   tools/jade_interop.sh JADE_HOME [BUILD_DIR] [COUNT]
# JADE_HOME holds a JADE built from its public source (4.6.5 tested): jade.jar (or lib/jade.jar),
# the jars it needs (lib/*.jar, src/lib/*.jar) and JADE's PingAgent, as examples.jar or as
# src/examples/PingAgent/PingAgent.java (compiled here into a temporary folder). Nothing of JADE
# is copied into this repository.
# It starts a JADE main container (PingAgent, DF, HTTP MTP) and `coral platform main --http` on
# 127.0.0.1, checks `coral acl send` against JADE's PingAgent and DF, then measures request→inform
# round trips (COUNT pings, 1 and 4 in flight) coral → JADE, JADE → coral, JADE → JADE and
# coral → coral in the same run, and rewrites JADE's StringACLCodec output (tools/jade/WriteAcl.java)
# to compare it with data/jade_string_acl.txt. JADE runs with
# -jade_core_messaging_MessageManager_enablemultipledelivery false: without it JADE 4.6.5 loses
# messages it batches for a foreign receiver (3 or more queued for one agent).
set -euo pipefail
jade_home=$(cd "${1:?usage: tools/jade_interop.sh JADE_HOME [BUILD_DIR] [COUNT]}" && pwd)
build=$(cd "${2:-build}" && pwd)
count=${3:-1000}
here=$(cd "$(dirname "$0")/.." && pwd)
coral=$build/coral
bench=$build/bench/http_ping_bench
[ -x "$coral" ] && [ -x "$bench" ] || { echo "build coral first (make build): $coral, $bench" >&2; exit 2; }
jar=""
for j in "$jade_home/jade.jar" "$jade_home/lib/jade.jar"; do [ -f "$j" ] && jar=$j && break; done
[ -n "$jar" ] || { echo "no jade.jar in $jade_home or $jade_home/lib" >&2; exit 2; }
work=$(mktemp -d /tmp/coral-jade-XXXXXX)
pids=()
cleanup() { for p in "${pids[@]}"; do kill "$p" 2>/dev/null || true; done; wait 2>/dev/null || true; rm -rf "$work"; }
trap cleanup EXIT
cp=$jar
for j in "$jade_home"/lib/*.jar "$jade_home"/src/lib/*.jar "$jade_home"/examples.jar; do
  [ -f "$j" ] && [ "$j" != "$jar" ] && cp=$cp:$j
done
mkdir -p "$work/classes"
if [ -f "$jade_home/src/examples/PingAgent/PingAgent.java" ]; then
  javac -nowarn -cp "$cp" -d "$work/classes" "$jade_home/src/examples/PingAgent/PingAgent.java"
fi
javac -cp "$cp" -d "$work/classes" "$here/tools/jade/Pinger.java" "$here/tools/jade/WriteAcl.java"
cp=$cp:$work/classes
free_port() { python3 -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1",0)); print(s.getsockname()[1])'; }
boot() {  # boot ID ACC_URL AGENTS: a JADE main container on 127.0.0.1 (IMTP on a free port)
  exec java -cp "$cp" jade.Boot -host 127.0.0.1 -local-host 127.0.0.1 -port "$(free_port)" \
    -jade_imtp_leap_JICP_JICPServer_acceptlocalhostonly true -platform-id "$1" \
    -mtps "jade.mtp.http.MessageTransportProtocol($2)" \
    -jade_core_messaging_MessageManager_enablemultipledelivery false -agents "$3"
}
jade_url=http://127.0.0.1:$(free_port)/acc
boot jadeplat "$jade_url" 'ping:examples.PingAgent.PingAgent' > "$work/jade.log" 2>&1 &
pids+=($!)
for _ in $(seq 1 120); do grep -q "is ready" "$work/jade.log" && break; sleep 0.5; done
grep -q "is ready" "$work/jade.log" || { cat "$work/jade.log" >&2; echo "JADE did not start" >&2; exit 1; }
coral_port=$(free_port)
"$coral" platform main --name coral --http "127.0.0.1:$coral_port" < /dev/null > "$work/coral.log" 2>&1 &
pids+=($!)
for _ in $(seq 1 100); do grep -q "^ready" "$work/coral.log" && break; sleep 0.1; done
coral_url=http://127.0.0.1:$coral_port/acc
echo "JADE $(grep -o 'This is JADE [^ ]*' "$work/jade.log" | head -1 | cut -d' ' -f4) at $jade_url; coral at $coral_url"

echo "== coral acl send → JADE"
"$coral" acl send --to "ping@jadeplat,$jade_url" --content ping --json | tee "$work/pong.json"
grep -q '"content":"pong"' "$work/pong.json"
"$coral" acl send --to "df@jadeplat,$jade_url" --language fipa-sl0 --ontology FIPA-Agent-Management \
  --protocol fipa-request --content \
  "((action (agent-identifier :name df@jadeplat) (search (df-agent-description) (search-constraints :max-results -1))))" \
  | tee "$work/df.acl"
grep -q "ping@jadeplat" "$work/df.acl"

echo "== JADE's StringACLCodec against data/jade_string_acl.txt"
java -cp "$cp" WriteAcl > "$work/jade_string_acl.txt"
if cmp -s "$work/jade_string_acl.txt" "$here/data/jade_string_acl.txt"; then echo "identical"; else echo "differs"; fi

pinger() {  # pinger TARGET URL INFLIGHT: JADE's side, a fresh platform "other"
  boot other "http://127.0.0.1:$(free_port)/acc" "pinger:Pinger($1,$2,$count,$3)" 2>"$work/pinger.err" | grep -a '^{' || { tail "$work/pinger.err" >&2; return 1; }
}
echo "== request→inform round trips, $count pings (p50/p99 in µs)"
for inflight in 1 4; do
  echo "coral → JADE   inflight $inflight  $("$bench" ping@jadeplat "$jade_url" "$count" "$inflight")"
  echo "JADE  → coral  inflight $inflight  $(pinger ping@coral "$coral_url" "$inflight")"
  echo "JADE  → JADE   inflight $inflight  $(pinger ping@jadeplat "$jade_url" "$inflight")"
  echo "coral → coral  inflight $inflight  $("$bench" ping@coral "$coral_url" "$count" "$inflight")"
done
