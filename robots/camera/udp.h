#pragma once
/// \file
/// UDP broadcast for the camera feed (SPEC §6.3). A sender with SO_BROADCAST to 127.255.255.255
/// reaches every receiver on the host; receivers set SO_REUSEADDR and SO_REUSEPORT so that several
/// (one per robot agent) bind the same port. Errors throw `core::Error` naming the address.

#include <chrono>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace coral::robots::camera {

/// The local broadcast address that reaches every receiver on this host.
inline constexpr const char* kLocalBroadcast = "127.255.255.255";

/// A UDP port on 127.0.0.1 that was free a moment ago (for a receiver another process binds).
std::uint16_t free_udp_port();

/// Sends datagrams to one IPv4 address (broadcast allowed).
class UdpSender {
 public:
  UdpSender(const std::string& address, std::uint16_t port);
  ~UdpSender();
  UdpSender(const UdpSender&) = delete;
  UdpSender& operator=(const UdpSender&) = delete;
  /// Sends one datagram; throws `core::Error` if the system refuses it.
  void send(std::span<const std::uint8_t> datagram);

 private:
  int fd_ = -1;
  std::string address_;
  std::uint16_t port_;
};

/// Receives datagrams on a port, shared with other receivers on the host.
class UdpReceiver {
 public:
  /// Binds `bind_address`:`port`; port 0 picks a free port (see `port()`).
  explicit UdpReceiver(std::uint16_t port, const std::string& bind_address = "0.0.0.0");
  ~UdpReceiver();
  UdpReceiver(const UdpReceiver&) = delete;
  UdpReceiver& operator=(const UdpReceiver&) = delete;
  /// The next datagram, waiting up to `timeout` (poll); nothing on a timeout.
  std::optional<std::vector<std::uint8_t>> receive(std::chrono::milliseconds timeout);
  /// The bound port.
  std::uint16_t port() const { return port_; }

 private:
  int fd_ = -1;
  std::uint16_t port_;
};

}  // namespace coral::robots::camera
