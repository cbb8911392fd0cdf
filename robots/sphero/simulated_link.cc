#include "robots/sphero/simulated_link.h"

#include "core/error.h"
#include "robots/sphero/commands.h"
#include "robots/sphero/describe.h"

namespace coral::robots::sphero {

SimulatedSpheroLink::SimulatedSpheroLink(sim::RobotSimulator& simulator, int robot,
                                         sim::Clock& clock, SimulatedLinkConfig config)
    : SpheroLink(clock, config.link),
      simulator_(simulator),
      robot_(robot),
      config_(config),
      alive_(std::make_shared<bool>(true)) {
  core::require(robot >= 0 && robot < simulator.robot_count(),
                "no simulated robot " + std::to_string(robot));
  if (config_.report_collisions) {
    // The simulator keeps its listeners; `alive_` turns this one off when the link goes away.
    std::weak_ptr<bool> alive = alive_;
    simulator_.on_contact([this, alive](const sim::Contact& c) {
      if (alive.expired() || (c.first != robot_ && c.second != robot_)) return;
      CollisionReport report;
      report.axis = 0x03;
      report.speed = static_cast<int>(
          std::min(255.0, c.closing_speed / std::max(1e-9, simulator_.speed_scale())));
      report.timestamp_ms = static_cast<std::uint32_t>(c.time.count() / 1000000);
      push(AsyncMessage{0x07, collision_data(report)});
    });
  }
}

SimulatedSpheroLink::~SimulatedSpheroLink() { alive_.reset(); }

void SimulatedSpheroLink::push(Message message) {
  std::lock_guard lock(mutex_);
  inbox_.push_back(std::move(message));
  arrived_.notify_all();
}

void SimulatedSpheroLink::execute(const Command& c) {
  const sim::SimTime now = clock().now();
  if (c.did == kDeviceSphero && c.cid == sphero_cid::kRoll && c.data.size() == 4) {
    const int speed = c.data[0];
    const int heading = (c.data[1] << 8) | c.data[2];
    const int state = c.data[3];
    if (state == 0) {
      simulator_.stop(robot_, now);
    } else {
      simulator_.roll(robot_, state == 2 ? 0 : speed, (heading + heading_offset()) % 360, now);
    }
  } else if (c.did == kDeviceSphero && c.cid == sphero_cid::kSetHeading && c.data.size() == 2) {
    std::lock_guard lock(mutex_);
    heading_offset_ = ((c.data[0] << 8) | c.data[1]) % 360;
  } else if ((c.did == kDeviceCore && c.cid == core_cid::kSleep) ||
             (c.did == kDeviceSphero && c.cid == sphero_cid::kSetRawMotors)) {
    simulator_.stop(robot_, now);  // the simulator has no differential drive: raw motors stop it
  } else {
    simulator_.advance_to(now);
  }
}

void SimulatedSpheroLink::write(std::span<const std::uint8_t> piece) {
  std::vector<Command> done;
  std::vector<Response> errors;
  {
    std::lock_guard lock(mutex_);
    done = responder_.feed(piece);
    errors = responder_.take_error_responses();
  }
  for (const Response& e : errors) push(e);
  for (const Command& c : done) {
    execute(c);
    std::optional<Response> r;
    {
      std::lock_guard lock(mutex_);
      r = responder_.answer(c);
    }
    if (r) push(*r);
  }
}

std::optional<Message> SimulatedSpheroLink::receive_message(sim::SimTime timeout) {
  const sim::SimTime deadline = clock().now() + timeout;
  simulator_.advance_to(clock().now());
  {
    std::lock_guard lock(mutex_);
    if (!inbox_.empty()) {
      Message m = std::move(inbox_.front());
      inbox_.pop_front();
      return m;
    }
  }
  // Nothing yet: let time pass (a virtual clock moves, a real one sleeps), then look again.
  clock().sleep_until(deadline);
  simulator_.advance_to(clock().now());
  std::lock_guard lock(mutex_);
  if (inbox_.empty()) return std::nullopt;
  Message m = std::move(inbox_.front());
  inbox_.pop_front();
  return m;
}

std::vector<Command> SimulatedSpheroLink::received_commands() const {
  std::lock_guard lock(mutex_);
  return responder_.received();
}

int SimulatedSpheroLink::heading_offset() const {
  std::lock_guard lock(mutex_);
  return heading_offset_;
}

std::size_t SimulatedSpheroLink::malformed() const {
  std::lock_guard lock(mutex_);
  return responder_.malformed();
}

}  // namespace coral::robots::sphero
