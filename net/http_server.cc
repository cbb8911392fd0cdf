#include "net/http_server.h"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netdb.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <sys/epoll.h>
#include <sys/eventfd.h>
#include <sys/ioctl.h>
#include <sys/resource.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <condition_variable>
#include <cstring>
#include <deque>
#include <mutex>
#include <thread>
#include <unordered_map>

#include "core/error.h"

namespace coral::net {

using Clock = std::chrono::steady_clock;

std::string_view reason_phrase(int status) {
  switch (status) {
    case 100:
      return "Continue";
    case 200:
      return "OK";
    case 204:
      return "No Content";
    case 303:
      return "See Other";
    case 304:
      return "Not Modified";
    case 400:
      return "Bad Request";
    case 401:
      return "Unauthorized";
    case 403:
      return "Forbidden";
    case 404:
      return "Not Found";
    case 405:
      return "Method Not Allowed";
    case 408:
      return "Request Timeout";
    case 411:
      return "Length Required";
    case 413:
      return "Payload Too Large";
    case 414:
      return "URI Too Long";
    case 415:
      return "Unsupported Media Type";
    case 429:
      return "Too Many Requests";
    case 431:
      return "Request Header Fields Too Large";
    case 500:
      return "Internal Server Error";
    case 501:
      return "Not Implemented";
    case 503:
      return "Service Unavailable";
    case 505:
      return "HTTP Version Not Supported";
    default:
      return status < 300 ? "OK" : status < 500 ? "Client Error" : "Server Error";
  }
}

HttpResponse HttpResponse::text(int status, std::string body) {
  HttpResponse r;
  r.status = status;
  r.body = std::move(body);
  if (r.body.empty() || r.body.back() != '\n') r.body += "\r\n";
  return r;
}

// What the other threads hand the loop: handlers' responses and streams' bytes.
struct HttpStream::Shared {
  std::mutex mutex;
  bool stopped = false;
  int wake_fd = -1;
  std::size_t max_backlog = 0;
  std::vector<std::pair<std::uint64_t, HttpResponse>> responses;
  std::vector<std::pair<std::uint64_t, std::string>> writes;
  std::vector<std::uint64_t> closes;
  std::vector<std::pair<std::uint64_t, TlsSession::Status>> handshakes;
  // Under `mutex`.
  void wake() {
    std::uint64_t one = 1;
    [[maybe_unused]] auto n = ::write(wake_fd, &one, sizeof one);
  }
};

bool HttpStream::write(std::string_view bytes) {
  if (closed_) return false;
  if (backlog_.load() + bytes.size() > shared_->max_backlog) {  // The reader is too slow.
    close();
    return false;
  }
  std::lock_guard lock(shared_->mutex);
  if (shared_->stopped) {
    closed_ = true;
    return false;
  }
  backlog_ += bytes.size();
  shared_->writes.emplace_back(connection_, std::string(bytes));
  shared_->wake();
  return true;
}

void HttpStream::close() {
  if (closed_.exchange(true)) return;
  std::lock_guard lock(shared_->mutex);
  if (shared_->stopped) return;
  shared_->closes.push_back(connection_);
  shared_->wake();
}

namespace {

enum class Phase { kHandshaking, kReading, kHandling, kWriting, kStreaming, kDraining };

struct Connection {
  std::uint64_t id = 0;
  int fd = -1;
  std::string remote;
  Phase phase = Phase::kReading;
  HttpRequestParser parser;
  std::string inbox;  // bytes read, not yet parsed
  std::string out;
  std::size_t out_offset = 0;
  bool close_after = false;
  bool fresh = true;          // no request yet on this connection
  bool head_request = false;  // the request being answered is a HEAD
  bool continue_sent = false;
  Clock::time_point phase_start;  // of the phase, or of the head being read
  Clock::time_point progress;     // last byte read (body) or written
  Clock::time_point body_end;     // the body's overall deadline
  std::size_t discarded = 0;      // while draining
  std::uint32_t interest = 0;
  std::shared_ptr<HttpStream> stream;
  std::function<void(std::shared_ptr<HttpStream>)> open_stream;
  std::unique_ptr<TlsSession> tls;
  std::string subject;            // of the client's certificate (TLS)
  bool read_wants_write = false;  // TLS: a read waits for the socket to take bytes
  bool close_pending = false;     // closed by the client while a handshake thread had it
  explicit Connection(HttpLimits limits) : parser(limits) {}
};

std::string address_of(const sockaddr_storage& address) {
  char host[INET6_ADDRSTRLEN] = "?";
  int port = 0;
  if (address.ss_family == AF_INET) {
    const auto& a = reinterpret_cast<const sockaddr_in&>(address);
    inet_ntop(AF_INET, &a.sin_addr, host, sizeof host);
    port = ntohs(a.sin_port);
  } else if (address.ss_family == AF_INET6) {
    const auto& a = reinterpret_cast<const sockaddr_in6&>(address);
    inet_ntop(AF_INET6, &a.sin6_addr, host, sizeof host);
    port = ntohs(a.sin6_port);
  }
  return std::string(host) + ":" + std::to_string(port);
}

}  // namespace

struct HttpServer::Loop {
  const Handler& handler;
  const HttpServerOptions& options;
  std::shared_ptr<HttpStream::Shared> shared = std::make_shared<HttpStream::Shared>();
  int epoll_fd = -1, listen_fd = -1;
  bool listening = true;
  std::atomic<bool> stopping{false};
  std::thread thread;
  std::vector<std::thread> workers;
  std::mutex jobs_mutex;
  std::condition_variable jobs_ready;
  std::deque<std::pair<std::uint64_t, HttpRequest>> jobs;
  std::vector<std::thread> shakers;
  std::condition_variable shakes_ready;
  std::deque<std::pair<std::uint64_t, TlsSession*>> shakes;  // under jobs_mutex
  std::unordered_map<std::uint64_t, std::unique_ptr<Connection>> connections;
  std::unordered_map<int, std::uint64_t> by_fd;
  std::uint64_t next_id = 1;
  struct Counters {
    std::atomic<std::uint64_t> accepted{0}, requests{0}, refused{0}, timed_out{0}, evicted{0},
        turned_away{0}, handshakes{0}, tls_failed{0};
    std::atomic<std::size_t> open{0};
  } counters;

