#pragma once
/// \file
/// A `SpheroLink` to a robot of the `sim::RobotSimulator`: written packets are parsed as a SPRK+
/// would parse them and act on the simulated robot at the clock's time (roll, stop, raw motors
/// off, sleep); the robot answers through `RobotResponder`; a contact with another robot arrives as
/// a collision asynchronous message (0x07), as a Sphero with collision detection reports it.

#include <condition_variable>
#include <deque>
#include <mutex>

#include "robots/sim/robot_simulator.h"
#include "robots/sphero/robot_responder.h"
#include "robots/sphero/sphero_link.h"

namespace coral::robots::sphero {

/// Options of the simulated link.
struct SimulatedLinkConfig {
  LinkConfig link;                ///< pacing and write size, as the BLE link
  bool report_collisions = true;  ///< send async 0x07 on each contact of this robot
};

/// The simulated link to robot `robot` of `simulator`.
class SimulatedSpheroLink : public SpheroLink {
 public:
  /// `simulator` and `clock` must outlive the link. Throws `core::Error` for a bad robot index.
  SimulatedSpheroLink(sim::RobotSimulator& simulator, int robot, sim::Clock& clock,
                      SimulatedLinkConfig config = {});
  ~SimulatedSpheroLink() override;

  /// Every command the robot received, in order.
  std::vector<Command> received_commands() const;
  /// The commanded heading offset set by `set_heading` (degrees).
  int heading_offset() const;
  std::size_t malformed() const override;
  int robot() const { return robot_; }

  /// The robot's end of the link, for a bridge that carries the bytes elsewhere
  /// (`UdpRobotServer`): takes written bytes as the robot would, and gives its next message.
  void robot_write(std::span<const std::uint8_t> bytes) { write(bytes); }
  std::optional<Message> robot_next(sim::SimTime timeout) { return receive_message(timeout); }

 protected:
  void write(std::span<const std::uint8_t> piece) override;
  std::optional<Message> receive_message(sim::SimTime timeout) override;

 private:
  void execute(const Command& command);
  void push(Message message);

  sim::RobotSimulator& simulator_;
  int robot_;
  SimulatedLinkConfig config_;
  mutable std::mutex mutex_;
  std::condition_variable arrived_;
  RobotResponder responder_;
  std::deque<Message> inbox_;
  int heading_offset_ = 0;
  std::shared_ptr<bool> alive_;
};

}  // namespace coral::robots::sphero
