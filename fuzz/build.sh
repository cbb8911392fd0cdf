#!/usr/bin/env bash
# Builds the fuzz targets with clang's libFuzzer, ASan and UBSan into build-fuzz/ (or $1):
#   acl_codec_fuzz         the SC00070 codec and the fipa-sl reader (acl/)
#   http_mtp_request_fuzz  the HTTP request, MIME multipart, XML envelope and ACL of the ACC
#   camera_frame_fuzz      the camera datagrams (legacy, v1 with and without key) and receiver
#   sphero_response_fuzz   the Sphero API v1 response, async and command decoders
#   policy_file_fuzz       the policy-file readers (every kind)
#   tls_handshake_fuzz     a client's TLS handshake bytes to the ACC's server session (net/tls.h)
# Usage: fuzz/build.sh [OUT] [TARGET...]   then  fuzz/run.sh (see fuzz/README.md)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
out="${1:-$root/build-fuzz}"
shift || true
mkdir -p "$out"
flags=(-std=c++20 -O1 -g -fno-omit-frame-pointer -fsanitize=fuzzer,address,undefined
       -fno-sanitize-recover=undefined -I"$root" -I/usr/include -I/usr/include/eigen3)
acl=(performative agent_id date_time acl_message lexer string_codec sl_expression)
acl_sources=$(printf "$root/acl/%s.cc " "${acl[@]}")
declare -A sources=(
  [acl_codec_fuzz]="$acl_sources"
  [http_mtp_request_fuzz]="$acl_sources $root/net/http_request_parser.cc
    $root/transport/http_mtp/acc_request.cc $root/transport/http_mtp/envelope.cc
    $root/transport/http_mtp/multipart.cc"
  [camera_frame_fuzz]="$root/robots/camera/camera_key.cc $root/robots/camera/frame_codec.cc
    $root/robots/camera/feed_receiver.cc $root/robots/camera/udp.cc $root/robots/sim/clock.cc
    -lcrypto"
  [sphero_response_fuzz]="$root/robots/sphero/packet.cc"
  [policy_file_fuzz]="$root/core/json.cc $root/core/assignment.cc $root/policy/policy_file.cc
    $root/policy/features.cc $root/policy/spread_assignment.cc
    $root/policy/mlp.cc $root/policy/function_policy_file.cc $root/policy/shared_actor_file.cc
    $root/policy/team_features.cc $root/policy/team_policy.cc $root/policy/team_policy_file.cc
    $root/policy/fleet_policy.cc"
  [tls_handshake_fuzz]="$root/net/tls.cc $root/net/testing/test_pki.cc -lssl -lcrypto"
)
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(acl_codec_fuzz http_mtp_request_fuzz camera_frame_fuzz
                                     sphero_response_fuzz policy_file_fuzz tls_handshake_fuzz)
pids=()
for target in "${targets[@]}"; do
  [ -n "${sources[$target]+x}" ] || { echo "fuzz/build.sh: unknown target $target" >&2; exit 2; }
  # shellcheck disable=SC2086  # the source lists split on white space
  clang++ "${flags[@]}" "$root/fuzz/$target.cc" ${sources[$target]} -o "$out/$target" &
  pids+=($!)
  if [ ${#pids[@]} -ge 2 ]; then wait "${pids[0]}"; pids=("${pids[@]:1}"); fi  # two at a time
done
for pid in "${pids[@]}"; do wait "$pid"; done
printf "$out/%s\n" "${targets[@]}"