  Loop(const Handler& h, const HttpServerOptions& o) : handler(h), options(o) {}

  void set_interest(Connection& c, std::uint32_t events) {
    if (c.interest == events) return;
    epoll_event e{};
    e.events = events;
    e.data.fd = c.fd;
    epoll_ctl(epoll_fd, EPOLL_CTL_MOD, c.fd, &e);
    c.interest = events;
  }

  // `count` false: the caller is replacing the connection and sets `open` once the newcomer is in,
  // so a client that sees its connection closed never reads a count one short.
  void close_connection(std::uint64_t id, bool count = true) {
    auto it = connections.find(id);
    if (it == connections.end()) return;
    Connection& c = *it->second;
    if (c.stream) c.stream->closed_ = true;
    epoll_ctl(epoll_fd, EPOLL_CTL_DEL, c.fd, nullptr);
    ::close(c.fd);
    by_fd.erase(c.fd);
    connections.erase(it);
    if (count) counters.open = connections.size();
  }

  // ---- accepting, and the cap ----

  // The connection that does least, or 0 when every one is busy (see the header).
  std::uint64_t eviction_victim() const {
    std::uint64_t victim = 0;
    int best_rank = 99;
    Clock::time_point best_since{};
    for (const auto& [id, c] : connections) {
      int rank;
      if (c->phase == Phase::kDraining) {
        rank = 0;
      } else if (c->phase != Phase::kReading) {
        continue;
      } else {
        // Kept alive between requests: 1; silent since accepted, or reading a head: 2 (by age,
        // so the one slowest to say anything goes first); reading a body: 3.
        auto s = c->parser.state();
        rank = s == HttpRequestParser::State::kIdle   ? (c->fresh ? 2 : 1)
               : s == HttpRequestParser::State::kHead ? 2
                                                      : 3;
      }
      if (rank < best_rank || (rank == best_rank && c->phase_start < best_since)) {
        victim = id;
        best_rank = rank;
        best_since = c->phase_start;
      }
    }
    return victim;
  }

