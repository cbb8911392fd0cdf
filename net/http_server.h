#pragma once
/// \file
/// An HTTP/1.1 server that keeps serving on a hostile network (the ACC of the HTTP MTP and the
/// dashboard use it). One event-loop thread (epoll over non-blocking sockets) reads and writes
/// every connection, so a slow or stuck client costs a few hundred bytes of memory and never
/// holds up another; complete requests go to a small pool of handler threads.
///
/// Contract:
/// - Requests are bounded (`HttpLimits`): beyond a limit the client gets 414, 431 or 413 (501
///   for Transfer-Encoding, 400 for a malformed request) at once, naming the limit, and the
///   connection is closed — a 413 is sent on the head, before any byte of the body is read.
/// - Deadlines, checked every `tick`: the head must arrive within `header_timeout` of its first
///   byte; the body must progress (a byte at least every `body_timeout`) and end within
///   `body_timeout` + length / `min_body_rate`; a kept-alive connection between requests is
///   closed after `idle_timeout`; a response that makes no write progress for `write_timeout`
///   is dropped. A late client is answered 408 (when it is still reading) and closed.
/// - At most `max_connections` are open. A connection beyond the cap takes the place of the
///   one that does least: an idle kept-alive one first (the longest idle), then the oldest of
///   those that said nothing yet or are still reading their head, then the oldest reading its
///   body; connections being
///   answered or streaming are never dropped for another. When none can go, the newcomer gets
///   503 and is closed.
/// - The handler runs on a handler thread and returns the response; a response with `stream`
///   set is a stream: the head is sent (no Content-Length, Connection: close), then `stream` is
///   called once (on the loop thread: it must only keep the HttpStream) and whatever the
///   stream's writer writes follows, until either side closes.
/// - TLS (`tls` set, net/tls.h): the handshake runs on `handshake_threads` of its own (at a lower
///   priority, nice +10), never on the loop, so a flood of handshakes takes only the CPU that
///   the established connections leave; a client's TLS session begins only once its whole
///   ClientHello has arrived (until then its bytes stay in the kernel, as a slowloris's do); a
///   handshake counts as the head of the first request: it must end within `header_timeout` of
///   the accept, and a connection still shaking hands is, under
///   the cap, one that said nothing yet. A failed handshake (an untrusted or missing client
///   certificate, garbage, a truncated one) closes the connection and is counted; renegotiation is
///   refused. A client's trusted certificate's subject reaches the handler as
///   `HttpRequest::subject`.
/// - Answers `Connection: close` when the client asks for it or after an error; otherwise keeps
///   the connection for the next request (pipelined requests are answered in order).

#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "net/http_request_parser.h"
#include "net/tls.h"

namespace coral::net {

class HttpStream;

/// What a handler answers.
struct HttpResponse {
  int status = 200;
  std::string content_type = "text/plain";
  std::string body;
  /// Headers besides Content-Type, Content-Length and Connection, which the server writes.
  std::vector<std::pair<std::string, std::string>> headers;
  /// Set: a stream (see the file comment); `body` is sent first.
  std::function<void(std::shared_ptr<HttpStream>)> stream;

  static HttpResponse text(int status, std::string body);
};

/// The writing end of a streamed response; thread-safe; may outlive the server.
class HttpStream {
 public:
  /// Queues bytes for the client; false once the stream is closed (by either side, or because
  /// the client read too slowly: more than `max_stream_backlog` bytes waiting).
  bool write(std::string_view bytes);
  /// Ends the stream (the connection is closed after what was queued).
  void close();
  bool closed() const { return closed_.load(); }

 private:
  friend class HttpServer;
  struct Shared;
  HttpStream(std::shared_ptr<Shared> shared, std::uint64_t connection)
      : shared_(std::move(shared)), connection_(connection) {}
  std::shared_ptr<Shared> shared_;
  std::uint64_t connection_;
  std::atomic<bool> closed_{false};
  std::atomic<std::size_t> backlog_{0};
};

/// Knobs of the server; the defaults suit a lab network.
struct HttpServerOptions {
  HttpLimits limits;
  std::chrono::milliseconds header_timeout{10000};
  std::chrono::milliseconds body_timeout{10000};
  /// Bytes per second a body must average beyond `body_timeout` (a 16 MiB body gets 10 s +
  /// 256 s at the default).
  std::size_t min_body_rate = 64 << 10;
  std::chrono::milliseconds idle_timeout{15000};
  std::chrono::milliseconds write_timeout{10000};
  std::size_t max_connections = 1024;
  int handler_threads = 2;
  /// Bytes a stream may have waiting for a slow reader before it is closed.
  std::size_t max_stream_backlog = 4 << 20;
  /// How often deadlines are checked.
  std::chrono::milliseconds tick{50};
  /// Set: HTTPS (the context's certificate, key and trust; net/tls.h).
  std::shared_ptr<TlsContext> tls;
  /// Threads that run TLS handshakes (with `tls`).
  int handshake_threads = 1;
  /// Called (on the loop thread) when a TLS handshake fails: the client's address and why.
  std::function<void(const std::string& remote, const std::string& error)> on_tls_failure;
};

/// Counters, for tests and benchmarks.
struct HttpServerStatistics {
  std::uint64_t accepted = 0;
  std::uint64_t requests = 0;
  std::uint64_t refused = 0;      ///< answered 4xx/5xx by the server itself (limits, malformed)
  std::uint64_t timed_out = 0;    ///< closed by a deadline
  std::uint64_t evicted = 0;      ///< closed to make room under the cap
  std::uint64_t turned_away = 0;  ///< answered 503: the cap was full of busy connections
  std::uint64_t handshakes = 0;   ///< TLS handshakes completed
  std::uint64_t tls_failed = 0;   ///< TLS handshakes or sessions that failed (closed)
  std::size_t open = 0;
};

class HttpServer {
 public:
  using Handler = std::function<HttpResponse(const HttpRequest&)>;
  /// `handler` must be thread-safe (it runs on several handler threads); an exception from it
  /// becomes a 500 naming it.
  HttpServer(Handler handler, HttpServerOptions options = {});
  /// Stops.
  ~HttpServer();
  HttpServer(const HttpServer&) = delete;
  HttpServer& operator=(const HttpServer&) = delete;

  /// Binds `host`:`port` (0: any free port, see port()) and starts serving; throws core::Error
  /// naming the address when it cannot be bound.
  void start(const std::string& host, int port);
  /// Closes every connection and the listening socket, ends every stream, joins the threads;
  /// idempotent. Requests being handled finish on their handler thread first, and their answers
  /// are written before the connections close.
  void stop();
  int port() const { return port_; }
  HttpServerStatistics statistics() const;

 private:
  struct Loop;
  Handler handler_;
  HttpServerOptions options_;
  int port_ = 0;
  std::unique_ptr<Loop> loop_;
};

/// The reason phrase of a status code ("OK", "Payload Too Large", …).
std::string_view reason_phrase(int status);

}  // namespace coral::net
