#pragma once
/// \file
/// The whole scenario of SPEC §6 in one process, as `coral demo` and the tests run it, built from
/// parts (mission.cc): the platform clock; the arena (the simulated robots, one simulated Sphero
/// link each); the camera, a timer on the platform clock that broadcasts each frame over real UDP
/// on loopback to one feed receiver, whose one reader thread (FeedPump) hands every robot agent
/// the frame as an event; the platform with the broker in the main container and every robot
/// agent in one "robots" container. No part has a thread per robot: the threads are the two
/// containers' workers, the clock's timer thread (none in virtual time) and the feed's reader.
/// Time is a scaled steady clock (1 = real time) or, with speed 0, the platform's virtual clock
/// (platform/clock.h): the same agents and messages, as fast as the CPU allows.
///
/// Reproducibility: the camera noise, the starts and each robot's action sampling are seeded,
/// but the agents share worker threads, so the order in which two robots act and see camera
/// frames can differ between runs with the same seed (in real time as in virtual time).

#include <array>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "policy/fleet_policy.h"
#include "policy/team_policy.h"
#include "robots/agents/broker_agent.h"
#include "robots/agents/fleet_broker_agent.h"
#include "robots/agents/fleet_robot_agent.h"
#include "robots/agents/robot_agent.h"
#include "robots/agents/task_motion.h"
#include "robots/camera/simulated_camera.h"
#include "robots/sim/robot_simulator.h"

