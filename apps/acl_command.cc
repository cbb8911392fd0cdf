// coral acl: the FIPA ACL string codec from the command line (SC00070).
//   coral acl parse [--json]   reads messages from stdin, one after another, prints each normalized
//   coral acl bench            codec throughput on a typical message
// (`coral acl send` is in acl_send_command.cc.)

#include <iostream>
#include <iterator>
#include <string>

#include <nlohmann/json.hpp>

#include "acl/acl_json.h"
#include "acl/codec_benchmark.h"
#include "acl/string_codec.h"
#include "apps/command.h"
#include "core/error.h"

namespace coral::apps {
namespace {

void run_parse(bool json, size_t max_bytes) {
  std::string input((std::istreambuf_iterator<char>(std::cin)), std::istreambuf_iterator<char>());
  acl::ParseLimits limits;
  limits.max_message_bytes = max_bytes;
  acl::MessageReader reader(input, limits);
  size_t count = 0;
  while (!reader.at_end()) {
    acl::AclMessage message;
    try {
      message = reader.next();
    } catch (const acl::ParseError& e) {
      std::cout.flush();
      throw core::Error("stdin: message " + std::to_string(count + 1) + ": " + e.what());
    }
    ++count;
    if (json) {
      std::cout << acl::to_json(message).dump() << "\n";
    } else {
      std::cout << acl::serialize_message(message) << "\n";
    }
  }
  if (count == 0)
    throw core::Error("stdin: no ACL message found",
                      "pipe messages such as (inform :content \"x\")");
}

void run_bench(double seconds, bool json) {
  if (seconds <= 0) throw CLI::ValidationError("--seconds", "must be positive");
  auto r = acl::run_codec_benchmark(acl::typical_message(), seconds);
  if (json) {
    std::cout << nlohmann::json{{"message_bytes", r.message_bytes},
                                {"parses_per_second", r.parses_per_second},
                                {"serializations_per_second", r.serializations_per_second}}
                     .dump()
              << "\n";
    return;
  }
  std::cout << "message: " << r.message_bytes << " bytes\n"
            << "parse:     " << static_cast<long long>(r.parses_per_second) << " messages/s\n"
            << "serialize: " << static_cast<long long>(r.serializations_per_second)
            << " messages/s\n";
}

void setup_acl(CLI::App& root) {
  auto* acl = &command_group(root, "acl",
                             "FIPA ACL messages: parse/normalize, benchmark the codec, send one");

  auto* parse = acl->add_subcommand(
      "parse", "Read ACL messages (SC00070 string form) from stdin and print each normalized");
  auto json = std::make_shared<bool>(false);
  auto max_bytes = std::make_shared<size_t>(acl::ParseLimits{}.max_message_bytes);
  parse->add_flag("--json", *json, "print each message as one line of JSON");
  parse->add_option("--max-bytes", *max_bytes, "largest message accepted (default 64 MiB)")
      ->check(CLI::PositiveNumber);
  parse->callback([json, max_bytes] { run_parse(*json, *max_bytes); });

  auto* bench =
      acl->add_subcommand("bench", "Measure parse and serialize throughput on a typical message");
  auto seconds = std::make_shared<double>(1.0);
  auto bench_json = std::make_shared<bool>(false);
  bench->add_option("--seconds", *seconds, "time per measurement (default 1)");
  bench->add_flag("--json", *bench_json, "print JSON");
  bench->callback([seconds, bench_json] { run_bench(*seconds, *bench_json); });
}

}  // namespace

CORAL_REGISTER_COMMAND("acl", setup_acl);

}  // namespace coral::apps
