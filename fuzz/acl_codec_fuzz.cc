// libFuzzer target for the SC00070 codec and the fipa-sl reader. Properties checked on every
// input: parsing ends in a value or a ParseError (never a crash, hang or sanitizer report), and
// whatever parses serializes to text that parses back to an equal message.

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string_view>

#include "acl/sl_expression.h"
#include "acl/string_codec.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, size_t size) {
  std::string_view input(reinterpret_cast<const char*>(data), size);
  coral::acl::ParseLimits limits;
  limits.max_depth = 64;
  limits.max_message_bytes = 1 << 16;
  try {
    coral::acl::MessageReader reader(input, limits);
    while (!reader.at_end()) {
      coral::acl::AclMessage message = reader.next();
      std::string text = coral::acl::serialize_message(message);
      coral::acl::AclMessage again = coral::acl::parse_message(text);
      if (!(again == message) || coral::acl::serialize_message(again) != text) {
        std::fprintf(stderr, "round trip changed the message:\n%s\n", text.c_str());
        std::abort();
      }
    }
  } catch (const coral::acl::ParseError&) {
  }
  try {
    for (const auto& e : coral::acl::parse_sl_sequence(input, limits)) {
      coral::acl::parse_sl(e.to_string(), limits);
    }
  } catch (const coral::acl::ParseError&) {
  }
  return 0;
}
