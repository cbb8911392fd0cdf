#pragma once
/// \file
/// For tests: peers that speak HTTP over real sockets exactly as a JADE 4.6.5 platform does
/// (jade.mtp.http, FIPA.md), so coral's HTTP MTP is tested against JADE's bytes, not through
/// internal functions.
/// - `JadeLikeServer` answers every POST with JADE's exact `200 OK`: `Content-Type: text/html`,
///   `Cache-Control: no-cache`, `Connection: Keep-Alive`, no Content-Length, then the body
///   `<html><body><h1>200 OK</h1></body></html>` and CRLF; it keeps the connection open.
/// - `JadeLikeClient` sends POSTs on one kept-alive connection, each followed by the CRLF that
///   JADE's writer appends beyond Content-Length, and reads each answer as JADE's client does:
///   it skips lines until one starts with `HTTP/1.`, reads the header lines up to the blank line
///   and never reads a body.
/// Every wait is bounded by a deadline (poll), never a sleep.

#include <chrono>
#include <condition_variable>
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

namespace coral::transport::testing {

/// The JADE capture of data/jade_http_mtp_inform.txt as it was on the wire.
struct JadeCapture {
  std::string request_line;                    ///< `POST http://127.0.0.1:9000/acc HTTP/1.1`
  std::map<std::string, std::string> headers;  ///< as sent
  std::string body;     ///< CRLF framing restored, exactly Content-Length bytes
  std::string payload;  ///< the ACL part
  /// The whole request: request line, headers (CRLF) and body.
  std::string bytes() const;
};
/// Reads the capture (the file shows LF line ends; on the wire HTTP headers and MIME framing
/// end in CRLF while the XML envelope and the ACL keep their own LF).
JadeCapture read_jade_capture(const std::string& path);

/// One request a peer received.
struct ReceivedRequest {
  std::string request_line;
  std::map<std::string, std::string> headers;  ///< names as sent
  std::string body;
  int connection = 0;  ///< 1 for the first connection accepted, and so on
};

/// How the server behaves.
enum class JadeServerMode {
  kJade,              ///< answer as JADE does, keep the connection open
  kCloseAfterAnswer,  ///< answer, then close the connection (an idle kept-alive one dropped)
  kDropSecond,        ///< answer the first request of a connection, close on the second unread
  kNeverAnswer,       ///< read requests, never answer (a stalled peer)
};

/// A listening peer on 127.0.0.1 and a free port.
class JadeLikeServer {
 public:
  explicit JadeLikeServer(JadeServerMode mode = JadeServerMode::kJade);
  ~JadeLikeServer();
  JadeLikeServer(const JadeLikeServer&) = delete;
  JadeLikeServer& operator=(const JadeLikeServer&) = delete;

  int port() const { return port_; }
  /// http://127.0.0.1:PORT/acc
  std::string url() const;
  /// Waits until `count` requests were received (false at the deadline).
  bool wait_for_requests(std::size_t count, std::chrono::milliseconds timeout);
  std::vector<ReceivedRequest> requests() const;
  int connections() const;

 private:
  void accept_loop();
  void serve(int fd, int connection);

  JadeServerMode mode_;
  int listen_fd_ = -1;
  int port_ = 0;
  int stop_pipe_[2] = {-1, -1};
  mutable std::mutex mutex_;
  std::condition_variable received_;
  std::vector<ReceivedRequest> requests_;
  int connections_ = 0;
  std::vector<std::thread> threads_;
  std::thread acceptor_;
};

/// A client on one kept-alive connection.
class JadeLikeClient {
 public:
  /// Connects to 127.0.0.1:port; throws core::Error if it cannot.
  explicit JadeLikeClient(int port);
  ~JadeLikeClient();
  JadeLikeClient(const JadeLikeClient&) = delete;
  JadeLikeClient& operator=(const JadeLikeClient&) = delete;

  /// Sends a request's bytes and, as JADE does, CRLF after them.
  void send(const std::string& bytes);
  /// Reads one answer JADE's way; the status code, or nullopt at the deadline or on EOF.
  /// `skipped` receives the lines skipped before the status line, `headers` the header lines.
  std::optional<int> read_status(std::chrono::milliseconds timeout,
                                 std::vector<std::string>* skipped = nullptr,
                                 std::map<std::string, std::string>* headers = nullptr);

 private:
  std::optional<std::string> read_line(std::chrono::steady_clock::time_point deadline);
  int fd_ = -1;
  std::string buffer_;
};

}  // namespace coral::transport::testing
