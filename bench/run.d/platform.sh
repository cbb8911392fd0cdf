#!/usr/bin/env bash
# The agent platform (issue 5), called by bench/run with the build folder: ACL codec parse and
# serialize rates for a typical message; in-process request→inform round trips (p50/p99,
# throughput) with 1, 10 and 1000 agent pairs; memory and CPU of 10 000 idle agents.
set -euo pipefail
build="${1:-build}"
echo "## Agent platform (issue 5)"
"$build/bench/acl_bench" 2
"$build/bench/platform_bench" 2
