#include "robots/agents/fleet_robot_agent.h"

#include <cmath>

#include "core/error.h"
#include "platform/agent_management.h"
#include "platform/platform.h"
#include "platform/protocols/contract_net.h"
#include "platform/protocols/request_responder.h"
#include "robots/agents/mission_content.h"
#include "robots/sim/geometry.h"
#include "robots/sphero/commands.h"

namespace coral::robots::agents {

using acl::AclMessage;
using acl::Performative;

FleetRobotAgent::FleetRobotAgent(const FleetRobotConfig& config, policy::FleetPolicy policy,
                                 sphero::SpheroLink& link, camera::CameraFeedReceiver& feed,
                                 std::function<void(const RobotEvent&)> observer)
    : config_(config),
      goal_driver_(std::move(policy), config.shield),
      link_(link),
      feed_(feed),
      observer_(std::move(observer)),
      rng_(config_.seed) {
  if (config_.robots < 1 || config_.robot_index < 0 || config_.robot_index >= config_.robots)
    throw core::Error("fleet robot: robot index " + std::to_string(config_.robot_index) +
                      " is outside the fleet's " + std::to_string(config_.robots) + " robots");
  others_.reserve(static_cast<std::size_t>(config_.robots));
}

sim::SimTime FleetRobotAgent::now() const { return clock().now().time_since_epoch(); }

RobotStatistics FleetRobotAgent::statistics() const {
  std::lock_guard lock(stats_mutex_);
  return stats_;
}

void FleetRobotAgent::frame_arrived() {
  post([this] {
    if (!registered_) {
      // A robot offers its service once the camera sees it: one it cannot see could not say
      // what a goal costs it, nor drive.
      const auto fix = feed_.fresh(static_cast<std::uint16_t>(config_.robot_index));
      if (!fix || !fix->observation.detected()) return;
      registered_ = true;
      register_robot_service(*this, config_.robot_index, platform::kFipaContractNet);
      enter(RobotState::kIdle, "seen by the camera; registered with the DF as a robot");
    }
    if (awaiting_frame_ && driver_ != nullptr) {
      awaiting_frame_ = false;
      driver_->restart();
    }
  });
}

void FleetRobotAgent::setup() {
  if (config_.led_color) {
    const auto& c = *config_.led_color;
    link_.send(sphero::set_rgb_led(c[0], c[1], c[2]));
  }
  add_behaviour(std::make_unique<platform::LambdaCyclic>(
      [this](platform::Behaviour& b) { contract_net(b); }));
  driver_ = add_behaviour(
      std::make_unique<platform::LambdaCyclic>([this](platform::Behaviour& b) { drive_step(b); }));
}

void FleetRobotAgent::take_down() {
  if (state_.load() == RobotState::kToGoal) link_.send(sphero::stop());
}

void FleetRobotAgent::enter(RobotState state, const std::string& detail) {
  state_.store(state);
  steps_.reset();
  if (observer_) observer_({local_name(), state, now(), detail});
}

void FleetRobotAgent::contract_net(platform::Behaviour& behaviour) {
  auto m = receive(acl::MessageTemplate::match_protocol(platform::kFipaContractNet));
  if (!m) return behaviour.block();
  AclMessage reply;
  if (m->performative == Performative::kCfp) {
    try {
      reply = answer_cfp(*m);
    } catch (const platform::NotUnderstood& e) {
      reply = m->create_reply(Performative::kNotUnderstood);
      reply.content = refuse_content("error", e.what());
    }
  } else if (m->performative == Performative::kAcceptProposal) {
    try {
      accepted(*m);
      return;
    } catch (const platform::NotUnderstood& e) {
      reply = m->create_reply(Performative::kNotUnderstood);
      reply.content = refuse_content("error", e.what());
    }
  } else {
    return;  // reject-proposal: nothing to do; anything else is not ours
  }
  reply.protocol = platform::kFipaContractNet;
  reply.language = platform::kSlLanguage;
  reply.ontology = kArenaOntology;
  send(std::move(reply));
}

AclMessage FleetRobotAgent::answer_cfp(const AclMessage& cfp) {
  const auto goals = parse_cfp(cfp);  // NotUnderstood for a bad content
  const RobotState state = state_.load();
  if (state != RobotState::kIdle) {
    AclMessage refuse = cfp.create_reply(Performative::kRefuse);
    refuse.content = refuse_content("busy", std::string("the robot is ") + to_string(state) +
                                                " (goal " + std::to_string(goal_.id) + ")");
    return refuse;
  }
  const auto fix = feed_.fresh(static_cast<std::uint16_t>(config_.robot_index));
  if (!fix || !fix->observation.detected()) {
    AclMessage refuse = cfp.create_reply(Performative::kRefuse);
    refuse.content = refuse_content("no-fix", "the camera does not see the robot");
    return refuse;
  }
  std::vector<GoalCost> costs;
  for (const auto& g : goals)
    costs.push_back({g.id, std::hypot(g.x - fix->observation.x, g.y - fix->observation.y)});
  AclMessage propose = cfp.create_reply(Performative::kPropose);
  propose.content = costs_content(costs);
  return propose;
}

void FleetRobotAgent::accepted(const AclMessage& accept) {
  const FleetGoal goal = parse_accept(accept);  // NotUnderstood for a bad content
  if (state_.load() != RobotState::kIdle) {
    AclMessage failure = accept.create_reply(Performative::kFailure);
    failure.protocol = platform::kFipaContractNet;
    failure.content =
        goal_failure_content(goal, "busy", "already driving to goal " + std::to_string(goal_.id));
    send(std::move(failure));
    return;
  }
  accept_ = accept;
  goal_ = goal;
  blocked_ = 0;
  goal_driver_.reset();
  task_started_ = last_fresh_ = now();
  enter(RobotState::kToGoal, "goal " + std::to_string(goal.id) + " at (" +
                                 std::to_string(static_cast<int>(goal.x)) + ", " +
                                 std::to_string(static_cast<int>(goal.y)) + ")");
  driver_->restart();
}

void FleetRobotAgent::result(Performative performative, const std::string& proposition,
                             const std::string& detail) {
  if (!accept_) return;
  AclMessage m = accept_->create_reply(performative);
  m.protocol = platform::kFipaContractNet;
  m.language = platform::kSlLanguage;
  m.ontology = kArenaOntology;
  m.content = performative == Performative::kInform
                  ? goal_done_content(goal_)
                  : goal_failure_content(goal_, proposition, detail);
  send(std::move(m));
  accept_.reset();
}

FleetRobotAgent::Fixes FleetRobotAgent::read_positions() {
  // Decide only on a frame taken after the last action came to rest, and only when every robot
  // of the fleet is seen.
  const sim::SimTime rest = steps_.last_stop() + config_.settle_time / 2;
  others_.clear();
  bool old = false;
  for (int i = 0; i < config_.robots; ++i) {
    const auto fix = feed_.fresh(static_cast<std::uint16_t>(i));
    if (!fix || !fix->observation.detected()) return Fixes::kStale;
    const policy::XY p{fix->observation.x, fix->observation.y};
    if (i == config_.robot_index) {
      old = fix->capture_time < rest;
      self_ = p;
    } else {
      others_.push_back(p);
    }
  }
  return old ? Fixes::kOld : Fixes::kReady;
}

void FleetRobotAgent::drive_step(platform::Behaviour& behaviour) {
  const sim::SimTime t = now();
  if (state_.load() != RobotState::kToGoal) return behaviour.block();
  if (steps_.ready(behaviour, link_, t, config_.settle_time)) look(behaviour, t);
}

void FleetRobotAgent::look(platform::Behaviour& behaviour, sim::SimTime now) {
  awaiting_frame_ = false;
  auto fail = [&](const std::string& proposition, const std::string& detail) {
    link_.send(sphero::stop());
    result(Performative::kFailure, proposition, detail);
    enter(RobotState::kIdle, proposition + ": " + detail);
  };
  if (collision_reported(link_)) {
    {
      std::lock_guard lock(stats_mutex_);
      ++stats_.collisions;
    }
    return fail("collision", "the robot reported a collision");
  }
  if (now - task_started_ > config_.task_limit)
    return fail("timeout", "goal " + std::to_string(goal_.id) + " not reached in time");
  const Fixes fixes = read_positions();
  if (fixes == Fixes::kOld) {
    // Every robot seen, but our fix predates the last action's rest: wait for a newer frame.
    if (now - last_fresh_ > config_.stale_limit) return fail("stale-camera", "no new camera frame");
    awaiting_frame_ = true;
    return behaviour.block(config_.stale_pause / 4);
  }
  if (fixes == Fixes::kStale) {
    if (stale_.stop(link_)) {
      std::lock_guard lock(stats_mutex_);
      ++stats_.stale_stops;
    }
    if (now - last_fresh_ > config_.stale_limit)
      return fail("stale-camera", "no fresh camera fix of every robot");
    awaiting_frame_ = true;
    return behaviour.block(config_.stale_pause);
  }
  stale_.clear();
  last_fresh_ = now;
  const auto& spec = goal_driver_.policy().spec();
  if (std::hypot(self_.x - goal_.x, self_.y - goal_.y) < spec.success_distance) {
    result(Performative::kInform);
    return enter(RobotState::kHolding, "at goal " + std::to_string(goal_.id));
  }
  // Another robot standing on the goal (closer to it than the shield lets us come: a dead robot,
  // say) for blocked_after looks in a row: the goal cannot be reached without touching it.
  const double reach = spec.collision_distance + spec.move - spec.success_distance;
  int blocker = -1;
  for (std::size_t q = 0; q < others_.size() && blocker < 0; ++q)
    if (std::hypot(others_[q].x - goal_.x, others_[q].y - goal_.y) < reach)
      blocker = static_cast<int>(q) + (static_cast<int>(q) >= config_.robot_index ? 1 : 0);
  blocked_ = blocker >= 0 ? blocked_ + 1 : 0;
  if (config_.blocked_after > 0 && blocked_ >= config_.blocked_after)
    return fail("goal-blocked",
                "robot" + std::to_string(blocker) + " stands on goal " + std::to_string(goal_.id));
  const GoalMove move = goal_driver_.decide(self_, {goal_.x, goal_.y}, others_, rng_);
  const int action = move.action;
  if (move.shielded || move.escaped) {
    std::lock_guard lock(stats_mutex_);
    stats_.shielded += move.shielded ? 1 : 0;
    stats_.escapes += move.escaped ? 1 : 0;
  }
  if (action == policy::FleetObservationSpec::kStay) {
    // Stay one action's time: look again after a roll and a settle.
    return steps_.stayed(behaviour, now, config_.roll_time + config_.settle_time);
  }
  link_.send(sphero::roll(config_.roll_speed, sim::heading_for_action(action)));
  steps_.rolled(behaviour, now, config_.roll_time);
  std::lock_guard lock(stats_mutex_);
  ++stats_.actions;
}

}  // namespace coral::robots::agents
