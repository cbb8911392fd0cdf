#pragma once
/// \file
/// An incremental HTTP/1.1 request reader (RFC 9112) with hard limits, for servers that face a
/// hostile network: it never holds more than the limits allow, and a request beyond them is
/// refused as soon as the limit is crossed, with the status a server should answer:
/// - a request line longer than `max_request_line` → 414 (RFC 9112 §3);
/// - a head (request line and headers) longer than `max_header_bytes`, or more than
///   `max_headers` fields → 431 (RFC 6585 §5);
/// - a Content-Length above `max_body_bytes` → 413, decided at the end of the head, before any
///   byte of the body is read;
/// - Transfer-Encoding (chunked uploads) → 501; anything malformed → 400; each naming what was
///   wrong.
///
/// Accepted as RFC 9112 says a server should: empty lines before a request line (§2.2; JADE
/// sends a CRLF beyond Content-Length), bare LF line ends, the origin form (`/acc?x`) and the
/// absolute form (`http://host:port/acc`, §3.2.2) of the target.

#include <cstddef>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace coral::net {

/// The limits of one request.
struct HttpLimits {
  std::size_t max_request_line = 8 << 10;
  std::size_t max_header_bytes = 32 << 10;  ///< request line and headers together
  std::size_t max_headers = 100;
  std::size_t max_body_bytes = 16 << 20;
};

/// One request as read.
struct HttpRequest {
  std::string method;
  std::string target;  ///< as sent
  std::string path;    ///< the target's path, without authority and query (still %-encoded)
  std::string query;   ///< after '?', empty if none
  int minor_version = 1;
  std::vector<std::pair<std::string, std::string>> headers;  ///< in order, as sent
  std::string body;
  std::string remote;  ///< the peer's address, "ip:port" (set by the server)
  /// Over TLS, the subject (RFC 4514) of the client's trusted certificate; empty without one.
  std::string subject;

  /// The value of the first header named `name` (case-insensitive); empty if none.
  std::string_view header(std::string_view name) const;
  bool has_header(std::string_view name) const;
  /// Whether the client asked to close after this request (Connection: close, or HTTP/1.0
  /// without keep-alive).
  bool wants_close() const;
};

/// The query string's parameters, %-decoded ('+' is a space), in order. Throws core::Error
/// naming a malformed %-escape.
std::vector<std::pair<std::string, std::string>> parse_query(std::string_view query);

/// Reads one request at a time from a byte stream.
class HttpRequestParser {
 public:
  enum class State {
    kIdle,      ///< nothing of a request yet (empty lines only)
    kHead,      ///< reading the request line and headers
    kBody,      ///< the head is complete and valid; reading the body
    kComplete,  ///< request() is ready; bytes after it are not consumed
    kError      ///< error_status() and error() say why; the connection should be closed
  };
  explicit HttpRequestParser(HttpLimits limits = {}) : limits_(limits) {}

  /// Consumes bytes of `data` from its front and returns how many; stops after a complete
  /// request (the rest belongs to the next one) or at an error.
  std::size_t feed(std::string_view data);
  State state() const { return state_; }
  /// Body bytes still to come (in kBody).
  std::size_t body_left() const { return body_left_; }
  /// The head asked `Expect: 100-continue` (meaningful from kBody on).
  bool expects_continue() const { return expects_continue_; }
  const HttpRequest& request() const { return request_; }
  HttpRequest& request() { return request_; }
  int error_status() const { return error_status_; }
  const std::string& error() const { return error_; }
  /// Ready for the next request on the same connection.
  void reset();

 private:
  std::size_t fail(int status, std::string what, std::size_t consumed);
  bool parse_head();
  bool parse_request_line(std::string_view line);
  bool parse_target();

  HttpLimits limits_;
  State state_ = State::kIdle;
  std::string head_;
  HttpRequest request_;
  std::size_t body_left_ = 0;
  bool expects_continue_ = false;
  int error_status_ = 0;
  std::string error_;
};

}  // namespace coral::net
