// libFuzzer target for what the ACC reads off the network: the HTTP/1.1 request (request line,
// headers, Content-Length body; net/http_request_parser.h) fed in pieces of a size the input
// chooses, then the MIME multipart body, the XML envelope and the ACL payload
// (transport/http_mtp/acc_request.h). Properties checked on every input: no crash, hang or
// sanitizer report; the parser never consumes more than it was given, stops at the end of a
// request, and hands over exactly Content-Length body bytes; the ACC's reading never throws; an
// envelope it accepts writes to XML that reads back equal.

#include <charconv>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>

#include "net/http_request_parser.h"
#include "transport/http_mtp/acc_request.h"

namespace {

void check(bool condition, const char* what) {
  if (!condition) {
    std::fprintf(stderr, "property violated: %s\n", what);
    std::abort();
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, size_t size) {
  if (size == 0) return 0;
  // The first byte: how the stream is cut (1..64 bytes a piece) and whether the limits are
  // small (so that the fuzzer reaches them).
  const std::size_t piece = (data[0] & 0x3f) + 1;
  coral::net::HttpLimits limits;
  if (data[0] & 0x40) {
    limits.max_request_line = 64;
    limits.max_header_bytes = 256;
    limits.max_headers = 8;
    limits.max_body_bytes = 1024;
  }
  std::string_view stream(reinterpret_cast<const char*>(data) + 1, size - 1);
  coral::net::HttpRequestParser parser(limits);
  using State = coral::net::HttpRequestParser::State;
  while (!stream.empty()) {
    std::string_view chunk = stream.substr(0, piece);
    std::size_t used = parser.feed(chunk);
    check(used <= chunk.size(), "consumed more than given");
    stream.remove_prefix(used);
    const State state = parser.state();
    if (state == State::kError) {
      check(parser.error_status() >= 400 && parser.error_status() < 600, "error status");
      check(!parser.error().empty(), "error without a message");
      break;
    }
    if (state == State::kComplete) {
      const coral::net::HttpRequest& request = parser.request();
      check(!request.method.empty() && !request.path.empty(), "request without method or path");
      std::string_view length = request.header("Content-Length");
      std::size_t announced = 0;
      std::from_chars(length.data(), length.data() + length.size(), announced);  // 0614 = 614
      check(request.body.size() == announced, "body length differs from Content-Length");
      auto read =
          coral::transport::http_mtp::read_acc_post(request.header("Content-Type"), request.body);
      if (auto* post = std::get_if<coral::transport::http_mtp::AccPost>(&read)) {
        auto again = coral::transport::http_mtp::parse_envelope(
            coral::transport::http_mtp::envelope_to_xml(post->envelope));
        check(again == post->envelope, "envelope changed by writing and reading it");
      } else {
        const auto& refusal = std::get<coral::transport::http_mtp::AccResponse>(read);
        check(refusal.status == 400 || refusal.status == 415, "ACC refusal status");
      }
      parser.reset();  // Pipelined: the next request follows.
      continue;
    }
    if (used == 0) break;  // Cannot happen with bytes left; guards against a hang.
  }
  return 0;
}
