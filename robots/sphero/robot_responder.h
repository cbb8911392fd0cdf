#pragma once
/// \file
/// What a SPRK+ answers to a command: the firmware's side of the protocol, shared by the
/// simulated link and by stand-ins for a real robot (the BLE test). It reassembles command
/// packets from writes, validates them, and produces the simple response (OK with data for
/// ping, version, power state; EBAD_CMD for an unknown command; ECHKSUM for a bad checksum).

#include <optional>
#include <vector>

#include "robots/sphero/packet.h"

namespace coral::robots::sphero {

/// The robot's half of the protocol.
class RobotResponder {
 public:
  /// Appends written bytes; returns the commands completed by them (bad packets are counted).
  std::vector<Command> feed(std::span<const std::uint8_t> bytes);
  /// The response the robot sends to `command`, or nothing if SOP2 asks for none.
  std::optional<Response> answer(const Command& command) const;
  /// Every valid command received, in order.
  const std::vector<Command>& received() const { return received_; }
  /// Packets rejected (bad SOP, length or checksum).
  std::size_t malformed() const { return malformed_; }
  /// Responses owed for rejected packets (ECHKSUM), taken by the caller.
  std::vector<Response> take_error_responses();

 private:
  Bytes buffer_;
  std::vector<Command> received_;
  std::vector<Response> errors_;
  std::size_t malformed_ = 0;
};

}  // namespace coral::robots::sphero
