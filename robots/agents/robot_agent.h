#pragma once
/// \file
/// The robot agent of SPEC §6.1: it registers with the DF as a `robot` service, answers the
/// broker's `navigate` request with `agree`, and runs the state machine
/// IDLE → TO_LOCATION → WAIT → INFORM → TO_STATION → IDLE. While it drives it reads the
/// latest positions of every robot from the camera feed, samples its own action from the
/// learned policy of the current task (its index in the policy is its robot index), rolls its
/// Sphero that way — roll(20, heading) for 50 ms, then stop — and repeats. When every goal is
/// covered (each robot within the success distance of a different goal) it holds still for the
/// wait time and sends `inform` (INFORM); it then holds its landmark, standing still, until the
/// broker — which has every robot's inform by then — sends the `stations` request, and only then
/// drives back to its station with the stations policy (TO_STATION), answering that request when
/// it is back. Holding is what makes the end of a task a team decision: a robot that drove off
/// at its own inform would uncover its landmark while a slower teammate (a stalled Raspberry Pi,
/// a late camera frame) still waits on the team's coverage, and that teammate could never
/// finish. A collision reported by the robot ends the task with `failure`; a stale camera fix
/// stops the robot until the feed is fresh again.
///
/// The agent reads its feed receiver on a thread of its own (started in setup, joined in
/// take_down), so positions are current whenever it looks. Driving blocks the agent's worker for
/// one action at a time (about 100 ms of robot time), as an agent on a robot's own computer would:
/// give each robot agent its own container with one worker thread. ACL messages are handled between
/// two actions.

#include <functional>
#include <map>
#include <optional>
#include <string>
#include <thread>

#include "core/rng.h"
#include "platform/agent.h"
#include "platform/protocols/request_responder.h"
#include "policy/team_policy.h"
#include "robots/agents/lockstep_clock.h"
#include "robots/camera/feed_receiver.h"
#include "robots/sphero/sphero_link.h"

namespace coral::robots::agents {

/// States of the robot agent's machine.
enum class RobotState { kIdle, kToLocation, kWait, kInform, kToStation };

/// "IDLE", "TO_LOCATION", "WAIT", "INFORM", "TO_STATION".
const char* to_string(RobotState state);

/// Settings of a robot agent (defaults: the thesis').
struct RobotAgentConfig {
  int robot_index = 0;                                  ///< index in the policies and camera id
  int roll_speed = 20;                                  ///< Sphero speed of one action
  sim::SimTime roll_time = sim::milliseconds(50);       ///< roll, then stop after this long
  sim::SimTime settle_time = sim::milliseconds(50);     ///< after the stop, before looking again
  sim::SimTime wait_time = sim::milliseconds(2000);     ///< WAIT: goals covered this long
  sim::SimTime stale_pause = sim::milliseconds(20);     ///< re-check after a stale fix
  sim::SimTime stale_limit = sim::milliseconds(10000);  ///< no fresh fix this long: failure
  sim::SimTime task_limit = sim::milliseconds(300000);  ///< a task not done by then: failure
  double success_distance = 5.0;                        ///< SPEC §4: goal covered at distance < 5
  /// WAIT keeps counting while every goal stays within success_distance + this (camera noise
  /// makes a covered goal flicker); a robot farther away for a quarter of the wait time restarts
  /// the wait, and for a whole wait time makes the agent drive again (TO_LOCATION).
  double wait_tolerance = 3.0;
  bool greedy = false;     ///< most preferred action instead of sampling
  std::uint64_t seed = 0;  ///< the action-sampling stream
};

/// What the robot agent reports to an observer (the demo's timeline, tests).
struct RobotEvent {
  std::string agent;
  RobotState state = RobotState::kIdle;
  sim::SimTime time{0};
  std::string detail;
};

/// Counters of one robot agent.
struct RobotStatistics {
  std::size_t actions = 0;      ///< roll commands sent
  std::size_t stale_stops = 0;  ///< times the robot was stopped for a stale fix
  std::size_t collisions = 0;   ///< collision messages from the robot while driving
};

/// The robot agent.
class RobotAgent : public platform::Agent {
 public:
  /// `policies` maps "landmarks" and "stations" to team policies whose agent count is the number
  /// of robots; the link, feed and clock must outlive the agent. `lockstep`, when given, is the
  /// clock itself in virtual-time runs: the agent drives it while it is not idle.
  RobotAgent(const RobotAgentConfig& config, std::map<std::string, policy::TeamPolicy> policies,
             sphero::SpheroLink& link, camera::CameraFeedReceiver& feed, sim::Clock& clock,
             LockstepClock* lockstep = nullptr,
             std::function<void(const RobotEvent&)> observer = {});

  ~RobotAgent() override;

  /// The current state (thread-safe).
  RobotState robot_state() const { return state_.load(); }
  /// Counters (thread-safe).
  RobotStatistics statistics() const;

 protected:
  void setup() override;
  void take_down() override;

 private:
  class Responder;
  platform::RequestResponder::Response on_request(const acl::AclMessage& request);
  void drive_step(platform::Behaviour& behaviour);
  enum class Fixes { kReady, kStale, kOld };
  Fixes read_positions(std::vector<policy::XY>& positions);
  bool goals_covered(const std::vector<policy::XY>& positions, const std::string& task,
                     double distance) const;
  void act_once(const std::vector<policy::XY>& positions, const std::string& task);
  bool check_collision();
  void enter(RobotState state, const std::string& detail = "");
  void finish_with_failure(const std::string& proposition, const std::string& detail);
  void answer(std::optional<acl::AclMessage>& request, acl::Performative performative,
              const std::string& proposition = "", const std::string& detail = "");

  RobotAgentConfig config_;
  std::map<std::string, policy::TeamPolicy> policies_;
  sphero::SpheroLink& link_;
  camera::CameraFeedReceiver& feed_;
  sim::Clock& clock_;
  LockstepClock* lockstep_;
  std::function<void(const RobotEvent&)> observer_;
  core::Rng rng_;
  std::vector<int> actions_;  // every robot's action of one step, as many as the team has
  std::atomic<RobotState> state_{RobotState::kIdle};
  platform::RequestResponder* responder_ = nullptr;
  platform::Behaviour* driver_ = nullptr;
  std::optional<acl::AclMessage> landmarks_request_, stations_request_;
  std::string last_failure_;  // why the last return to the stations failed ("" = it did not)
  std::string task_;          // policy used in the current motion state
  sim::SimTime task_started_{0}, covered_since_{-1}, uncovered_since_{-1}, last_fresh_{0},
      last_stop_{-1};
  bool stopped_for_stale_ = false;
  std::atomic<bool> stop_feed_{false};
  std::thread feed_thread_;  // reads the camera datagrams as they come
  mutable std::mutex stats_mutex_;
  RobotStatistics stats_;
};

}  // namespace coral::robots::agents
