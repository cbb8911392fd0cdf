#include "transport/http_mtp/http_client.h"

#include <fcntl.h>
#include <netdb.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/eventfd.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <charconv>
#include <cstring>
#include <deque>
#include <map>
#include <mutex>
#include <set>
#include <thread>

#include "acl/text.h"

namespace coral::transport::http_mtp {

// ---- the response reader ----

namespace {

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r'))
    s.remove_suffix(1);
  return s;
}

bool has_token(std::string_view list, std::string_view token) {
  while (!list.empty()) {
    size_t comma = list.find(',');
    if (acl::equals_ignore_case(trim(list.substr(0, comma)), token)) return true;
    if (comma == std::string_view::npos) break;
    list.remove_prefix(comma + 1);
  }
  return false;
}

// Takes one line (without its LF, and a CR before it) off the front of `buffer`.
bool take_line(std::string& buffer, std::string& line) {
  size_t nl = buffer.find('\n');
  if (nl == std::string::npos) return false;
  size_t end = nl > 0 && buffer[nl - 1] == '\r' ? nl - 1 : nl;
  line.assign(buffer, 0, end);
  buffer.erase(0, nl + 1);
  return true;
}

}  // namespace

void HttpResponseReader::reset() {
  phase_ = Phase::kStatus;
  head_ = {};
  error_.clear();
  header_bytes_ = body_left_ = body_read_ = 0;
  http10_ = keep_alive_ = started_ = false;
}

HttpResponseReader::State HttpResponseReader::fail(std::string what) {
  error_ = std::move(what);
  return State::kError;
}

HttpResponseReader::State HttpResponseReader::parse_header_line(std::string_view line) {
  size_t colon = line.find(':');
  if (colon == std::string_view::npos || colon == 0)
    return fail("malformed response header \"" + std::string(line.substr(0, 80)) + "\"");
  std::string_view name = trim(line.substr(0, colon));
  std::string_view value = trim(line.substr(colon + 1));
  if (acl::equals_ignore_case(name, "Content-Length")) {
    long long n = -1;
    auto [end, ec] = std::from_chars(value.data(), value.data() + value.size(), n);
    if (ec != std::errc() || end != value.data() + value.size() || n < 0)
      return fail("malformed Content-Length \"" + std::string(value) + "\"");
    head_.content_length = n;
  } else if (acl::equals_ignore_case(name, "Transfer-Encoding")) {
    head_.chunked = has_token(value, "chunked");
  } else if (acl::equals_ignore_case(name, "Connection")) {
    if (has_token(value, "close")) head_.closes = true;
    if (has_token(value, "keep-alive")) keep_alive_ = true;
  }
  return State::kNeedMore;
}

HttpResponseReader::State HttpResponseReader::headers_done() {
  if (http10_ && !keep_alive_) head_.closes = true;
  if (head_.status >= 100 &&
      head_.status < 200) {  // Interim (100 Continue): the final one follows.
    phase_ = Phase::kStatus;
    head_ = {};
    return State::kNeedMore;
  }
  if (head_.status == 204 || head_.status == 304) return State::kComplete;
  if (head_.chunked) {
    phase_ = Phase::kChunkSize;
    return State::kNeedMore;
  }
  if (head_.content_length >= 0) {
    if (static_cast<unsigned long long>(head_.content_length) > max_body_bytes_)
      return fail("a response body of " + std::to_string(head_.content_length) +
                  " bytes (more than the " + std::to_string(max_body_bytes_) + "-byte limit)");
    body_left_ = static_cast<std::size_t>(head_.content_length);
    phase_ = Phase::kBody;
    return body_left_ == 0 ? State::kComplete : State::kNeedMore;
  }
  if (head_.closes) {
    phase_ = Phase::kToEof;
    return State::kNeedMore;
  }
  // Kept alive with no framing (JADE's 200 OK): nothing follows the headers.
  return State::kComplete;
}

