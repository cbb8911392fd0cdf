// Codec throughput: parses and serializations per second of a typical ~300-byte ACL message.
// Usage: acl_bench [seconds-per-measurement]  (prints one line per measurement, and JSON).

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "acl/string_codec.h"

namespace {

using Clock = std::chrono::steady_clock;

std::string typical_message() {
  using namespace coral::acl;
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

template <class F>
double rate(double seconds, F&& step) {
  long iterations = 0;
  auto start = Clock::now();
  auto deadline = start + std::chrono::duration<double>(seconds);
  while (Clock::now() < deadline) {
    for (int i = 0; i < 1000; ++i) step();
    iterations += 1000;
  }
  double elapsed = std::chrono::duration<double>(Clock::now() - start).count();
  return iterations / elapsed;
}

}  // namespace

int main(int argc, char** argv) {
  double seconds = argc > 1 ? std::atof(argv[1]) : 2.0;
  std::string text = typical_message();
  coral::acl::AclMessage parsed = coral::acl::parse_message(text);
  volatile size_t sink = 0;
  double parse_rate =
      rate(seconds, [&] { sink = sink + coral::acl::parse_message(text).content.size(); });
  std::string out;
  double serialize_rate = rate(seconds, [&] {
    out.clear();
    coral::acl::serialize_message(parsed, out);
    sink = sink + out.size();
  });
  std::printf("message bytes: %zu\n", text.size());
  std::printf("parse:     %.0f messages/s (%.1f MB/s)\n", parse_rate,
              parse_rate * text.size() / 1e6);
  std::printf("serialize: %.0f messages/s (%.1f MB/s)\n", serialize_rate,
              serialize_rate * text.size() / 1e6);
  std::printf("{\"message_bytes\": %zu, \"parse_per_s\": %.0f, \"serialize_per_s\": %.0f}\n",
              text.size(), parse_rate, serialize_rate);
  return 0;
}
