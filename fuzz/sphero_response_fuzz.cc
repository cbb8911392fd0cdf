// libFuzzer target for the Sphero API v1 decoders (robots/sphero/packet.h): what a robot (or
// anything on its link) sends — simple responses and asynchronous messages — and, for the
// stand-ins, commands. Properties checked on every input: decoding ends in a value or a
// core::Error (never a crash or sanitizer report), and a packet that decodes encodes back to the
// same bytes (the decoders are exact: start bytes, length and checksum).

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <span>

#include "core/error.h"
#include "robots/sphero/packet.h"

namespace sphero = coral::robots::sphero;

namespace {

void check(bool condition, const char* what) {
  if (!condition) {
    std::fprintf(stderr, "property violated: %s\n", what);
    std::abort();
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, size_t size) {
  std::span<const std::uint8_t> packet(data, size);
  const sphero::Bytes bytes(data, data + size);
  try {
    check(sphero::encode(sphero::decode_message(packet)) == bytes, "message round trip");
  } catch (const coral::core::Error&) {
  }
  try {
    check(sphero::encode(sphero::decode_command(packet)) == bytes, "command round trip");
  } catch (const coral::core::Error&) {
  }
  return 0;
}