HttpResponseReader::State HttpResponseReader::feed(std::string& buffer) {
  std::string line;
  for (;;) {
    switch (phase_) {
      case Phase::kStatus:
      case Phase::kHeaders:
      case Phase::kChunkTrailer: {
        if (!take_line(buffer, line)) {
          if (header_bytes_ + buffer.size() > max_header_bytes_)
            return fail("response headers longer than " + std::to_string(max_header_bytes_) +
                        " bytes");
          return State::kNeedMore;
        }
        header_bytes_ += line.size() + 1;
        if (header_bytes_ > max_header_bytes_)
          return fail("response headers longer than " + std::to_string(max_header_bytes_) +
                      " bytes");
        if (phase_ == Phase::kStatus) {
          // What comes before the status line is skipped, as JADE's client skips lines: JADE's
          // server ends its 200 OK with `<html>…</html>` but no Content-Length and no line end,
          // so on a kept-alive connection that body comes glued to the next status line.
          size_t at = line.find("HTTP/1.");
          if (at == std::string::npos) continue;
          line.erase(0, at);
          started_ = true;
          http10_ = line.size() > 7 && line[7] == '0';
          size_t sp = line.find(' ');
          int status = 0;
          if (sp != std::string::npos && line.size() >= sp + 4) {
            auto [end, ec] = std::from_chars(line.data() + sp + 1, line.data() + sp + 4, status);
            if (ec != std::errc() || end != line.data() + sp + 4) status = 0;
          }
          if (status < 100 || status > 999)
            return fail("malformed status line \"" + line.substr(0, 80) + "\"");
          head_.status = status;
          head_.reason = sp + 5 <= line.size() ? line.substr(sp + 5) : std::string();
          phase_ = Phase::kHeaders;
        } else if (phase_ == Phase::kHeaders) {
          if (line.empty()) {
            State s = headers_done();
            if (s != State::kNeedMore) return s;
          } else if (parse_header_line(line) == State::kError) {
            return State::kError;
          }
        } else if (line.empty()) {  // kChunkTrailer: the blank line ends the message.
          return State::kComplete;
        }
        break;
      }
      case Phase::kBody: {
        if (buffer.empty()) return State::kNeedMore;
        size_t n = std::min(body_left_, buffer.size());
        buffer.erase(0, n);
        body_left_ -= n;
        if (body_left_ > 0) return State::kNeedMore;
        if (!head_.chunked) return State::kComplete;
        phase_ = Phase::kChunkData;  // The CRLF after a chunk's data, then the next size line.
        break;
      }
      case Phase::kChunkData: {  // Waiting for the CRLF after a chunk's data.
        if (!take_line(buffer, line)) return State::kNeedMore;
        if (!line.empty()) return fail("chunk data not followed by CRLF");
        phase_ = Phase::kChunkSize;
        break;
      }
      case Phase::kChunkSize: {
        if (!take_line(buffer, line)) {
          if (buffer.size() > 1024) return fail("a chunk size line longer than 1024 bytes");
          return State::kNeedMore;
        }
        std::string_view digits = trim(std::string_view(line).substr(0, line.find(';')));
        std::size_t size = 0;
        auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), size, 16);
        if (digits.empty() || ec != std::errc() || end != digits.data() + digits.size())
          return fail("malformed chunk size \"" + line.substr(0, 40) + "\"");
        body_read_ += size;
        if (body_read_ > max_body_bytes_)
          return fail("a chunked response body over the " + std::to_string(max_body_bytes_) +
                      "-byte limit");
        if (size == 0) {
          phase_ = Phase::kChunkTrailer;
        } else {
          body_left_ = size;
          phase_ = Phase::kBody;
        }
        break;
      }
      case Phase::kToEof: {
        body_read_ += buffer.size();
        buffer.clear();
        if (body_read_ > max_body_bytes_)
          return fail("a response body over the " + std::to_string(max_body_bytes_) +
                      "-byte limit");
        return State::kNeedMore;
      }
    }
  }
}

HttpResponseReader::State HttpResponseReader::end_of_stream() {
  if (phase_ == Phase::kToEof) return State::kComplete;
  return fail(started_ ? "the peer closed the connection in the middle of its response"
                       : "the peer closed the connection without answering");
}

// ---- the event loop ----

namespace {

using Clock = std::chrono::steady_clock;

struct Job {
  HttpPost request;
  HttpClient::Callback done;
  std::string bytes;
  bool retried = false;
};

std::string request_bytes(const HttpPost& r) {
  std::string out;
  out.reserve(r.body.size() + 256);
  out += "POST ";
  out += r.target.empty() ? "/" : r.target;
  out += " HTTP/1.1\r\nHost: ";
  out += r.host;
  out += ':';
  out += std::to_string(r.port);
  out += "\r\n";
  for (const auto& [name, value] : r.headers) {
    out += name;
    out += ": ";
    out += value;
    out += "\r\n";
  }
  out += "Content-Length: ";
  out += std::to_string(r.body.size());
  out += "\r\nConnection: Keep-Alive\r\n\r\n";
  out += r.body;
  return out;
}

}  // namespace