  void accept_all() {
    for (;;) {
      sockaddr_storage address{};
      socklen_t length = sizeof address;
      int fd = accept4(listen_fd, reinterpret_cast<sockaddr*>(&address), &length,
                       SOCK_NONBLOCK | SOCK_CLOEXEC);
      if (fd < 0) {
        if (errno == EMFILE || errno == ENFILE) {  // Out of descriptors: pause accepting a tick.
          epoll_ctl(epoll_fd, EPOLL_CTL_DEL, listen_fd, nullptr);
          listening = false;
        }
        return;
      }
      ++counters.accepted;
      if (connections.size() >= options.max_connections) {
        std::uint64_t victim = eviction_victim();
        if (victim == 0) {
          static constexpr std::string_view kBusy =
              "HTTP/1.1 503 Service Unavailable\r\nContent-Type: text/plain\r\nContent-Length: "
              "40\r\nConnection: close\r\n\r\ntoo many connections open; retry later\r\n";
          ++counters.turned_away;  // Counted first, as the eviction below.
          if (!options.tls) {      // A TLS client would read it as garbage: it only sees the close.
            [[maybe_unused]] auto n = ::send(fd, kBusy.data(), kBusy.size(), MSG_NOSIGNAL);
          }
          ::close(fd);
          continue;
        }
        ++counters.evicted;  // Counted first: the victim's client may look as soon as it closes.
        close_connection(victim, false);
      }
      int yes = 1;
      setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &yes, sizeof yes);
      auto c = std::make_unique<Connection>(options.limits);
      c->id = next_id++;
      c->fd = fd;
      c->remote = address_of(address);
      c->phase_start = c->progress = Clock::now();
      c->interest = EPOLLIN;
      epoll_event e{};
      e.events = EPOLLIN;
      e.data.fd = fd;
      epoll_ctl(epoll_fd, EPOLL_CTL_ADD, fd, &e);
      by_fd[fd] = c->id;
      connections.emplace(c->id, std::move(c));
      counters.open = connections.size();
    }
  }

  // ---- reading ----

  // Reads what the client sent: > 0 bytes, 0 when it went (or reset, or its TLS failed), -1 when
  // nothing is there yet.
  ssize_t receive(Connection& c, char* buffer, std::size_t size) {
    const auto r = socket_read(c.fd, c.tls.get(), buffer, size);
    switch (r.status) {
      case TlsSession::Status::kDone:
        return static_cast<ssize_t>(r.bytes);
      case TlsSession::Status::kWantRead:
        return -1;
      case TlsSession::Status::kWantWrite:  // A key update to answer: read again when writable.
        c.read_wants_write = true;
        set_interest(c, c.interest | EPOLLOUT);
        return -1;
      case TlsSession::Status::kFailed:
        if (c.tls) ++counters.tls_failed;
        return 0;
      case TlsSession::Status::kClosed:
        return 0;
    }
    return 0;
  }

  // Writes some of `data`: the bytes written, -1 when the socket is full, -2 when the connection
  // failed.
  ssize_t transmit(Connection& c, const char* data, std::size_t size) {
    const auto r = socket_write(c.fd, c.tls.get(), data, size);
    switch (r.status) {
      case TlsSession::Status::kDone:
        return static_cast<ssize_t>(r.bytes);
      case TlsSession::Status::kWantWrite:
      case TlsSession::Status::kWantRead:
        return -1;
      default:
        return -2;
    }
  }

  // ---- TLS handshakes, on their own threads ----

  void start_handshake(Connection& c) {
    c.phase = Phase::kHandshaking;
    set_interest(c, 0);
    {
      std::lock_guard lock(jobs_mutex);
      shakes.emplace_back(c.id, c.tls.get());
    }
    shakes_ready.notify_one();
  }

