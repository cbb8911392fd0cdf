#include "net/testing/handshake_flood.h"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <vector>

namespace coral::net::testing {

namespace {

struct Conn {
  int fd = -1;
  std::unique_ptr<TlsSession> tls;
  bool wants_write = true;
};

void reopen(Conn& c, int port, const std::shared_ptr<TlsContext>& context) {
  c.tls.reset();
  if (c.fd >= 0) ::close(c.fd);
  c.fd = ::socket(AF_INET, SOCK_STREAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(static_cast<std::uint16_t>(port));
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  ::connect(c.fd, reinterpret_cast<sockaddr*>(&a), sizeof a);  // in progress: polled below
  c.tls = std::make_unique<TlsSession>(context, c.fd, "127.0.0.1");
  c.wants_write = true;
}

}  // namespace

HandshakeFlood::HandshakeFlood(int port, int count, std::shared_ptr<TlsContext> context)
    : port_(port), count_(count), context_(std::move(context)) {
  thread_ = std::thread([this] { run(); });
}

HandshakeFlood::~HandshakeFlood() {
  stop_ = true;
  thread_.join();
}

void HandshakeFlood::run() {
  std::vector<Conn> conns(static_cast<std::size_t>(count_));
  for (auto& c : conns) reopen(c, port_, context_);
  std::vector<pollfd> fds(conns.size());
  while (!stop_) {
    for (std::size_t i = 0; i < conns.size(); ++i)
      fds[i] = {conns[i].fd, static_cast<short>(conns[i].wants_write ? POLLOUT : POLLIN), 0};
    if (::poll(fds.data(), fds.size(), 50) <= 0) continue;
    for (std::size_t i = 0; i < conns.size() && !stop_; ++i) {
      if (fds[i].revents == 0) continue;
      switch (conns[i].tls->handshake()) {
        case TlsSession::Status::kDone:
          ++completed_;
          reopen(conns[i], port_, context_);
          break;
        case TlsSession::Status::kWantRead:
          conns[i].wants_write = false;
          break;
        case TlsSession::Status::kWantWrite:
          conns[i].wants_write = true;
          break;
        default:
          reopen(conns[i], port_, context_);
      }
    }
  }
  for (auto& c : conns) {
    c.tls.reset();
    ::close(c.fd);
  }
}

}  // namespace coral::net::testing