struct HttpClient::Loop {
  enum class ConnState { kConnecting, kHandshaking, kWriting, kReading, kIdle };
  struct Peer;
  struct Connection {
    int fd = -1;
    ConnState state = ConnState::kConnecting;
    std::unique_ptr<Job> job;
    std::size_t written = 0;
    std::string in;
    HttpResponseReader reader;
    bool reused = false;         // A response was read on it before.
    bool got_bytes = false;      // Bytes arrived since the current request was written.
    Clock::time_point deadline;  // Connect, response or idle deadline, by state.
    std::unique_ptr<net::TlsSession> tls;
    bool tls_wants_write = false;  // The handshake waits for the socket to take bytes.
  };
  struct Peer {
    std::string host;
    int port = 0;
    bool tls = false;
    std::deque<std::unique_ptr<Job>> queue;
    std::vector<std::unique_ptr<Connection>> connections;
    std::set<std::string> busy_keys;
  };

  explicit Loop(HttpClientOptions o) : options(o) {
    wake_fd = ::eventfd(0, EFD_NONBLOCK | EFD_CLOEXEC);
    thread = std::thread([this] { run(); });
  }

  HttpClientOptions options;
  std::mutex mutex;
  std::deque<std::unique_ptr<Job>> incoming;
  bool stopping = false;
  int wake_fd = -1;
  std::thread thread;
  std::map<std::string, Peer> peers;  // Touched by the loop thread only.
  std::atomic<std::uint64_t> opened{0};

  void wake() const {
    std::uint64_t one = 1;
    [[maybe_unused]] auto n = ::write(wake_fd, &one, sizeof one);
  }

  std::string url_of(const Peer& p) const {
    return (p.tls ? "https://" : "http://") + p.host + ":" + std::to_string(p.port);
  }

  // The context of HTTPS peers: the options', else (made once) one that trusts the system's CAs.
  const std::shared_ptr<net::TlsContext>& tls_context() {
    if (!options.tls) options.tls = net::TlsContext::client({});
    return options.tls;
  }

  // Bytes from the peer: > 0, 0 at EOF, -1 when none are there yet, -2 when the connection failed
  // (`error` says why).
  static ssize_t receive(Connection& c, char* data, std::size_t size, std::string& error) {
    const auto r = net::socket_read(c.fd, c.tls.get(), data, size, &error);
    switch (r.status) {
      case net::TlsSession::Status::kDone:
        return static_cast<ssize_t>(r.bytes);
      case net::TlsSession::Status::kClosed:
        return 0;
      case net::TlsSession::Status::kFailed:
        return -2;
      default:
        return -1;
    }
  }

  // Writes some bytes: how many, -1 when the socket is full, -2 when the connection failed.
  static ssize_t transmit(Connection& c, const char* data, std::size_t size, std::string& error) {
    const auto r = net::socket_write(c.fd, c.tls.get(), data, size, &error);
    if (r.status == net::TlsSession::Status::kDone) return static_cast<ssize_t>(r.bytes);
    return r.status == net::TlsSession::Status::kFailed ? -2 : -1;
  }

  // Advances a TLS handshake; once done the request is written.
  void shake(Peer& p, Connection& c) {
    switch (c.tls->handshake()) {
      case net::TlsSession::Status::kDone:
        c.state = ConnState::kWriting;
        c.tls_wants_write = false;
        c.deadline = Clock::now() + options.response_timeout;
        return on_writable(p, c);
      case net::TlsSession::Status::kWantRead:
        c.tls_wants_write = false;
        return;
      case net::TlsSession::Status::kWantWrite:
        c.tls_wants_write = true;
        return;
      default:
        return connection_failed(p, c, c.tls->error());
    }
  }

  static void finish(std::unique_ptr<Job> job, const HttpOutcome& outcome) {
    if (job && job->done) job->done(outcome);
  }

  void release_key(Peer& p, const Job& job) {
    if (!job.request.ordering_key.empty()) p.busy_keys.erase(job.request.ordering_key);
  }

