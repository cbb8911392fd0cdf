#include "net/testing/tls_connection.h"

#include <sys/socket.h>
#include <sys/time.h>

#include <cerrno>

namespace coral::net::testing {

TlsConnection::TlsConnection(int port, const std::shared_ptr<TlsContext>& context,
                             std::chrono::milliseconds timeout)
    : raw_(port), session_(std::make_unique<TlsSession>(context, raw_.fd(), "127.0.0.1")) {
  // A blocking socket whose reads and writes give up after `timeout`: each step has a deadline.
  timeval tv{static_cast<time_t>(timeout.count() / 1000),
             static_cast<suseconds_t>(timeout.count() % 1000 * 1000)};
  ::setsockopt(raw_.fd(), SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof tv);
  ::setsockopt(raw_.fd(), SOL_SOCKET, SO_SNDTIMEO, &tv, sizeof tv);
}

bool TlsConnection::handshake() { return session_->handshake() == TlsSession::Status::kDone; }

bool TlsConnection::send(std::string_view bytes) {
  while (!bytes.empty()) {
    auto r = session_->write(bytes.data(), bytes.size());
    if (r.status != TlsSession::Status::kDone) return false;
    bytes.remove_prefix(r.bytes);
  }
  return true;
}

std::optional<std::string> TlsConnection::read_response() {
  std::string text;
  while (!response_complete(text)) {
    char buffer[16384];
    auto r = session_->read(buffer, sizeof buffer);
    if (r.status != TlsSession::Status::kDone) break;
    text.append(buffer, r.bytes);
  }
  if (text.empty()) return std::nullopt;
  return text;
}

bool TlsConnection::wait_closed() {
  for (;;) {
    char buffer[4096];
    auto r = session_->read(buffer, sizeof buffer);
    if (r.status == TlsSession::Status::kClosed || r.status == TlsSession::Status::kFailed) {
      // The TLS ended (an alert, close_notify): wait for the TCP close, the server's last act.
      for (;;) {
        ssize_t n = ::recv(raw_.fd(), buffer, sizeof buffer, 0);
        if (n == 0 || (n < 0 && errno != EAGAIN && errno != EWOULDBLOCK && errno != EINTR))
          return true;
        if (n < 0 && errno != EINTR) return false;  // timed out
      }
    }
    if (r.status != TlsSession::Status::kDone) return false;  // timed out
  }
}

}  // namespace coral::net::testing