  void handshake_done(std::uint64_t id, TlsSession::Status status) {
    auto it = connections.find(id);
    if (it == connections.end()) return;
    Connection& c = *it->second;
    c.phase = Phase::kReading;
    if (c.close_pending) return close_connection(id);
    switch (status) {
      case TlsSession::Status::kDone:
        ++counters.handshakes;
        c.subject = c.tls->peer_subject();
        set_interest(c, EPOLLIN);
        return on_readable(c);  // The request may have come with the handshake's end.
      case TlsSession::Status::kWantRead:
        return set_interest(c, EPOLLIN);
      case TlsSession::Status::kWantWrite:
        return set_interest(c, EPOLLOUT);
      default:  // The alert is sent: closed gently, so that the client reads it, not a reset.
        ++counters.tls_failed;
        if (options.on_tls_failure) options.on_tls_failure(c.remote, c.tls->error());
        return finish(c);
    }
  }

  void shake() {
    // Below the loop and the handlers (nice +10, this thread only): a flood of handshakes takes
    // the CPU the served connections leave, not theirs.
    setpriority(PRIO_PROCESS, static_cast<id_t>(gettid()), 10);
    for (;;) {
      std::pair<std::uint64_t, TlsSession*> job;
      {
        std::unique_lock lock(jobs_mutex);
        shakes_ready.wait(lock, [&] { return stopping || !shakes.empty(); });
        if (stopping) return;
        job = shakes.front();
        shakes.pop_front();
      }
      const auto status = job.second->handshake();
      std::lock_guard lock(shared->mutex);
      if (shared->stopped) return;
      shared->handshakes.emplace_back(job.first, status);
      shared->wake();
    }
  }

  // TLS: whether the client's first record (its ClientHello) is all there, peeked, not read: a
  // client that stalls before it costs the kernel's socket buffer, as a slowloris does, and no
  // TLS session. Until then the socket is watched edge-triggered (its bytes stay unread).
  // Something that is not a TLS record goes to OpenSSL at once, to be refused.
  bool client_hello_ready(Connection& c) {
    unsigned char head[5];
    const ssize_t n = ::recv(c.fd, head, sizeof head, MSG_PEEK);
    if (n == 0 || (n < 0 && errno != EAGAIN && errno != EWOULDBLOCK && errno != EINTR)) {
      close_connection(c.id);  // The client went (or reset).
      return false;
    }
    if (n >= 1 && head[0] != 0x16) return true;
    if (n == 5) {
      const int length = head[3] << 8 | head[4];
      int available = 0;
      if (::ioctl(c.fd, FIONREAD, &available) != 0 || available >= 5 + length) return true;
    }
    set_interest(c, EPOLLIN | EPOLLET);
    return false;
  }

  // Reads and drops what a closing connection's client still sends (raw: over TLS too), until it
  // closes or has sent more than a MiB.
  void drain(Connection& c) {
    char buffer[16 << 10];
    for (;;) {
      const ssize_t n = ::recv(c.fd, buffer, sizeof buffer, 0);
      if (n == 0 || (n < 0 && errno != EAGAIN && errno != EWOULDBLOCK && errno != EINTR))
        return close_connection(c.id);
      if (n < 0) return;
      c.discarded += static_cast<std::size_t>(n);
      if (c.discarded > (1u << 20)) return close_connection(c.id);
    }
  }

  void on_readable(Connection& c) {
    if (c.phase == Phase::kDraining) return drain(c);
    if (options.tls && !c.tls) {
      if (!client_hello_ready(c)) return;
      c.tls = std::make_unique<TlsSession>(options.tls, c.fd);
    }
    if (c.tls && !c.tls->established()) return start_handshake(c);
    char buffer[64 << 10];
    for (;;) {
      ssize_t n = receive(c, buffer, sizeof buffer);
      if (n == 0) {
        close_connection(c.id);  // The client went (or reset).
        return;
      }
      if (n < 0) break;
      if (c.phase == Phase::kStreaming) continue;  // A stream's client has nothing to say.
      c.inbox.append(buffer, static_cast<std::size_t>(n));
      if (!parse(c)) return;
      if (c.phase != Phase::kReading) break;  // Read no more until this request is answered.
    }
  }