  void close_connection(Peer& p, Connection& c) {
    if (c.tls && c.state == ConnState::kIdle) c.tls->shutdown();
    c.tls.reset();
    if (c.fd >= 0) ::close(c.fd);
    c.fd = -1;
    auto it = std::find_if(p.connections.begin(), p.connections.end(),
                           [&](const auto& x) { return x.get() == &c; });
    if (it != p.connections.end()) p.connections.erase(it);
  }

  // The connection broke: retry its request once if a kept-alive connection was closed by the
  // peer before it answered (not when it timed out), else fail it; then drop the connection.
  // (`why` by value: it may name a part of the connection that closing frees.)
  void connection_failed(Peer& p, Connection& c, std::string why, bool timed_out = false) {
    std::unique_ptr<Job> job = std::move(c.job);
    bool retry = job && !timed_out && c.reused && !c.got_bytes && !job->retried;
    close_connection(p, c);
    if (!job) return;
    release_key(p, *job);
    if (retry) {
      job->retried = true;
      p.queue.push_front(std::move(job));
      return;
    }
    finish(std::move(job), {false, 0, "cannot reach " + url_of(p) + ": " + why});
  }

  // Starts connecting; a failure fails the connection's request at once (a new connection is
  // never retried, so the peer's queue is left as it is).
  void open_connection(Peer& p, Connection& c) {
    addrinfo hints{};
    hints.ai_family = AF_UNSPEC;
    hints.ai_socktype = SOCK_STREAM;
    hints.ai_flags = AI_NUMERICSERV;
    addrinfo* found = nullptr;
    std::string port = std::to_string(p.port);
    int rc = ::getaddrinfo(p.host.c_str(), port.c_str(), &hints, &found);
    if (rc != 0) {
      connection_failed(p, c, std::string("unknown host (") + ::gai_strerror(rc) + ")");
      return;
    }
    int fd = ::socket(found->ai_family, found->ai_socktype | SOCK_NONBLOCK | SOCK_CLOEXEC,
                      found->ai_protocol);
    if (fd < 0) {
      ::freeaddrinfo(found);
      connection_failed(p, c, std::strerror(errno));
      return;
    }
    int one = 1;
    ::setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
    rc = ::connect(fd, found->ai_addr, found->ai_addrlen);
    int err = errno;
    ::freeaddrinfo(found);
    c.fd = fd;
    ++opened;
    if (rc != 0 && err != EINPROGRESS) {
      connection_failed(p, c, std::strerror(err));
      return;
    }
    const bool connected = rc == 0 && !p.tls;  // HTTPS shakes hands first (on_writable)
    c.state = connected ? ConnState::kWriting : ConnState::kConnecting;
    c.deadline = Clock::now() + (connected ? options.response_timeout : options.connect_timeout);
  }

  void start_request(Connection& c, std::unique_ptr<Job> job) {
    c.job = std::move(job);
    c.written = 0;
    c.got_bytes = false;
    c.reader.reset();
    if (c.state == ConnState::kIdle) {
      c.state = ConnState::kWriting;
      c.deadline = Clock::now() + options.response_timeout;
    }
  }

  // Hands queued requests to idle or new connections, in order, one per ordering key.
  void dispatch(Peer& p) {
    for (auto it = p.queue.begin(); it != p.queue.end();) {
      const std::string& key = (*it)->request.ordering_key;
      if (!key.empty() && p.busy_keys.count(key)) {
        ++it;
        continue;
      }
      Connection* idle = nullptr;
      for (auto& c : p.connections)
        if (c->state == ConnState::kIdle && !c->job) idle = c.get();
      if (!idle && p.connections.size() >= options.max_connections_per_peer) return;
      std::unique_ptr<Job> job = std::move(*it);
      it = p.queue.erase(it);
      if (!key.empty()) p.busy_keys.insert(key);
      if (idle) {
        start_request(*idle, std::move(job));
        continue;
      }
      p.connections.push_back(std::make_unique<Connection>());
      Connection& c = *p.connections.back();
      start_request(c, std::move(job));
      open_connection(p, c);
    }
  }

