#pragma once
/// \file
/// For tests and benchmarks: a flood of TLS handshakes (issue 33, part 5). One thread keeps
/// `count` handshakes going to 127.0.0.1:port over non-blocking sockets; each connection, once
/// its handshake is done (or failed), is closed and replaced by a new one, so the server does a
/// whole handshake's work again and again.

#include <atomic>
#include <cstdint>
#include <memory>
#include <thread>

#include "net/tls.h"

namespace coral::net::testing {

class HandshakeFlood {
 public:
  /// Starts flooding at once, as `context`'s client.
  HandshakeFlood(int port, int count, std::shared_ptr<TlsContext> context);
  /// Stops and closes every connection.
  ~HandshakeFlood();
  HandshakeFlood(const HandshakeFlood&) = delete;
  HandshakeFlood& operator=(const HandshakeFlood&) = delete;
  /// Handshakes the client saw complete.
  std::uint64_t completed() const { return completed_; }

 private:
  void run();
  int port_, count_;
  std::shared_ptr<TlsContext> context_;
  std::atomic<bool> stop_{false};
  std::atomic<std::uint64_t> completed_{0};
  std::thread thread_;
};

}  // namespace coral::net::testing