  // Feeds the inbox to the parser; false when the connection was closed.
  bool parse(Connection& c) {
    using State = HttpRequestParser::State;
    const auto before = c.parser.state();
    std::size_t used = c.parser.feed(c.inbox);
    c.inbox.erase(0, used);
    const auto state = c.parser.state();
    const auto now = Clock::now();
    if (before == State::kIdle && state != State::kIdle && !c.fresh) c.phase_start = now;
    if (state == State::kBody && before != State::kBody) {
      const auto rate = std::max<std::size_t>(1, options.min_body_rate);
      c.body_end = now + options.body_timeout +
                   std::chrono::milliseconds(c.parser.body_left() * 1000 / rate);
      c.progress = now;
    }
    if (state == State::kBody && used > 0) c.progress = now;
    if (state == State::kBody && c.parser.expects_continue() && !c.continue_sent) {
      c.continue_sent = true;
      static constexpr std::string_view kContinue = "HTTP/1.1 100 Continue\r\n\r\n";
      [[maybe_unused]] auto n = transmit(c, kContinue.data(), kContinue.size());
    }
    if (state == State::kError) {
      ++counters.refused;
      const std::uint64_t id = c.id;  // respond() may close (and free) the connection
      respond(c, HttpResponse::text(c.parser.error_status(), c.parser.error()), true);
      return connections.count(id) > 0;
    }
    if (state == State::kComplete) {
      ++counters.requests;
      c.fresh = false;
      c.phase = Phase::kHandling;
      set_interest(c, 0);
      HttpRequest request = std::move(c.parser.request());
      request.remote = c.remote;
      request.subject = c.subject;
      c.close_after = request.wants_close();
      c.head_request = request.method == "HEAD";
      {
        std::lock_guard lock(jobs_mutex);
        jobs.emplace_back(c.id, std::move(request));
      }
      jobs_ready.notify_one();
    }
    return true;
  }

  // ---- writing ----

  void respond(Connection& c, HttpResponse response, bool close_after, bool head_only = false) {
    c.close_after = c.close_after || close_after || static_cast<bool>(response.stream) || stopping;
    std::string& out = c.out;
    out = "HTTP/1.1 " + std::to_string(response.status) + " " +
          std::string(reason_phrase(response.status)) + "\r\n";
    if (!response.content_type.empty()) out += "Content-Type: " + response.content_type + "\r\n";
    if (!response.stream) out += "Content-Length: " + std::to_string(response.body.size()) + "\r\n";
    // Spelled `Keep-Alive`: JADE's client compares it case-sensitively and reconnects for every
    // message on any other spelling.
    out += c.close_after ? "Connection: close\r\n" : "Connection: Keep-Alive\r\n";
    for (const auto& [name, value] : response.headers) out += name + ": " + value + "\r\n";
    out += "\r\n";
    if (!head_only) out += response.body;
    c.out_offset = 0;
    c.progress = c.phase_start = Clock::now();
    if (response.stream) {
      c.phase = Phase::kStreaming;
      c.stream = std::shared_ptr<HttpStream>(new HttpStream(shared, c.id));
      c.stream->backlog_ = out.size();
      auto open = std::move(response.stream);
      open(c.stream);
    } else {
      c.phase = Phase::kWriting;
    }
    flush(c);
  }

  // Writes what is queued; then goes on to the next request, drains, or waits for more.
  void flush(Connection& c) {
    while (c.out_offset < c.out.size()) {
      ssize_t n = transmit(c, c.out.data() + c.out_offset, c.out.size() - c.out_offset);
      if (n == -1) {
        set_interest(c, EPOLLOUT);
        return;
      }
      if (n < 0) return close_connection(c.id);
      c.out_offset += static_cast<std::size_t>(n);
      c.progress = Clock::now();
      if (c.stream) {
        std::size_t backlog = c.stream->backlog_.load();
        c.stream->backlog_ -= std::min(backlog, static_cast<std::size_t>(n));
      }
    }
    c.out.clear();
    c.out_offset = 0;
    if (c.phase == Phase::kStreaming) {
      if (c.stream->closed()) return finish(c);
      set_interest(c, EPOLLIN);  // To notice the client leaving.
      return;
    }
    if (c.phase != Phase::kWriting) return;
    if (c.close_after) return finish(c);
    c.phase = Phase::kReading;
    c.parser.reset();
    c.continue_sent = false;
    c.phase_start = Clock::now();
    set_interest(c, EPOLLIN);
    if (!c.inbox.empty() && !parse(c)) return;  // A pipelined request.
    // TLS may hold decrypted bytes the socket will not announce again.
    if (c.phase == Phase::kReading && c.tls && c.tls->pending()) on_readable(c);
  }

