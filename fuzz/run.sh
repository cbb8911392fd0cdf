#!/usr/bin/env bash
# Runs fuzz targets built by fuzz/build.sh, each on a scratch copy of its seed corpus
# (fuzz/corpora/<target>/; the ACL codec's is fuzz/corpus/), and fails on the first finding.
# Usage: fuzz/run.sh BUILD_DIR RUNS [TARGET...]     e.g. fuzz/run.sh build-fuzz 10000000
# A finding is left as BUILD_DIR/crash-* (libFuzzer's artifact); replay it with
#   BUILD_DIR/TARGET BUILD_DIR/crash-…
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="$1"
runs="$2"
shift 2
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(acl_codec_fuzz http_mtp_request_fuzz camera_frame_fuzz
                                     sphero_response_fuzz policy_file_fuzz tls_handshake_fuzz)
for target in "${targets[@]}"; do
  seeds="$root/fuzz/corpora/$target"
  extra=()
  if [ "$target" = acl_codec_fuzz ]; then seeds="$root/fuzz/corpus"; extra=(-dict="$root/fuzz/acl.dict"); fi
  work="$(mktemp -d)"
  cp "$seeds"/* "$work"/
  echo "== $target: $runs runs"
  "$build/$target" -runs="$runs" -max_len=4096 -print_final_stats=1 -artifact_prefix="$build/" \
    "${extra[@]}" "$work" 2>&1 | grep -E "^#[0-9]+ +DONE|^Done|stat::number_of_executed_units|ERROR|SUMMARY|property violated" || true
  status=${PIPESTATUS[0]}
  rm -rf "$work"
  if [ "$status" -ne 0 ]; then echo "$target: finding (exit $status)" >&2; exit 1; fi
done
