// Codec throughput: parses and serializations per second of a typical ~300-byte ACL message.
// Usage: acl_bench [seconds-per-measurement]   Prints a readable summary and a JSON line.

#include <cstdio>
#include <cstdlib>

#include "acl/codec_benchmark.h"

int main(int argc, char** argv) {
  double seconds = argc > 1 ? std::atof(argv[1]) : 2.0;
  auto r = coral::acl::run_codec_benchmark(coral::acl::typical_message(), seconds);
  std::printf("message bytes: %zu\n", r.message_bytes);
  std::printf("parse:     %.0f messages/s (%.0f MB/s)\n", r.parses_per_second,
              r.parses_per_second * r.message_bytes / 1e6);
  std::printf("serialize: %.0f messages/s (%.0f MB/s)\n", r.serializations_per_second,
              r.serializations_per_second * r.message_bytes / 1e6);
  std::printf("{\"message_bytes\": %zu, \"parse_per_s\": %.0f, \"serialize_per_s\": %.0f}\n",
              r.message_bytes, r.parses_per_second, r.serializations_per_second);
  return 0;
}
