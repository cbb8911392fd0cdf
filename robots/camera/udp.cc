#include "robots/camera/udp.h"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "core/error.h"

namespace coral::robots::camera {
namespace {

sockaddr_in make_address(const std::string& address, std::uint16_t port) {
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(port);
  core::require(inet_pton(AF_INET, address.c_str(), &a.sin_addr) == 1,
                "'" + address + "' is not an IPv4 address", "e.g. 127.255.255.255");
  return a;
}

std::string system_error(const std::string& what) { return what + ": " + std::strerror(errno); }

}  // namespace

UdpSender::UdpSender(const std::string& address, std::uint16_t port)
    : address_(address), port_(port) {
  make_address(address, port);  // validates
  fd_ = ::socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0);
  core::require(fd_ >= 0, system_error("cannot open a UDP socket"));
  const int on = 1;
  if (::setsockopt(fd_, SOL_SOCKET, SO_BROADCAST, &on, sizeof on) != 0) {
    const std::string message = system_error("cannot enable SO_BROADCAST");
    ::close(fd_);
    throw core::Error(message);
  }
}

UdpSender::~UdpSender() {
  if (fd_ >= 0) ::close(fd_);
}

void UdpSender::send(std::span<const std::uint8_t> datagram) {
  const sockaddr_in to = make_address(address_, port_);
  const ssize_t n = ::sendto(fd_, datagram.data(), datagram.size(), 0,
                             reinterpret_cast<const sockaddr*>(&to), sizeof to);
  core::require(
      n == static_cast<ssize_t>(datagram.size()),
      system_error("cannot send a camera datagram to " + address_ + ":" + std::to_string(port_)));
}

UdpReceiver::UdpReceiver(std::uint16_t port, const std::string& bind_address) {
  const sockaddr_in at = make_address(bind_address, port);
  fd_ = ::socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0);
  core::require(fd_ >= 0, system_error("cannot open a UDP socket"));
  const int on = 1;
  ::setsockopt(fd_, SOL_SOCKET, SO_REUSEADDR, &on, sizeof on);
  ::setsockopt(fd_, SOL_SOCKET, SO_REUSEPORT, &on, sizeof on);
  if (::bind(fd_, reinterpret_cast<const sockaddr*>(&at), sizeof at) != 0) {
    const std::string message =
        system_error("cannot bind UDP " + bind_address + ":" + std::to_string(port));
    ::close(fd_);
    throw core::Error(message, "is another program using the port without SO_REUSEPORT?");
  }
  sockaddr_in bound{};
  socklen_t length = sizeof bound;
  ::getsockname(fd_, reinterpret_cast<sockaddr*>(&bound), &length);
  port_ = ntohs(bound.sin_port);
}

UdpReceiver::~UdpReceiver() {
  if (fd_ >= 0) ::close(fd_);
}

std::optional<std::vector<std::uint8_t>> UdpReceiver::receive(std::chrono::milliseconds timeout) {
  pollfd p{fd_, POLLIN, 0};
  const int ready = ::poll(&p, 1, static_cast<int>(std::max<std::int64_t>(0, timeout.count())));
  if (ready < 0 && errno == EINTR) return std::nullopt;
  core::require(ready >= 0, system_error("cannot wait for camera datagrams"));
  if (ready == 0) return std::nullopt;
  std::vector<std::uint8_t> buffer(65536);
  const ssize_t n = ::recv(fd_, buffer.data(), buffer.size(), 0);
  if (n < 0) return std::nullopt;
  buffer.resize(static_cast<std::size_t>(n));
  return buffer;
}

std::uint16_t free_udp_port() {
  UdpReceiver probe(0, "127.0.0.1");
  return probe.port();
}

}  // namespace coral::robots::camera
