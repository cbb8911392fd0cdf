#pragma once
/// \file
/// The robot agent of SPEC §6.1: it registers with the DF as a `robot` service, answers the
/// broker's `navigate` request with `agree`, and runs the state machine
/// IDLE → TO_LOCATION → WAIT → INFORM → TO_STATION → IDLE. While it drives it reads the
/// latest positions of every robot from the camera feed, takes its action from the task's motion
/// (task_motion.h: the thesis' learned team policy of the task, its index in the policy being its
/// robot index, or the fleet's shared goal-assigned policy behind the shield), rolls its Sphero
/// that way — roll(20, heading) for 50 ms, then stop — or stands still a step, and repeats. When
/// every goal is covered (each robot within the success distance of a different goal) it holds
/// still for the wait time and sends `inform` (INFORM); it then holds its landmark, standing still,
/// until the broker — which has every robot's inform by then — sends the `stations` request, and
/// only then drives back to its station with the stations policy (TO_STATION), answering that
/// request when it is back. Holding is what makes the end of a task a team decision: a robot that
/// drove off at its own inform would uncover its landmark while a slower teammate (a stalled
/// Raspberry Pi, a late camera frame) still waits on the team's coverage, and that teammate could
/// never finish. A collision reported by the robot ends the task with `failure`; a stale camera fix
/// stops the robot until the feed is fresh again.
///
/// The agent never blocks its worker: one action is a timed sequence of steps on the platform
/// clock (roll, then stop after roll_time, then look again after settle_time), each a return from
/// its behaviour with block_until(). Camera frames reach it as events (frame_arrived(), which a
/// FeedPump calls), Sphero replies are read without waiting at each step, and a command is only
/// sent once the link's pacing allows it. So a robot agent costs no thread: any number of them
/// share one container and its workers, in real, scaled or virtual time alike.

#include <array>
#include <functional>
#include <map>
#include <optional>
#include <string>

#include "core/rng.h"
#include "platform/agent.h"
#include "platform/df_directory.h"
#include "platform/protocols/request_responder.h"
#include "policy/team_policy.h"
#include "robots/agents/task_motion.h"
#include "robots/camera/feed_receiver.h"
#include "robots/sphero/sphero_link.h"

namespace coral::robots::agents {

/// States of the robot agent's machine (the fleet's robots, fleet_robot_agent.h, use kIdle,
/// kToGoal and kHolding).
enum class RobotState { kIdle, kToLocation, kWait, kInform, kToStation, kToGoal, kHolding };

/// "IDLE", "TO_LOCATION", "WAIT", "INFORM", "TO_STATION", "TO_GOAL", "HOLDING".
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
  /// Set: the LED colour (red, green, blue) sent over the link at start (Sphero 02/20), by
  /// which the camera's tracker knows the robot (robots/vision/led_color.h).
  std::optional<std::array<std::uint8_t, 3>> led_color;
  /// The thesis' JADE broker's jobs (issue 29; its agents.broker and agents.robot): a request
  /// of any content is a job, answered `agree` (or `refuse` while the robot is on its way or
  /// waiting); the robot drives to its landmark, waits there, informs "Job is done!" and drives
  /// back to its station at once, where a new job may reach it on the way, as the thesis'
  /// robots (handleRequestInRobots, handleMoving) do. Off: coral's navigate requests.
  bool thesis_jobs = false;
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
  std::size_t shielded = 0;     ///< fleet robots: moves the shield turned into a stay
  std::size_t escapes = 0;      ///< fleet robots: random moves out of a standstill
};

/// The description of a `robot` service named `local_name` speaking `protocol` in the mission's
/// ontology (property robot-index); its AID is left for the caller to set.
platform::DfAgentDescription robot_service_description(const std::string& local_name,
                                                       int robot_index,
                                                       const std::string& protocol);
/// Registers `agent` with the DF as a `robot` service speaking `protocol` (property
/// robot-index), and logs the DF's answer when it is not a success.
void register_robot_service(platform::Agent& agent, int robot_index, const std::string& protocol);

/// Reads every message the link has without waiting; true if one was a collision (Sphero's
/// collision-detected async message).
bool collision_reported(sphero::SpheroLink& link);

/// The robot stopped once while its camera fixes are stale (it does not drive blind), until
/// a fresh fix clears it.
class StaleStop {
 public:
  /// Stops the robot unless it already is; true when it sent the stop (count it).
  bool stop(sphero::SpheroLink& link);
  /// A fresh fix: the next stale one stops the robot again.
  void clear() { stopped_ = false; }

 private:
  bool stopped_ = false;
};

