#include "acl/codec_benchmark.h"

#include <chrono>

#include "acl/string_codec.h"

namespace coral::acl {
namespace {

template <class F>
double rate(double seconds, F&& step) {
  using Clock = std::chrono::steady_clock;
  long iterations = 0;
  auto start = Clock::now();
  auto deadline = start + std::chrono::duration<double>(seconds);
  do {
    for (int i = 0; i < 1000; ++i) step();
    iterations += 1000;
  } while (Clock::now() < deadline);
  return iterations / std::chrono::duration<double>(Clock::now() - start).count();
}

}  // namespace

std::string typical_message() {
  AclMessage m(Performative::kRequest);
  m.sender = AgentId("robot1@coral", {"http://192.168.1.10:7778/acc"});
  m.receivers = {AgentId("broker@coral")};
  m.content = "((action (agent-identifier :name broker@coral) (roll 80 270)))";
  m.language = "fipa-sl";
  m.ontology = "sphero";
  m.protocol = "fipa-request";
  m.conversation_id = "c-1797078901308";
  m.reply_with = "r-42";
  return serialize_message(m);
}

CodecBenchmarkResult run_codec_benchmark(const std::string& message, double seconds) {
  CodecBenchmarkResult result;
  result.message_bytes = message.size();
  AclMessage parsed = parse_message(message);
  volatile size_t sink = 0;
  result.parses_per_second =
      rate(seconds, [&] { sink = sink + parse_message(message).content.size(); });
  std::string out;
  result.serializations_per_second = rate(seconds, [&] {
    out.clear();
    serialize_message(parsed, out);
    sink = sink + out.size();
  });
  return result;
}

}  // namespace coral::acl
