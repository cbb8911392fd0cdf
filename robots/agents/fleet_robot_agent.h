#pragma once
/// \file
/// A robot agent of the fleet (issue 16): once the camera sees it, it registers with the DF as a
/// `robot` offering fipa-contract-net, and it answers the broker's calls for proposals
/// (fleet_content.h): `propose` with its travel distance to every goal of the cfp when it is free
/// and has a camera fix, `refuse` when it is busy (driving to or holding a goal) or has no fix.
/// Accepted, it drives to its goal with the fleet's shared goal-assigned policy
/// (policy/fleet_policy.h; `coral arena train --task assigned`), each action the thesis' — roll(20,
/// heading) for 50 ms, stop, look again — and `inform`s once it is within the success distance
/// (SPEC §4: < 5), then holds the goal standing still (IDLE → TO_GOAL → HOLDING). A collision
/// reported by the robot, a camera without a fresh fix for stale_limit, or a task longer than
/// task_limit is answered `failure` and the robot is free again.
///
/// Safety: the shield of the fleet arena and the recovery of a robot that stands too long
/// (goal_driver.h). A goal another robot stands on (closer than the shield lets us come, as a dead
/// robot's body may) for blocked_after looks is answered `failure` goal-blocked. A robot decides
/// only when every robot of the fleet has a fresh fix (a robot it cannot see could be anywhere);
/// otherwise it stops, as the thesis' agent does.
///
/// As RobotAgent does, the agent never blocks its worker: one action is a timed sequence of
/// returns from its behaviour with block_until() on the platform clock; frames arrive as events.

#include <array>
#include <functional>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "core/rng.h"
#include "platform/agent.h"
#include "policy/fleet_policy.h"
#include "robots/agents/fleet_content.h"
#include "robots/agents/goal_driver.h"
#include "robots/agents/robot_agent.h"
#include "robots/camera/feed_receiver.h"
#include "robots/sphero/sphero_link.h"

namespace coral::robots::agents {

/// Settings of a fleet robot agent (the action's timing: the thesis').
struct FleetRobotConfig {
  int robot_index = 0;  ///< camera id and DF property robot-index
  int robots = 1;  ///< the fleet's size: camera ids 0 … robots − 1 are the robots it avoids
  int roll_speed = 20;
  sim::SimTime roll_time = sim::milliseconds(50);
  sim::SimTime settle_time = sim::milliseconds(50);
  sim::SimTime stale_pause = sim::milliseconds(20);
  sim::SimTime stale_limit = sim::milliseconds(10000);
  sim::SimTime task_limit = sim::milliseconds(300000);
  ShieldSettings shield;  ///< the shield and the recovery (goal_driver.h)
  /// Another robot closer to the goal than collision_distance + move − success_distance (the
  /// shield keeps us from reaching it) for this many looks in a row: `failure` goal-blocked
  /// (0: never).
  int blocked_after = 30;
  std::optional<std::array<std::uint8_t, 3>> led_color;
  std::uint64_t seed = 0;  ///< the action-sampling stream
};

/// The fleet robot agent.
class FleetRobotAgent : public platform::Agent {
 public:
  /// The link and feed must outlive the agent and run on the platform's clock.
  FleetRobotAgent(const FleetRobotConfig& config, policy::FleetPolicy policy,
                  sphero::SpheroLink& link, camera::CameraFeedReceiver& feed,
                  std::function<void(const RobotEvent&)> observer = {});

  RobotState robot_state() const { return state_.load(); }
  RobotStatistics statistics() const;
  /// A camera datagram arrived at the feed (thread-safe; posts an event to the agent).
  void frame_arrived();

 protected:
  void setup() override;
  void take_down() override;

 private:
  void contract_net(platform::Behaviour& behaviour);
  acl::AclMessage answer_cfp(const acl::AclMessage& cfp);
  void accepted(const acl::AclMessage& accept);
  void drive_step(platform::Behaviour& behaviour);
  void look(platform::Behaviour& behaviour, sim::SimTime now);
  enum class Fixes { kReady, kStale, kOld };
  Fixes read_positions();
  void result(acl::Performative performative, const std::string& proposition = "",
              const std::string& detail = "");
  void enter(RobotState state, const std::string& detail = "");
  sim::SimTime now() const;

  FleetRobotConfig config_;
  GoalDriver goal_driver_;
  sphero::SpheroLink& link_;
  camera::CameraFeedReceiver& feed_;
  std::function<void(const RobotEvent&)> observer_;
  core::Rng rng_;
  std::atomic<RobotState> state_{RobotState::kIdle};
  platform::Behaviour* driver_ = nullptr;
  std::optional<acl::AclMessage> accept_;  // the accepted proposal being carried out
  FleetGoal goal_;
  sim::SimTime task_started_{0}, last_fresh_{0};
  bool registered_ = false, awaiting_frame_ = false;
  StaleStop stale_;
  ActionSteps steps_;
  policy::XY self_;
  std::vector<policy::XY> others_;
  int blocked_ = 0;
  mutable std::mutex stats_mutex_;
  RobotStatistics stats_;
};

}  // namespace coral::robots::agents