  // Half-closes and drains (so the client reads our answer rather than a reset), then closes.
  void finish(Connection& c) {
    if (c.tls) c.tls->shutdown();
    c.tls.reset();  // Nothing more is read or written through it: its memory goes now.
    ::shutdown(c.fd, SHUT_WR);
    c.phase = Phase::kDraining;
    c.phase_start = Clock::now();
    c.discarded = 0;
    set_interest(c, EPOLLIN);
  }

  // ---- what the other threads handed over ----

  void take_handovers() {
    std::uint64_t count;
    [[maybe_unused]] auto r = ::read(shared->wake_fd, &count, sizeof count);
    decltype(shared->responses) responses;
    decltype(shared->writes) writes;
    decltype(shared->closes) closes;
    decltype(shared->handshakes) handshakes;
    {
      std::lock_guard lock(shared->mutex);
      responses.swap(shared->responses);
      writes.swap(shared->writes);
      closes.swap(shared->closes);
      handshakes.swap(shared->handshakes);
    }
    for (auto [id, status] : handshakes) handshake_done(id, status);
    for (auto& [id, response] : responses) {
      auto it = connections.find(id);
      if (it == connections.end()) continue;
      respond(*it->second, std::move(response), false, it->second->head_request);
    }
    for (auto& [id, bytes] : writes) {
      auto it = connections.find(id);
      if (it == connections.end() || it->second->phase != Phase::kStreaming) continue;
      Connection& c = *it->second;
      if (c.out.empty()) c.progress = Clock::now();
      c.out += bytes;
      flush(c);
    }
    for (std::uint64_t id : closes) {
      auto it = connections.find(id);
      if (it != connections.end() && it->second->phase == Phase::kStreaming &&
          it->second->out.empty())
        finish(*it->second);
    }
  }

  // ---- deadlines ----

  void sweep() {
    using State = HttpRequestParser::State;
    const auto now = Clock::now();
    std::vector<std::uint64_t> late, close;
    for (const auto& [id, cp] : connections) {
      const Connection& c = *cp;
      switch (c.phase) {
        case Phase::kReading: {
          State s = c.parser.state();
          if (s == State::kIdle && !c.fresh) {
            if (now - c.phase_start > options.idle_timeout) close.push_back(id);
          } else if (s == State::kIdle || s == State::kHead) {
            if (now - c.phase_start > options.header_timeout) late.push_back(id);
          } else if (now - c.progress > options.body_timeout || now > c.body_end) {
            late.push_back(id);
          }
          break;
        }
        case Phase::kWriting:
        case Phase::kStreaming:
          if (!c.out.empty() && now - c.progress > options.write_timeout) close.push_back(id);
          break;
        case Phase::kDraining:
          if (now - c.phase_start > std::chrono::seconds(1)) close.push_back(id);
          break;
        case Phase::kHandling:
        case Phase::kHandshaking:
          break;
      }
    }
    counters.timed_out += late.size() + close.size();  // Before the clients can see it.
    for (auto id : close) close_connection(id);
    for (auto id : late) {
      auto it = connections.find(id);
      if (it == connections.end()) continue;
      Connection& c = *it->second;
      if (c.fresh && c.parser.state() == State::kIdle) {
        close_connection(id);  // Never said a word: nothing to answer.
        continue;
      }
      respond(c,
              HttpResponse::text(408, "the request did not arrive in time (" +
                                          std::to_string(options.header_timeout.count()) +
                                          " ms for the head; the body must keep coming)"),
              true);
    }
    if (!listening) {
      epoll_event e{};
      e.events = EPOLLIN;
      e.data.fd = listen_fd;
      if (epoll_ctl(epoll_fd, EPOLL_CTL_ADD, listen_fd, &e) == 0) listening = true;
    }
  }