  void on_writable(Peer& p, Connection& c) {
    if (c.state == ConnState::kConnecting) {
      int err = 0;
      socklen_t len = sizeof err;
      ::getsockopt(c.fd, SOL_SOCKET, SO_ERROR, &err, &len);
      if (err != 0) return connection_failed(p, c, std::strerror(err));
      if (p.tls) {  // The connect deadline runs on through the handshake.
        try {
          c.tls = std::make_unique<net::TlsSession>(tls_context(), c.fd, p.host);
        } catch (const std::exception& e) {
          return connection_failed(p, c, e.what());
        }
        c.state = ConnState::kHandshaking;
        return shake(p, c);
      }
      c.state = ConnState::kWriting;
      c.deadline = Clock::now() + options.response_timeout;
    }
    if (c.state == ConnState::kHandshaking) return shake(p, c);
    if (c.state != ConnState::kWriting || !c.job) return;
    const std::string& bytes = c.job->bytes;
    while (c.written < bytes.size()) {
      std::string error;
      ssize_t n = transmit(c, bytes.data() + c.written, bytes.size() - c.written, error);
      if (n == -1) return;
      if (n < 0) return connection_failed(p, c, error);
      c.written += static_cast<std::size_t>(n);
    }
    c.state = ConnState::kReading;
    c.deadline = Clock::now() + options.response_timeout;
    if (!c.in.empty()) process_input(p, c);  // An answer that came while we were writing.
  }

  void on_readable(Peer& p, Connection& c) {
    if (c.state == ConnState::kHandshaking) return shake(p, c);
    char chunk[16384];
    for (;;) {
      std::string error;
      ssize_t n = receive(c, chunk, sizeof chunk, error);
      if (n == -1) break;
      if (n < 0) return connection_failed(p, c, error);
      if (n == 0) {  // EOF.
        if (!c.job) return close_connection(p, c);
        if (c.reader.feed(c.in) == HttpResponseReader::State::kComplete ||
            c.reader.end_of_stream() == HttpResponseReader::State::kComplete)
          return response_done(p, c, true);
        return connection_failed(p, c, c.reader.error());
      }
      c.in.append(chunk, static_cast<std::size_t>(n));
      if (c.job) c.got_bytes = true;
    }
    if (!c.job) {
      // Bytes while idle (e.g. the rest of an undelimited body): the reader skips them later.
      if (c.in.size() > options.max_header_bytes) close_connection(p, c);
      return;
    }
    process_input(p, c);
  }

  void process_input(Peer& p, Connection& c) {
    switch (c.reader.feed(c.in)) {
      case HttpResponseReader::State::kComplete:
        return response_done(p, c, false);
      case HttpResponseReader::State::kError:
        return connection_failed(p, c, c.reader.error());
      case HttpResponseReader::State::kNeedMore:
        return;
    }
  }

  void response_done(Peer& p, Connection& c, bool at_eof) {
    std::unique_ptr<Job> job = std::move(c.job);
    const HttpResponseHead& head = c.reader.head();
    HttpOutcome outcome;
    outcome.status = head.status;
    outcome.delivered = head.status / 100 == 2;
    if (!outcome.delivered)
      outcome.error = "HTTP " + std::to_string(head.status) +
                      (head.reason.empty() ? "" : " " + head.reason) + " from " + url_of(p) +
                      job->request.target;
    // Kept alive unless it ends here, or the answer came before the whole request was written.
    bool keep = !at_eof && !head.closes && c.state == ConnState::kReading;
    release_key(p, *job);
    if (keep) {
      c.state = ConnState::kIdle;
      c.reused = true;
      c.deadline = Clock::now() + options.idle_timeout;
    } else {
      close_connection(p, c);
    }
    finish(std::move(job), outcome);
  }

  void on_deadline(Peer& p, Connection& c) {
    switch (c.state) {
      case ConnState::kConnecting:
      case ConnState::kHandshaking:
        return connection_failed(
            p, c,
            std::string(c.state == ConnState::kHandshaking ? "no TLS handshake" : "no connection") +
                " within " + std::to_string(options.connect_timeout.count()) + " ms");
      case ConnState::kWriting:
      case ConnState::kReading:
        return connection_failed(
            p, c, "no answer within " + std::to_string(options.response_timeout.count()) + " ms",
            true);
      case ConnState::kIdle:
        return close_connection(p, c);
    }
  }

