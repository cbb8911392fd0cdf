#pragma once
/// \file
/// A Sphero link carried over UDP, so that a robot agent in another process (another host) can
/// drive a simulated robot: `UdpSpheroLink` sends every written piece of a command packet as one
/// datagram to the server's command port and parses the datagrams that come back on its reply
/// port (responses and asynchronous messages, in the Sphero API's bytes); `UdpRobotServer`, beside
/// the simulator, feeds the datagrams to a `SimulatedSpheroLink`'s robot end and sends back what
/// the robot says. Garbage datagrams are counted as malformed on either side, never fatal.

#include <atomic>
#include <cstdint>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include "robots/camera/udp.h"
#include "robots/sphero/simulated_link.h"
#include "robots/sphero/sphero_link.h"

namespace coral::robots::sphero {

/// The robot agent's end.
class UdpSpheroLink : public SpheroLink {
 public:
  /// Sends to `host`:`command_port`, listens on 127.0.0.1… `reply_port` (0: any free port, see
  /// `reply_port()`). Throws `core::Error` naming the address when a socket cannot be opened.
  UdpSpheroLink(const std::string& host, std::uint16_t command_port, std::uint16_t reply_port,
                sim::Clock& clock, LinkConfig config = {});
  std::size_t malformed() const override;
  std::uint16_t reply_port() const { return receiver_.port(); }

 protected:
  void write(std::span<const std::uint8_t> piece) override;
  std::optional<Message> receive_message(sim::SimTime timeout) override;

 private:
  camera::UdpSender sender_;
  camera::UdpReceiver receiver_;
  mutable std::mutex mutex_;
  MessageParser parser_;
};

/// The simulator's end: one thread takes command datagrams, one sends the robot's messages.
class UdpRobotServer {
 public:
  /// Serves `link` on `command_port` (0: any free port), replying to `reply_host`:`reply_port`.
  UdpRobotServer(SimulatedSpheroLink& link, std::uint16_t command_port,
                 const std::string& reply_host, std::uint16_t reply_port);
  ~UdpRobotServer();
  UdpRobotServer(const UdpRobotServer&) = delete;
  UdpRobotServer& operator=(const UdpRobotServer&) = delete;
  std::uint16_t command_port() const { return receiver_.port(); }
  /// Datagrams taken and messages sent back.
  std::size_t datagrams() const { return datagrams_.load(); }
  std::size_t replies() const { return replies_.load(); }

 private:
  SimulatedSpheroLink& link_;
  camera::UdpReceiver receiver_;
  camera::UdpSender sender_;
  std::atomic<bool> stop_{false};
  std::atomic<std::size_t> datagrams_{0}, replies_{0};
  std::thread commands_, replies_thread_;
};

}  // namespace coral::robots::sphero
