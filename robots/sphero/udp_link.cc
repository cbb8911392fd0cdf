#include "robots/sphero/udp_link.h"

#include <spdlog/spdlog.h>

#include "core/error.h"

namespace coral::robots::sphero {

UdpSpheroLink::UdpSpheroLink(const std::string& host, std::uint16_t command_port,
                             std::uint16_t reply_port, sim::Clock& clock, LinkConfig config)
    : SpheroLink(clock, config), sender_(host, command_port), receiver_(reply_port, "127.0.0.1") {}

void UdpSpheroLink::write(std::span<const std::uint8_t> piece) { sender_.send(piece); }

std::optional<Message> UdpSpheroLink::receive_message(sim::SimTime timeout) {
  const sim::SimTime deadline = clock().now() + timeout;
  for (;;) {
    {
      std::lock_guard lock(mutex_);
      if (auto m = parser_.next()) return m;
    }
    const sim::SimTime left = deadline - clock().now();
    // The datagram wait is in real time; a scaled clock makes it shorter, never longer. With no
    // time left the socket is still read once, without waiting (receive(0) drains what came).
    const auto wait = left > sim::SimTime(0)
                          ? std::max(std::chrono::duration_cast<std::chrono::milliseconds>(left),
                                     std::chrono::milliseconds(1))
                          : std::chrono::milliseconds(0);
    auto datagram = receiver_.receive(wait);
    if (!datagram) {
      if (left <= sim::SimTime(0)) return std::nullopt;
      continue;
    }
    std::lock_guard lock(mutex_);
    parser_.feed(*datagram);
  }
}

std::size_t UdpSpheroLink::malformed() const {
  std::lock_guard lock(mutex_);
  return parser_.malformed();
}

UdpRobotServer::UdpRobotServer(SimulatedSpheroLink& link, std::uint16_t command_port,
                               const std::string& reply_host, std::uint16_t reply_port)
    : link_(link), receiver_(command_port, "127.0.0.1"), sender_(reply_host, reply_port) {
  commands_ = std::thread([this] {
    while (!stop_.load()) {
      auto datagram = receiver_.receive(std::chrono::milliseconds(50));
      if (!datagram) continue;
      datagrams_.fetch_add(1);
      link_.robot_write(*datagram);  // the robot's parser counts garbage as malformed
    }
  });
  replies_thread_ = std::thread([this] {
    while (!stop_.load()) {
      auto message = link_.robot_next(sim::milliseconds(5));
      if (!message) continue;
      try {
        sender_.send(encode(*message));
        replies_.fetch_add(1);
      } catch (const core::Error& e) {
        spdlog::warn("sphero over udp: {}", e.what());
      }
    }
  });
}

UdpRobotServer::~UdpRobotServer() {
  stop_.store(true);
  commands_.join();
  replies_thread_.join();
}

}  // namespace coral::robots::sphero