namespace coral::robots::agents {

/// One line of the mission's timeline.
struct TimelineEntry {
  double time = 0.0;  ///< simulated seconds since the start
  std::string kind;   ///< "acl" or "state"
  std::string text;   ///< e.g. "broker -> robot0  request  (fipa-request) ((action …))"
};

/// The arena at one camera frame, for live views (e.g. a dashboard).
struct MissionSnapshot {
  double time = 0.0;                 ///< simulated seconds since the start
  std::vector<sim::Vec2> positions;  ///< each robot's true position
  std::vector<int> headings;         ///< each robot's commanded heading (degrees)
  std::vector<std::string>
      states;  ///< each robot agent's latest state ("IDLE", "TO_LOCATION", ...)
  std::vector<sim::Vec2> landmarks, stations;
  /// The fleet's task (then `landmarks` are its goals and `stations` the robots' starts): robot
  /// k's goal (an index in landmarks) or −1, and whether it is alive.
  bool fleet = false;
  std::vector<int> goal_of;
  std::vector<std::uint8_t> alive;
  /// Robot k took over a goal another robot had been allocated (an allocation round after a
  /// robot was lost).
  std::vector<std::uint8_t> took_over;
};

/// The fleet's task (issue 16), instead of the thesis' two: `goals` allocated by the fleet
/// broker's Contract Net among the mission's robots, each robot driving with the shared
/// goal-assigned policy (fleet_robot_agent.h). The robots start at MissionConfig::starts.
struct FleetTask {
  std::vector<sim::Vec2> goals;
  std::shared_ptr<const policy::FleetPolicy> policy;  ///< each robot agent gets its own copy
  FleetRobotConfig robot;                             ///< template (index, fleet size, seed set)
  FleetBrokerConfig broker;                           ///< template (goals and robots set)
  /// Robot k's container stops t simulated seconds after the task's start (the broker's first
  /// call for proposals): in this process its agent is killed (the AMS reports it dead, its robot
  /// stops where it is); with robot agents in other processes, MissionConfig::kill_remote_robot is
  /// called.
  struct Kill {
    int robot = 0;
    double seconds = 0;
  };
  std::vector<Kill> kills;
};

/// Starts and goals for a fleet task drawn from `seed`: whole numbers uniform in [margin, side −
/// margin]², goals at least goal_spacing apart, starts at least start_spacing apart and
/// goal_spacing from every goal (a robot left without a goal never bars the last move onto one).
/// Throws core::Error when they do not fit.
struct FleetLayout {
  std::vector<sim::Vec2> starts, goals;
};
FleetLayout draw_fleet_layout(int robots, int goals, std::uint64_t seed, double goal_spacing = 30,
                              double start_spacing = 20, double margin = 10, double side = 400);

/// Where robot agents hosted by other processes on this host find their robots and the camera
/// (MissionConfig::start_remote_robots).
struct RemoteRobotEndpoints {
  std::uint16_t camera_port = 0;             ///< the camera feed (local broadcast)
  std::vector<std::uint16_t> command_ports;  ///< robot k's Sphero link: datagrams go here …
  std::vector<std::uint16_t> reply_ports;    ///< … and its answers come back to this port
  std::chrono::steady_clock::time_point clock_start;  ///< simulated time 0 (steady clock)
  double speed = 1.0;                                 ///< simulated time relative to real time
  std::vector<std::uint64_t> seeds;                   ///< robot k's action-sampling seed
};

/// The most robots a mission runs (the arena and the camera frame's format allow this many).
inline constexpr int kMaxMissionRobots = 64;

/// Settings of a mission run.
struct MissionConfig {
  int robots = 2;
  camera::CameraNoise noise = camera::CameraNoise::none();
  /// Set: the camera's frames come from the source this makes on the mission's simulated robots
  /// (e.g. the tracker watching rendered footage, robots/vision/vision_camera.h; `coral demo
  /// --camera vision`) instead of the simulated camera with `noise`. They take the same path:
  /// broadcast over UDP to the feed the robot agents read.
  std::function<std::unique_ptr<camera::FrameSource>(sim::RobotSimulator&)> camera_source;
  /// Robot k's LED colour (red, green, blue), set over its link at start; empty: none is set.
  std::vector<std::array<std::uint8_t, 3>> led_colors;
  /// Set: the camera signs its frames with this key and the robot agents' feed takes only
  /// frames that verify (camera_key.h).
  std::optional<camera::CameraKey> camera_key;
  std::uint64_t seed = 0;
  /// Simulated time relative to real time (1 = real time); 0 = the platform's virtual time.
  double speed = 1.0;
  /// Give up (mission failed) after this much wall time.
  std::chrono::milliseconds wall_limit{600000};
  /// Template of every robot agent's settings (robot_index and seed are set per robot).
  RobotAgentConfig robot;
  /// Worker threads of the "robots" container, shared by every robot agent (however many).
  std::size_t robot_workers = 2;
  BrokerConfig broker;
  /// Where the robots start; empty = the stations (robot k at station k).
  std::vector<sim::Vec2> starts;
  /// Called for each timeline entry as it happens (from agent threads; serialised).
  std::function<void(const TimelineEntry&)> on_entry;
  /// Called by the camera's timer after each frame was broadcast, with the feed's UDP port
  /// (tests inject datagrams there). Keep it short: it runs on the clock's timer.
  std::function<void(std::uint16_t port)> on_frame;
  /// Called by the camera's timer after each frame with the arena as it is (live views).
  std::function<void(const MissionSnapshot&)> on_snapshot;
  /// Called once the platform exists, before any agent starts, and once before it ends (e.g.
  /// to attach a dashboard, and to detach it).
  std::function<void(platform::Platform&)> on_platform_start, on_platform_end;
  /// Robot agents in other processes (`coral demo --mqtt`): when set, the mission starts no
  /// robot agent itself. It serves each simulated robot's Sphero link over UDP and calls this
  /// once, after on_platform_start and before the broker starts; the robots' state changes come
  /// back through `report`. Needs speed > 0 (the processes share the steady clock).
  std::function<void(const RemoteRobotEndpoints&, std::function<void(const RobotEvent&)> report)>
      start_remote_robots;
  /// Set: the fleet's task instead of the thesis' (the policies passed to the mission are not
  /// used; see Mission(MissionConfig)).
  std::optional<FleetTask> fleet;
  /// Set: the thesis' mission with every robot driving the fleet's shared goal-assigned policy
  /// behind the shield (task_motion.h, issue 34) instead of team policies (Mission(MissionConfig)).
  /// Its landmarks and stations are the mission's; the robots start at the stations.
  std::optional<SharedTasks> shared;
  /// With remote robot agents and FleetTask::kills: stops robot k's process (called on the
  /// clock's timer thread).
  std::function<void(int robot)> kill_remote_robot;
};

/// What happened.
struct MissionResult {
  /// The broker said every task was done and no two robots ever touched.
  bool success = false;
  MissionOutcome outcome;
  std::vector<TimelineEntry> timeline;
  /// Each robot's true position at every camera frame.
  std::vector<std::vector<sim::Vec2>> trajectories;
  std::vector<sim::Vec2> landmarks, stations;
  std::vector<sim::Contact> contacts;
  std::vector<RobotStatistics> robot_statistics;  ///< empty with remote robot agents
  std::vector<camera::FeedStatistics> feed_statistics;
  std::uint32_t frames_captured = 0, frames_dropped = 0;
  std::size_t messages = 0;  ///< ACL messages routed
  double sim_seconds = 0.0, wall_seconds = 0.0;
  /// The fleet's task: the allocation rounds, and each robot's last goal (−1: none).
  std::vector<AllocationRound> rounds;
  std::vector<int> goal_of;
};

/// Throws core::Error for a configuration no mission accepts (robots 1..kMaxMissionRobots, the
/// policies driving config.robots robots, a speed ≥ 0, remote robot agents only in real time).
void check_mission(const policy::TeamPolicy& landmarks, const policy::TeamPolicy& stations,
                   const MissionConfig& config);
/// The same for the fleet's mission (config.fleet: a policy, 1 … robots goals, one start per
/// robot, kills of robots that exist at times ≥ 0).
void check_fleet_mission(const MissionConfig& config);
/// The same for the thesis' mission with the shared policy (config.shared: a policy, one landmark
/// and one station per robot, no starts of its own).
void check_shared_mission(const MissionConfig& config);

/// One run of the mission, from its parts (mission.cc: the clock, the arena, the camera, the
/// platform with the broker and the robots' container).
class Mission {
 public:
  /// Makes the parts; throws core::Error for an inconsistent configuration (the policies must
  /// drive `config.robots` robots).
  Mission(const policy::TeamPolicy& landmarks, const policy::TeamPolicy& stations,
          MissionConfig config);
  /// The fleet's mission (`config.fleet` set, with a policy, goals and one start per robot) or
  /// the thesis' with the shared policy (`config.shared` set, with a policy and one landmark and
  /// one station per robot); throws core::Error otherwise.
  explicit Mission(MissionConfig config);
  ~Mission();
  Mission(const Mission&) = delete;
  Mission& operator=(const Mission&) = delete;

  /// Runs the mission until the broker's verdict, the wall-time limit or cancel(); once.
  MissionResult run();
  /// Ends a running mission soon, as failed ("cancelled"); thread-safe.
  void cancel();

 private:
  class Parts;
  std::unique_ptr<Parts> parts_;
  std::atomic<bool> ran_{false};
};

/// Runs the mission with these two policies (same number of robots as `config.robots`);
/// throws core::Error for an inconsistent configuration.
MissionResult run_mission(const policy::TeamPolicy& landmarks, const policy::TeamPolicy& stations,
                          const MissionConfig& config);

}  // namespace coral::robots::agents