  // ---- the threads ----

  void run() {
    epoll_event events[256];
    auto next_sweep = Clock::now() + options.tick;
    while (!stopping) {
      const auto wait =
          std::chrono::duration_cast<std::chrono::milliseconds>(next_sweep - Clock::now());
      int n = epoll_wait(epoll_fd, events, 256,
                         static_cast<int>(std::max<long long>(0, wait.count()) + 1));
      for (int i = 0; i < n && !stopping; ++i) {
        int fd = events[i].data.fd;
        if (fd == listen_fd) {
          accept_all();
          continue;
        }
        if (fd == shared->wake_fd) {
          take_handovers();
          continue;
        }
        auto it = by_fd.find(fd);
        if (it == by_fd.end()) continue;
        auto ci = connections.find(it->second);
        if (ci == connections.end()) continue;
        Connection& c = *ci->second;
        const std::uint32_t ev = events[i].events;
        if (c.phase == Phase::kHandling) {
          if (ev & (EPOLLERR | EPOLLHUP)) close_connection(c.id);  // Its answer has nowhere to go.
          continue;
        }
        if (c.phase == Phase::kHandshaking) {  // A handshake thread has its session: close later.
          if (ev & (EPOLLERR | EPOLLHUP)) {
            c.close_pending = true;
            epoll_ctl(epoll_fd, EPOLL_CTL_DEL, c.fd, nullptr);
            c.interest = 0;
          }
          continue;
        }
        if ((ev & EPOLLOUT) && c.read_wants_write) {
          c.read_wants_write = false;
          set_interest(c, c.interest & ~static_cast<std::uint32_t>(EPOLLOUT));
          on_readable(c);
          continue;
        }
        if ((ev & EPOLLOUT) && (c.phase == Phase::kWriting || c.phase == Phase::kStreaming)) {
          flush(c);
          continue;
        }
        // (A handshake that waited for the socket to take bytes goes on when it is writable.)
        if ((ev & (EPOLLIN | EPOLLERR | EPOLLHUP)) ||
            (c.tls && !c.tls->established() && (ev & EPOLLOUT)))
          on_readable(c);
      }
      if (Clock::now() >= next_sweep) {
        sweep();
        next_sweep = Clock::now() + options.tick;
      }
    }
  }

  void work() {
    for (;;) {
      std::pair<std::uint64_t, HttpRequest> job;
      {
        std::unique_lock lock(jobs_mutex);
        jobs_ready.wait(lock, [&] { return stopping || !jobs.empty(); });
        if (stopping) return;
        job = std::move(jobs.front());
        jobs.pop_front();
      }
      HttpResponse response;
      try {
        response = handler(job.second);
      } catch (const std::exception& e) {
        response = HttpResponse::text(500, std::string("internal error: ") + e.what());
      } catch (...) {
        response = HttpResponse::text(500, "internal error");
      }
      std::lock_guard lock(shared->mutex);
      if (shared->stopped) return;
      shared->responses.emplace_back(job.first, std::move(response));
      shared->wake();
    }
  }
};

HttpServer::HttpServer(Handler handler, HttpServerOptions options)
    : handler_(std::move(handler)), options_(options) {}

HttpServer::~HttpServer() { stop(); }

