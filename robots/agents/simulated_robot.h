#pragma once
/// \file
/// A simulated robot of its own for a robot process that has neither a Sphero nor a camera beside
/// it (`coral robot --jade-df … --simulated`, issue 29): the rolling-robot simulator with this
/// one robot, its Sphero link served over UDP on loopback, and the simulated camera, whose
/// frames a timer on the platform clock sends to a feed port on loopback at every capture time.
/// The robot agent reaches them as it reaches a real robot and camera — a UdpSpheroLink to
/// sphero_port() answering on reply_port(), a CameraFeedReceiver on camera_port() — so nothing
/// of the agent changes. The robot is camera id 0 of its own world.

#include <atomic>
#include <cstdint>
#include <memory>

#include "platform/clock.h"
#include "robots/camera/simulated_camera.h"
#include "robots/sim/robot_simulator.h"
#include "robots/sphero/simulated_link.h"
#include "robots/sphero/udp_link.h"

namespace coral::robots::agents {

class SimulatedRobot {
 public:
  /// The robot at `start`; `clock` is the platform's, `sim_clock` the same time for the link.
  /// Ports are free ones of loopback. Frames flow once start() is called.
  SimulatedRobot(sim::Vec2 start, platform::Clock& clock, sim::Clock& sim_clock,
                 sim::SimTime command_interval);
  ~SimulatedRobot();
  SimulatedRobot(const SimulatedRobot&) = delete;
  SimulatedRobot& operator=(const SimulatedRobot&) = delete;

  std::uint16_t sphero_port() const { return server_->command_port(); }
  std::uint16_t reply_port() const { return reply_port_; }
  std::uint16_t camera_port() const { return camera_port_; }
  sim::RobotSimulator& simulator() { return simulator_; }

  /// Starts the camera's frames; stop() ends them (the destructor stops too).
  void start();
  void stop();

 private:
  void schedule();
  void capture();

  platform::Clock& clock_;
  sim::RobotSimulator simulator_;
  sphero::SimulatedSpheroLink link_;
  std::uint16_t reply_port_, camera_port_;
  std::unique_ptr<sphero::UdpRobotServer> server_;
  camera::SimulatedCamera camera_;
  camera::CameraBroadcaster broadcaster_;
  std::atomic<bool> stopped_{false};
};

}  // namespace coral::robots::agents
