// libFuzzer target for what the ACC's TLS reads before it trusts anyone (issue 33, part 5): a
// client's handshake bytes (ClientHello and whatever follows) fed in pieces of a size the input
// chooses to a server session (net/tls.h) over a socketpair, the server requiring a client
// certificate on its friend list. Properties checked on every input: no crash, hang, leak or
// sanitizer report; the session never becomes established (no input can show the friend's
// certificate and prove it holds the friend's key); a failure always says why.

#include <sys/socket.h>
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <memory>

#include "net/testing/test_pki.h"
#include "net/tls.h"

namespace {

void check(bool condition, const char* what) {
  if (!condition) {
    std::fprintf(stderr, "property violated: %s\n", what);
    std::abort();
  }
}

const std::shared_ptr<coral::net::TlsContext>& server() {
  static coral::net::testing::TestPki pki;
  static const auto context = coral::net::TlsContext::server(
      {pki.crt("server"), pki.key("server"), {}, pki.crt("friend"), true});
  return context;
}

void drain(int fd) {  // what the server answers: read and dropped, so that it never waits
  char buffer[16384];
  while (::read(fd, buffer, sizeof buffer) > 0) {
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, size_t size) {
  if (size == 0) return 0;
  const std::size_t piece = static_cast<std::size_t>(data[0] & 0x7f) * 8 + 1;  // 1..1017 bytes
  int fds[2];
  check(::socketpair(AF_UNIX, SOCK_STREAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0, fds) == 0,
        "a socketpair");
  {
    coral::net::TlsSession session(server(), fds[0]);
    using Status = coral::net::TlsSession::Status;
    Status status = Status::kWantRead;
    for (std::size_t at = 1; at < size && status == Status::kWantRead;) {
      const std::size_t n = std::min(piece, size - at);
      check(::write(fds[1], data + at, n) == static_cast<ssize_t>(n), "the socketpair takes it");
      at += n;
      status = session.handshake();
      drain(fds[1]);
    }
    if (status == Status::kWantRead) {  // the client is done: it closes
      ::shutdown(fds[1], SHUT_WR);
      status = session.handshake();
    }
    check(!session.established(), "a handshake without the friend's key was established");
    check(status != Status::kFailed || !session.error().empty(), "a failure says why");
  }
  ::close(fds[0]);
  ::close(fds[1]);
  return 0;
}
