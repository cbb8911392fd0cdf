#!/usr/bin/env bash
# Builds the codec fuzz target with clang's libFuzzer, ASan and UBSan into build-fuzz/.
# Usage: fuzz/build.sh            then  build-fuzz/acl_codec_fuzz -runs=10000000 fuzz/corpus
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
out="${1:-$root/build-fuzz}"
mkdir -p "$out"
sources=(performative agent_id date_time acl_message lexer string_codec sl_expression)
clang++ -std=c++20 -O1 -g -fno-omit-frame-pointer -fsanitize=fuzzer,address,undefined \
  -fno-sanitize-recover=undefined -I"$root" -I/usr/include \
  "$root/fuzz/acl_codec_fuzz.cc" $(printf "$root/acl/%s.cc " "${sources[@]}") -o "$out/acl_codec_fuzz"
echo "$out/acl_codec_fuzz"
