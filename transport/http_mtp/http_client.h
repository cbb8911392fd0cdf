#pragma once
/// \file
/// The HTTP/1.1 client of the HTTP MTP: POSTs to many peers at once from one event-loop thread
/// (poll over non-blocking sockets), so a slow or dead peer never holds up another.
///
/// Contract:
/// - `post()` never blocks; the outcome is reported once, on the client's thread.
/// - Up to `max_connections_per_peer` requests are in flight per peer (host:port); requests that
///   share an ordering key (the MTP uses sender and receiver) go one after another, in order.
/// - Connections are kept alive and reused. A request on a reused connection that the peer
///   closed before answering (EOF or reset before any response byte) is sent once more on a fresh
///   connection; any other fault fails the request. A request is reported delivered only on a
///   2xx status, and failed only when no 2xx came.
/// - Responses are read leniently, as JADE's peers need: a response with neither Content-Length
///   nor chunked coding on a kept-alive connection (JADE's `200 OK`) is complete at its blank
///   line, and what it sends after that (JADE's `<html>…</html>`, with no line end) is skipped up
///   to the next `HTTP/1.` status line; with `Connection: close` (or HTTP/1.0) the body runs to
///   EOF, as RFC 9112 §6.3 says.
/// - HTTPS (`HttpPost::tls`): the connection shakes hands (net/tls.h, the options' `tls` context:
///   its client certificate and whom it trusts; without one, the system's CAs) within
///   `connect_timeout` of its start; a server that is not trusted fails the request, naming why.

#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "net/tls.h"

namespace coral::transport::http_mtp {

/// Knobs of the client; the defaults suit a LAN of agent platforms.
struct HttpClientOptions {
  /// Most requests in flight to one host:port at a time.
  std::size_t max_connections_per_peer = 4;
  /// From starting a connection to having it (TCP handshake).
  std::chrono::milliseconds connect_timeout{3000};
  /// From the request's last byte written to the response's end.
  std::chrono::milliseconds response_timeout{10000};
  /// An idle kept-alive connection is closed after this long.
  std::chrono::milliseconds idle_timeout{30000};
  /// Largest status line plus headers accepted (and lines skipped before them).
  std::size_t max_header_bytes = 64 << 10;
  /// Largest response body read (bodies are only drained; the MTP ignores them).
  std::size_t max_body_bytes = 1 << 20;
  /// HTTPS: this side's certificate and whom it trusts (none: the system's CAs, no certificate).
  std::shared_ptr<net::TlsContext> tls;
};

/// One POST.
struct HttpPost {
  std::string host;
  int port = 0;
  /// The request target, e.g. `/acc`.
  std::string target;
  /// Headers besides Host, Content-Length and Connection, which the client writes.
  std::vector<std::pair<std::string, std::string>> headers;
  std::string body;
  /// Requests with the same key to the same peer are sent one at a time, in order.
  std::string ordering_key;
  /// HTTPS.
  bool tls = false;
};

/// What became of a POST.
struct HttpOutcome {
  /// A 2xx status arrived.
  bool delivered = false;
  /// The status received (0 when none arrived).
  int status = 0;
  /// Why it was not delivered (empty when it was).
  std::string error;
};

/// The parsed head of a response, for the reader below.
struct HttpResponseHead {
  int status = 0;
  std::string reason;
  /// Body length announced (-1: none).
  long long content_length = -1;
  bool chunked = false;
  /// The peer will close after this response (Connection: close, or HTTP/1.0 without keep-alive).
  bool closes = false;
};

/// Reads responses from a byte stream, incrementally (public so that it can be tested alone).
class HttpResponseReader {
 public:
  enum class State { kNeedMore, kComplete, kError };
  explicit HttpResponseReader(std::size_t max_header_bytes = 64 << 10,
                              std::size_t max_body_bytes = 1 << 20)
      : max_header_bytes_(max_header_bytes), max_body_bytes_(max_body_bytes) {}
  /// Consumes bytes from the front of `buffer`; kComplete when a final (non-1xx) response has
  /// ended (bytes after it stay in `buffer`), kError with `error()` set on a malformed one.
  State feed(std::string& buffer);
  /// The peer closed the stream: completes a body that runs to EOF.
  State end_of_stream();
  const HttpResponseHead& head() const { return head_; }
  const std::string& error() const { return error_; }
  /// Ready for the next response on the same connection.
  void reset();

 private:
  enum class Phase { kStatus, kHeaders, kBody, kChunkSize, kChunkData, kChunkTrailer, kToEof };
  State fail(std::string what);
  State parse_header_line(std::string_view line);
  State headers_done();
  std::size_t max_header_bytes_;
  std::size_t max_body_bytes_;
  Phase phase_ = Phase::kStatus;
  HttpResponseHead head_;
  std::string error_;
  std::size_t header_bytes_ = 0;
  std::size_t body_left_ = 0;
  std::size_t body_read_ = 0;
  bool http10_ = false;
  bool keep_alive_ = false;
  bool started_ = false;
};

/// The event-loop client.
class HttpClient {
 public:
  using Callback = std::function<void(const HttpOutcome&)>;
  explicit HttpClient(HttpClientOptions options = {});
  /// Stops: requests not yet answered fail with "the HTTP client stopped".
  ~HttpClient();
  HttpClient(const HttpClient&) = delete;
  HttpClient& operator=(const HttpClient&) = delete;

  /// Queues a POST; `done` runs once, on the client's thread (or at once if stopped).
  void post(HttpPost request, Callback done);
  /// Stops the loop and fails what is pending; idempotent.
  void stop();
  /// Connections opened so far (for tests: reuse means this stays small).
  std::uint64_t connections_opened() const;

 private:
  struct Loop;
  std::unique_ptr<Loop> loop_;
};

}  // namespace coral::transport::http_mtp
