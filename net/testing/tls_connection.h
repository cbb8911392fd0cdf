#pragma once
/// \file
/// For tests and benchmarks: a TLS client connection to 127.0.0.1 that does one thing at a time
/// (handshake, send, read one response) with a deadline on each, so a test can speak HTTPS to a
/// server — as a trusted client, a stranger, or one without a certificate — and never hang.

#include <chrono>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include "net/testing/raw_connection.h"
#include "net/tls.h"

namespace coral::net::testing {

class TlsConnection {
 public:
  /// Connects (TCP) to 127.0.0.1:`port`; the handshake waits for handshake().
  TlsConnection(int port, const std::shared_ptr<TlsContext>& context,
                std::chrono::milliseconds timeout = std::chrono::milliseconds(5000));
  /// True once the handshake is complete; false (see error()) when it failed or timed out.
  bool handshake();
  /// Sends all of `bytes`; false if the connection failed.
  bool send(std::string_view bytes);
  /// Reads one whole response (as RawConnection::read_response); nullopt when nothing came.
  std::optional<std::string> read_response();
  /// Waits for the server to end the TLS (close_notify or an alert) and close the connection;
  /// true if it did.
  bool wait_closed();
  const std::string& error() const { return session_->error(); }
  TlsSession& session() { return *session_; }
  int fd() const { return raw_.fd(); }

 private:
  RawConnection raw_;
  std::unique_ptr<TlsSession> session_;
};

}  // namespace coral::net::testing
