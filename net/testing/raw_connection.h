#pragma once
/// \file
/// For tests and benchmarks: a plain TCP connection to 127.0.0.1 that sends exactly the bytes it
/// is given (half a request, a slow drip, an oversize head) and reads what comes back with a
/// deadline, so a test can act as a hostile client and still never hang.

#include <chrono>
#include <optional>
#include <string>
#include <string_view>

namespace coral::net::testing {

class RawConnection {
 public:
  /// Connects to 127.0.0.1:`port`; throws core::Error when it cannot.
  explicit RawConnection(int port);
  ~RawConnection();
  RawConnection(RawConnection&& other) noexcept;
  RawConnection& operator=(RawConnection&&) = delete;
  RawConnection(const RawConnection&) = delete;

  /// Sends all of `bytes` (blocking); false if the peer closed or reset.
  bool send(std::string_view bytes);
  /// Reads until one whole response (head and Content-Length body) arrived, the peer closed, or
  /// `timeout` passed; returns what arrived (nullopt when nothing did).
  std::optional<std::string> read_response(std::chrono::milliseconds timeout);
  /// Waits up to `timeout` for bytes and returns those of one read (nullopt at a close or the
  /// timeout).
  std::optional<std::string> read_some(std::chrono::milliseconds timeout);
  /// Waits up to `timeout` for the peer to close; true if it did (what it sent is discarded).
  bool wait_closed(std::chrono::milliseconds timeout);
  int fd() const { return fd_; }

 private:
  int fd_ = -1;
};

/// Whether `text` holds one whole response: its head and as much body as Content-Length says.
bool response_complete(const std::string& text);

/// The status code of a response ("HTTP/1.1 200 OK…" → 200); 0 if it is none.
int status_of(std::string_view response);

}  // namespace coral::net::testing
