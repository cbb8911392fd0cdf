#pragma once
/// \file
/// Codec throughput measurement shared by `coral acl bench` and bench/acl_bench.cc.

#include <string>

namespace coral::acl {

/// Throughput of parse and serialize on one message.
struct CodecBenchmarkResult {
  size_t message_bytes = 0;
  double parses_per_second = 0;
  double serializations_per_second = 0;
};

/// A typical platform message (~300 bytes): a robot's fipa-sl request to the broker.
std::string typical_message();

/// Parses and serializes `message` repeatedly for about `seconds` each (single thread).
CodecBenchmarkResult run_codec_benchmark(const std::string& message, double seconds);

}  // namespace coral::acl