void HttpServer::start(const std::string& host, int port) {
  core::require(!loop_, "the HTTP server is already started");
  core::require(port >= 0 && port <= 65535, "port " + std::to_string(port) +
                                                " is out of range (0 to 65535; 0 = any free port)");
  addrinfo hints{};
  hints.ai_family = AF_UNSPEC;
  hints.ai_socktype = SOCK_STREAM;
  hints.ai_flags = AI_PASSIVE | AI_NUMERICSERV;
  addrinfo* found = nullptr;
  const std::string service = std::to_string(port);
  if (getaddrinfo(host.empty() ? nullptr : host.c_str(), service.c_str(), &hints, &found) != 0 ||
      found == nullptr)
    throw core::Error("cannot listen on " + host + ":" + service + ": unknown host",
                      "give an IP address or a name this host resolves");
  int fd = -1;
  int error = 0;
  for (addrinfo* a = found; a != nullptr && fd < 0; a = a->ai_next) {
    fd = ::socket(a->ai_family, a->ai_socktype | SOCK_NONBLOCK | SOCK_CLOEXEC, a->ai_protocol);
    if (fd < 0) continue;
    int yes = 1;
    setsockopt(fd, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof yes);
    if (::bind(fd, a->ai_addr, a->ai_addrlen) != 0 || ::listen(fd, 1024) != 0) {
      error = errno;
      ::close(fd);
      fd = -1;
    }
  }
  freeaddrinfo(found);
  if (fd < 0)
    throw core::Error("cannot listen on " + host + ":" + service + ": " + std::strerror(error),
                      "is the address local and the port free?");
  sockaddr_storage bound{};
  socklen_t length = sizeof bound;
  getsockname(fd, reinterpret_cast<sockaddr*>(&bound), &length);
  port_ = bound.ss_family == AF_INET6 ? ntohs(reinterpret_cast<sockaddr_in6&>(bound).sin6_port)
                                      : ntohs(reinterpret_cast<sockaddr_in&>(bound).sin_port);

  loop_ = std::make_unique<Loop>(handler_, options_);
  Loop& loop = *loop_;
  loop.listen_fd = fd;
  loop.epoll_fd = epoll_create1(EPOLL_CLOEXEC);
  loop.shared->wake_fd = eventfd(0, EFD_NONBLOCK | EFD_CLOEXEC);
  loop.shared->max_backlog = options_.max_stream_backlog;
  for (int watched : {fd, loop.shared->wake_fd}) {
    epoll_event e{};
    e.events = EPOLLIN;
    e.data.fd = watched;
    epoll_ctl(loop.epoll_fd, EPOLL_CTL_ADD, watched, &e);
  }
  for (int i = 0; i < std::max(1, options_.handler_threads); ++i)
    loop.workers.emplace_back([&loop] { loop.work(); });
  if (options_.tls)
    for (int i = 0; i < std::max(1, options_.handshake_threads); ++i)
      loop.shakers.emplace_back([&loop] { loop.shake(); });
  loop.thread = std::thread([&loop] { loop.run(); });
}

void HttpServer::stop() {
  if (!loop_) return;
  Loop& loop = *loop_;
  {
    std::lock_guard lock(loop.jobs_mutex);
    loop.stopping = true;
  }
  loop.jobs_ready.notify_all();
  loop.shakes_ready.notify_all();
  {
    std::lock_guard lock(loop.shared->mutex);
    loop.shared->wake();
  }
  if (loop.thread.joinable()) loop.thread.join();
  for (auto& worker : loop.workers) worker.join();
  for (auto& shaker : loop.shakers) shaker.join();
  // A handler that was running has finished and handed its answer over: write it (a client whose
  // request was handled gets its answer — the ACC's 200 after it delivered the message — even
  // when the process stops because of what that message said). Requests not yet started get none.
  loop.take_handovers();
  {
    std::lock_guard lock(loop.shared->mutex);
    loop.shared->stopped = true;
  }
  std::vector<std::uint64_t> ids;
  for (const auto& [id, c] : loop.connections) ids.push_back(id);
  for (auto id : ids) loop.close_connection(id);
  ::close(loop.listen_fd);
  ::close(loop.shared->wake_fd);
  ::close(loop.epoll_fd);
  loop_.reset();
}

HttpServerStatistics HttpServer::statistics() const {
  if (!loop_) return {};
  const auto& c = loop_->counters;
  return {c.accepted,    c.requests,   c.refused,    c.timed_out, c.evicted,
          c.turned_away, c.handshakes, c.tls_failed, c.open};
}

}  // namespace coral::net
