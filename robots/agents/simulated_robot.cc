#include "robots/agents/simulated_robot.h"

#include "robots/camera/udp.h"

namespace coral::robots::agents {

namespace {

sphero::SimulatedLinkConfig link_config(sim::SimTime command_interval) {
  sphero::SimulatedLinkConfig c;
  c.link.command_interval = command_interval;
  return c;
}

}  // namespace

SimulatedRobot::SimulatedRobot(sim::Vec2 start, platform::Clock& clock, sim::Clock& sim_clock,
                               sim::SimTime command_interval)
    : clock_(clock),
      simulator_({}, {start}),
      link_(simulator_, 0, sim_clock, link_config(command_interval)),
      reply_port_(camera::free_udp_port()),
      camera_port_(camera::free_udp_port()),
      server_(std::make_unique<sphero::UdpRobotServer>(link_, 0, "127.0.0.1", reply_port_)),
      camera_(simulator_),
      broadcaster_(camera_, "127.0.0.1", camera_port_) {}

SimulatedRobot::~SimulatedRobot() { stop(); }

void SimulatedRobot::start() { schedule(); }

void SimulatedRobot::stop() {
  stopped_.store(true);  // a capture running now sets no next one
  clock_.cancel(this);
}

void SimulatedRobot::schedule() {
  if (stopped_.load()) return;
  clock_.call_at(platform::Clock::time_point(camera_.next_capture()), this, [this] { capture(); });
}

void SimulatedRobot::capture() {
  broadcaster_.run_until(clock_.now().time_since_epoch());
  schedule();
}

}  // namespace coral::robots::agents