  void run() {
    std::vector<pollfd> fds;
    std::vector<std::pair<Peer*, Connection*>> owners;
    for (;;) {
      {
        std::lock_guard lock(mutex);
        if (stopping) break;
        while (!incoming.empty()) {
          std::unique_ptr<Job> job = std::move(incoming.front());
          incoming.pop_front();
          std::string key = (job->request.tls ? "https://" : "http://") + job->request.host + ":" +
                            std::to_string(job->request.port);
          Peer& p = peers[key];
          p.host = job->request.host;
          p.port = job->request.port;
          p.tls = job->request.tls;
          p.queue.push_back(std::move(job));
        }
      }
      for (auto& [key, p] : peers) dispatch(p);
      fds.clear();
      owners.clear();
      fds.push_back({wake_fd, POLLIN, 0});
      owners.emplace_back(nullptr, nullptr);
      auto next = Clock::time_point::max();
      for (auto& [key, p] : peers) {
        for (auto& c : p.connections) {
          short events = POLLIN;
          if (c->state == ConnState::kConnecting || c->state == ConnState::kWriting ||
              (c->state == ConnState::kHandshaking && c->tls_wants_write))
            events = POLLOUT | POLLIN;
          fds.push_back({c->fd, events, 0});
          owners.emplace_back(&p, c.get());
          next = std::min(next, c->deadline);
        }
      }
      int timeout = -1;
      if (next != Clock::time_point::max()) {
        auto wait = std::chrono::ceil<std::chrono::milliseconds>(next - Clock::now()).count();
        timeout = static_cast<int>(std::clamp<long long>(wait, 0, 60000));
      }
      int ready = ::poll(fds.data(), fds.size(), timeout);
      if (ready < 0 && errno != EINTR) break;
      if (fds[0].revents & POLLIN) {
        std::uint64_t count;
        [[maybe_unused]] auto n = ::read(wake_fd, &count, sizeof count);
      }
      auto now = Clock::now();
      for (std::size_t i = 1; i < fds.size(); ++i) {
        auto [p, c] = owners[i];
        if (!still_open(*p, c)) continue;  // Closed while handling an earlier one.
        short ev = fds[i].revents;
        if (ev & POLLOUT) on_writable(*p, *c);
        if (!still_open(*p, c)) continue;
        if (ev & (POLLIN | POLLHUP | POLLERR)) {
          if ((ev & POLLERR) && c->state == ConnState::kConnecting) {
            on_writable(*p, *c);  // Reports the connect error.
            continue;
          }
          on_readable(*p, *c);
        }
        if (!still_open(*p, c)) continue;
        if (now >= c->deadline) on_deadline(*p, *c);
      }
    }
    shut_down();
  }

  static bool still_open(const Peer& p, const Connection* c) {
    return std::any_of(p.connections.begin(), p.connections.end(),
                       [&](const auto& x) { return x.get() == c; });
  }

  void shut_down() {
    HttpOutcome stopped{false, 0, "the HTTP client stopped"};
    for (auto& [key, p] : peers) {
      while (!p.connections.empty()) {
        Connection& c = *p.connections.back();
        std::unique_ptr<Job> job = std::move(c.job);
        close_connection(p, c);
        finish(std::move(job), stopped);
      }
      for (auto& job : p.queue) finish(std::move(job), stopped);
      p.queue.clear();
    }
    std::deque<std::unique_ptr<Job>> left;
    {
      std::lock_guard lock(mutex);
      left.swap(incoming);
    }
    for (auto& job : left) finish(std::move(job), stopped);
  }
};

HttpClient::HttpClient(HttpClientOptions options) : loop_(std::make_unique<Loop>(options)) {}

HttpClient::~HttpClient() {
  stop();
  if (loop_->wake_fd >= 0) ::close(loop_->wake_fd);
}

void HttpClient::post(HttpPost request, Callback done) {
  auto job = std::make_unique<Job>();
  job->bytes = request_bytes(request);
  job->request = std::move(request);
  job->done = std::move(done);
  {
    std::lock_guard lock(loop_->mutex);
    if (!loop_->stopping) {
      loop_->incoming.push_back(std::move(job));
      loop_->wake();
      return;
    }
  }
  Loop::finish(std::move(job), {false, 0, "the HTTP client stopped"});
}

void HttpClient::stop() {
  {
    std::lock_guard lock(loop_->mutex);
    loop_->stopping = true;
  }
  loop_->wake();
  if (loop_->thread.joinable()) loop_->thread.join();
}

std::uint64_t HttpClient::connections_opened() const { return loop_->opened.load(); }

}  // namespace coral::transport::http_mtp