/// One action's timed steps on the platform clock, as the robot agents take them: after a roll
/// (rolled), the robot is stopped roll_time later, and it looks again settle_time after that; a
/// stay (stayed) looks again after a given time. Each step is a return from the agent's
/// behaviour with block_until(), never a wait on its worker.
class ActionSteps {
 public:
  /// True when it is time to look (decide the next action). Otherwise `behaviour` is blocked
  /// until the next step (the link's pacing, the end of the roll — when the stop is sent — or
  /// of the settling); a message or frame that runs the behaviour early changes no step's time.
  bool ready(platform::Behaviour& behaviour, sphero::SpheroLink& link, sim::SimTime now,
             sim::SimTime settle_time);
  /// A roll went out at `now`: the stop is due at now + roll_time. Blocks `behaviour` until then.
  void rolled(platform::Behaviour& behaviour, sim::SimTime now, sim::SimTime roll_time);
  /// The robot stays: at rest from `now`, it looks again at now + `wait`. Blocks `behaviour`.
  void stayed(platform::Behaviour& behaviour, sim::SimTime now, sim::SimTime wait);
  /// The next look decides at once (a new state).
  void reset() { step_ = Step::kLook; }
  /// When the last action came to rest (−1: none yet): a decision needs a frame taken after it.
  sim::SimTime last_stop() const { return last_stop_; }

 private:
  enum class Step { kLook, kRolling, kSettling };
  Step step_ = Step::kLook;
  sim::SimTime until_{0}, last_stop_{-1};
};

/// The robot agent.
class RobotAgent : public platform::Agent {
 public:
  /// `policies` maps "landmarks" and "stations" to team policies whose agent count is the number
  /// of robots; the link and feed must outlive the agent and run on the platform's clock (see
  /// PlatformSimClock). Time is the platform clock's.
  RobotAgent(const RobotAgentConfig& config, std::map<std::string, policy::TeamPolicy> policies,
             sphero::SpheroLink& link, camera::CameraFeedReceiver& feed,
             std::function<void(const RobotEvent&)> observer = {});
  /// The same with any motion (task_motion.h) for robot config.robot_index of its team.
  RobotAgent(const RobotAgentConfig& config, std::unique_ptr<TaskMotion> motion,
             sphero::SpheroLink& link, camera::CameraFeedReceiver& feed,
             std::function<void(const RobotEvent&)> observer = {});

  /// The current state (thread-safe).
  RobotState robot_state() const { return state_.load(); }
  /// Counters (thread-safe).
  RobotStatistics statistics() const;
  /// A camera datagram arrived at the feed (thread-safe; posts an event to the agent).
  void frame_arrived();

 protected:
  void setup() override;
  void take_down() override;

 private:
  class Responder;
  platform::RequestResponder::Response on_request(const acl::AclMessage& request);
  platform::RequestResponder::Response on_thesis_job(const acl::AclMessage& request);
  void begin_task(const std::string& task, RobotState state, const std::string& detail);
  void drive_step(platform::Behaviour& behaviour);
  void look(platform::Behaviour& behaviour, sim::SimTime now);
  void wait_for_frame(platform::Behaviour& behaviour, sim::SimTime timeout);
  sim::SimTime now() const;
  enum class Fixes { kReady, kStale, kOld };
  Fixes read_positions(std::vector<policy::XY>& positions);
  bool goals_covered(const std::vector<policy::XY>& positions, const std::string& task,
                     double distance) const;
  void move(platform::Behaviour& behaviour, const std::vector<policy::XY>& positions,
            sim::SimTime now);
  bool check_collision();
  void enter(RobotState state, const std::string& detail = "");
  void finish_with_failure(const std::string& proposition, const std::string& detail);
  void answer(std::optional<acl::AclMessage>& request, acl::Performative performative,
              const std::string& proposition = "", const std::string& detail = "");

  RobotAgentConfig config_;
  std::unique_ptr<TaskMotion> motion_;
  sphero::SpheroLink& link_;
  camera::CameraFeedReceiver& feed_;
  std::function<void(const RobotEvent&)> observer_;
  core::Rng rng_;
  std::atomic<RobotState> state_{RobotState::kIdle};
  platform::RequestResponder* responder_ = nullptr;
  platform::Behaviour* driver_ = nullptr;
  std::optional<acl::AclMessage> landmarks_request_, stations_request_;
  std::string last_failure_;  // why the last return to the stations failed ("" = it did not)
  std::string task_;          // policy used in the current motion state
  sim::SimTime task_started_{0}, covered_since_{-1}, uncovered_since_{-1}, last_fresh_{0};
  StaleStop stale_;
  ActionSteps steps_;
  bool awaiting_frame_ = false;        // the driver waits for a newer camera frame
  std::vector<policy::XY> positions_;  // every robot's position of one look (sized for the team)
  mutable std::mutex stats_mutex_;
  RobotStatistics stats_;
};

}  // namespace coral::robots::agents
