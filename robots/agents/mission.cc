#include "robots/agents/mission.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <condition_variable>
#include <cstdlib>
#include <memory>
#include <mutex>
#include <optional>

#include "core/error.h"
#include "platform/platform.h"
#include "robots/agents/feed_pump.h"
#include "robots/agents/mission_content.h"
#include "robots/agents/platform_time.h"
#include "robots/camera/feed_receiver.h"
#include "robots/sphero/simulated_link.h"
#include "robots/sphero/udp_link.h"

namespace coral::robots::agents {

namespace {

std::string describe(const acl::AclMessage& m) {
  std::string text = m.sender ? std::string(m.sender->local_name()) : "?";
  text += " -> ";
  for (std::size_t i = 0; i < m.receivers.size(); ++i)
    text += (i ? "," : "") + std::string(m.receivers[i].local_name());
  text += "  ";
  text += acl::to_string(m.performative);
  if (!m.protocol.empty()) text += " [" + m.protocol + "]";
  std::string content = m.content;
  if (content.size() > 110) {
    content.resize(107);
    content += "...";
  }
  if (!content.empty()) text += "  " + content;
  return text;
}

std::vector<sim::Vec2> vec2_points(const std::vector<policy::XY>& points) {
  std::vector<sim::Vec2> out;
  for (const auto& g : points) out.push_back({g.x, g.y});
  return out;
}

std::uint64_t robot_seed(std::uint64_t mission_seed, int robot) {
  return mission_seed * 1000003ULL + static_cast<std::uint64_t>(robot) + 1;
}

}  // namespace

namespace {

void check_common(const MissionConfig& config) {
  const int n = config.robots;
  if (n < 1 || n > kMaxMissionRobots)
    throw core::Error("mission: robots must be 1.." + std::to_string(kMaxMissionRobots) + ", not " +
                      std::to_string(n));
  if (config.speed < 0) throw core::Error("mission: speed must be > 0 (or 0 for virtual time)");
  if (config.start_remote_robots && config.speed == 0)
    throw core::Error(
        "mission: robot agents in other processes need real time (speed > 0), not virtual time");
  if (!config.starts.empty() && static_cast<int>(config.starts.size()) != n)
    throw core::Error("mission: " + std::to_string(config.starts.size()) + " starts for " +
                      std::to_string(n) + " robots");
}

}  // namespace

void check_mission(const policy::TeamPolicy& landmarks, const policy::TeamPolicy& stations,
                   const MissionConfig& config) {
  check_common(config);
  const int n = config.robots;
  if (landmarks.num_agents() != n || stations.num_agents() != n) {
    throw core::Error("mission: the policies drive " + std::to_string(landmarks.num_agents()) +
                      " and " + std::to_string(stations.num_agents()) +
                      " robots, the mission has " + std::to_string(n));
  }
}

void check_fleet_mission(const MissionConfig& config) {
  check_common(config);
  core::require(config.fleet.has_value(), "mission: no fleet task");
  const FleetTask& fleet = *config.fleet;
  const int n = config.robots;
  core::require(fleet.policy != nullptr, "mission: the fleet task has no policy");
  core::require(!fleet.goals.empty() && static_cast<int>(fleet.goals.size()) <= n,
                "mission: the fleet task has " + std::to_string(fleet.goals.size()) +
                    " goals for " + std::to_string(n) + " robots",
                "give 1 … robots goals");
  core::require(static_cast<int>(config.starts.size()) == n,
                "mission: the fleet task needs one start per robot (draw_fleet_layout)");
  for (const auto& kill : fleet.kills) {
    core::require(kill.robot >= 0 && kill.robot < n,
                  "mission: kill of robot " + std::to_string(kill.robot) + ", the fleet has " +
                      std::to_string(n) + " robots (0 … " + std::to_string(n - 1) + ")");
    core::require(kill.seconds >= 0 && std::isfinite(kill.seconds),
                  "mission: kill of robot " + std::to_string(kill.robot) + " at " +
                      std::to_string(kill.seconds) + " s",
                  "a time ≥ 0");
  }
  if (!fleet.kills.empty() && config.start_remote_robots && !config.kill_remote_robot)
    throw core::Error("mission: kills of remote robot agents need kill_remote_robot");
}

void check_shared_mission(const MissionConfig& config) {
  check_common(config);
  core::require(config.shared.has_value(), "mission: no shared tasks");
  const SharedTasks& shared = *config.shared;
  const auto n = static_cast<std::size_t>(config.robots);
  core::require(shared.policy != nullptr, "mission: the shared tasks have no policy");
  core::require(shared.landmarks.size() == n && shared.stations.size() == n,
                "mission: " + std::to_string(shared.landmarks.size()) + " landmarks and " +
                    std::to_string(shared.stations.size()) + " stations for " + std::to_string(n) +
                    " robots",
                "give one landmark and one station per robot (envs::arena_for)");
  core::require(config.starts.empty(),
                "mission: with the shared policy the robots start at the stations",
                "leave MissionConfig::starts empty");
}

FleetLayout draw_fleet_layout(int robots, int goals, std::uint64_t seed, double goal_spacing,
                              double start_spacing, double margin, double side) {
  core::require(
      robots >= 1 && goals >= 1 && goals <= robots,
      "fleet layout: " + std::to_string(goals) + " goals for " + std::to_string(robots) + " robots",
      "give 1 … robots goals");
  auto rng = core::Rng::stream(seed, "fleet-layout");
  FleetLayout layout;
  auto far = [](const std::vector<sim::Vec2>& points, sim::Vec2 p, double spacing) {
    return std::all_of(points.begin(), points.end(), [&](const sim::Vec2& q) {
      return std::hypot(p.x - q.x, p.y - q.y) >= spacing;
    });
  };
  auto draw = [&](std::vector<sim::Vec2>& into, int count, double spacing, bool avoid_goals,
                  const char* what) {
    for (int i = 0; i < count; ++i) {
      bool placed = false;
      for (int attempt = 0; attempt < 100000 && !placed; ++attempt) {
        const sim::Vec2 p{std::round(rng.uniform(margin, side - margin)),
                          std::round(rng.uniform(margin, side - margin))};
        if (far(into, p, spacing) && (!avoid_goals || far(layout.goals, p, goal_spacing))) {
          into.push_back(p);
          placed = true;
        }
      }
      if (!placed)
        throw core::Error("fleet layout: " + std::to_string(count) + " " + what +
                              " do not fit the arena at spacing " + std::to_string(spacing),
                          "fewer robots or goals");
    }
  };
  draw(layout.goals, goals, goal_spacing, false, "goals");
  draw(layout.starts, robots, start_spacing, true, "starts");
  return layout;
}

namespace {

// What the mission records as it runs: the timeline and each robot agent's latest state.
class Timeline {
 public:
  Timeline(const MissionConfig& config, const platform::Clock& clock, int robots)
      : config_(config), clock_(clock), states_(static_cast<std::size_t>(robots), "IDLE") {}

  void add(std::string kind, std::string text) {
    TimelineEntry e{seconds(clock_.now().time_since_epoch()), std::move(kind), std::move(text)};
    std::lock_guard lock(mutex_);
    if (config_.on_entry) config_.on_entry(e);
    entries_.push_back(std::move(e));
  }
  void robot_event(const RobotEvent& e) {
    add("state",
        e.agent + "  " + to_string(e.state) + (e.detail.empty() ? "" : "  (" + e.detail + ")"));
    if (e.agent.rfind("robot", 0) != 0) return;
    const int index = std::atoi(e.agent.c_str() + 5);
    std::lock_guard lock(mutex_);
    if (index >= 0 && index < static_cast<int>(states_.size()) &&
        (alive_.empty() || alive_[static_cast<std::size_t>(index)]))
      states_[static_cast<std::size_t>(index)] = to_string(e.state);
  }
  std::vector<std::string> states() const {
    std::lock_guard lock(mutex_);
    return states_;
  }
  // The fleet's allocation and deaths, for snapshots.
  void allocated(const std::string& robot, int goal) {
    const int index = std::atoi(robot.c_str() + 5);
    std::lock_guard lock(mutex_);
    if (goal_of_.empty()) goal_of_.assign(states_.size(), -1);
    if (took_over_.empty()) took_over_.assign(states_.size(), 0);
    if (index < 0 || index >= static_cast<int>(goal_of_.size())) return;
    if (std::find(ever_allocated_.begin(), ever_allocated_.end(), goal) != ever_allocated_.end())
      took_over_[static_cast<std::size_t>(index)] = 1;
    ever_allocated_.push_back(goal);
    goal_of_[static_cast<std::size_t>(index)] = goal;
  }
  std::vector<std::uint8_t> took_over() const {
    std::lock_guard lock(mutex_);
    return took_over_.empty() ? std::vector<std::uint8_t>(states_.size(), 0) : took_over_;
  }
  void killed(int index) {
    std::lock_guard lock(mutex_);
    if (alive_.empty()) alive_.assign(states_.size(), 1);
    alive_[static_cast<std::size_t>(index)] = 0;
    states_[static_cast<std::size_t>(index)] = "KILLED";
    if (goal_of_.empty()) goal_of_.assign(states_.size(), -1);
    goal_of_[static_cast<std::size_t>(index)] = -1;
  }
  std::vector<int> goal_of() const {
    std::lock_guard lock(mutex_);
    return goal_of_.empty() ? std::vector<int>(states_.size(), -1) : goal_of_;
  }
  std::vector<std::uint8_t> alive() const {
    std::lock_guard lock(mutex_);
    return alive_.empty() ? std::vector<std::uint8_t>(states_.size(), 1) : alive_;
  }
  std::vector<TimelineEntry> take() {
    std::lock_guard lock(mutex_);
    return std::move(entries_);
  }

 private:
  static double seconds(platform::Clock::duration d) { return sim::seconds(d); }
  const MissionConfig& config_;
  const platform::Clock& clock_;
  mutable std::mutex mutex_;
  std::vector<TimelineEntry> entries_;
  std::vector<std::string> states_;
  std::vector<int> goal_of_, ever_allocated_;
  std::vector<std::uint8_t> alive_, took_over_;
};

// The simulated robots and their Sphero links (served over UDP for robot agents elsewhere).
class Arena {
 public:
  Arena(const MissionConfig& config, std::vector<sim::Vec2> starts, sim::Clock& clock)
      : simulator_({}, std::move(starts)) {
    sphero::SimulatedLinkConfig link_config;
    link_config.link.command_interval = config.robot.roll_time;  // roll for 50 ms, then stop
    for (int i = 0; i < config.robots; ++i)
      links_.push_back(
          std::make_unique<sphero::SimulatedSpheroLink>(simulator_, i, clock, link_config));
  }
  sim::RobotSimulator& simulator() { return simulator_; }
  sphero::SimulatedSpheroLink& link(int i) { return *links_[static_cast<std::size_t>(i)]; }
  int robots() const { return static_cast<int>(links_.size()); }
  // Serves each link over UDP; fills the endpoints' ports.
  void serve(RemoteRobotEndpoints& endpoints) {
    for (int i = 0; i < robots(); ++i) {
      const std::uint16_t reply_port = camera::free_udp_port();  // the agent's link listens there
      servers_.push_back(
          std::make_unique<sphero::UdpRobotServer>(link(i), 0, "127.0.0.1", reply_port));
      endpoints.command_ports.push_back(servers_.back()->command_port());
      endpoints.reply_ports.push_back(reply_port);
    }
  }

 private:
  sim::RobotSimulator simulator_;
  std::vector<std::unique_ptr<sphero::SimulatedSpheroLink>> links_;
  std::vector<std::unique_ptr<sphero::UdpRobotServer>> servers_;
};

// The simulated camera on the platform's clock: at every capture time a timer broadcasts the
// frames over UDP to the feed, records the true positions and hands the hooks a snapshot. The feed
// (one receiver for every robot agent of this process) is read by the pump.
class Camera {
 public:
  Camera(const MissionConfig& config, Arena& arena, platform::Clock& clock, sim::Clock& sim_clock,
         const Timeline& timeline, std::vector<sim::Vec2> landmarks,
         std::vector<sim::Vec2> stations)
      : config_(config),
        arena_(arena),
        clock_(clock),
        timeline_(timeline),
        camera_(config.camera_source ? config.camera_source(arena.simulator())
                                     : std::make_unique<camera::SimulatedCamera>(
                                           arena.simulator(), camera_config(config))),
        feed_(sim_clock, camera::FeedReceiverConfig{0, camera::FeedFormat::kAuto,
                                                    sim::milliseconds(250), config.camera_key}),
        broadcaster_(*camera_, camera::kLocalBroadcast, feed_.port(), false, config.camera_key),
        pump_(feed_, clock),
        trajectories_(static_cast<std::size_t>(arena.robots())),
        landmarks_(std::move(landmarks)),
        stations_(std::move(stations)) {}
  ~Camera() { stop(); }

  camera::CameraFeedReceiver& feed() { return feed_; }
  FeedPump& pump() { return pump_; }
  std::uint16_t port() const { return feed_.port(); }
  void start() {
    pump_.start();
    schedule();
  }
  void stop() {
    stopped_.store(true);  // a capture running now sets no next one
    clock_.cancel(this);
    pump_.stop();
  }
  void collect(MissionResult& result) {
    std::lock_guard lock(mutex_);
    result.trajectories = trajectories_;
    result.frames_captured = camera_->captured();
    result.frames_dropped = camera_->dropped();
    result.feed_statistics = {feed_.statistics()};
  }

 private:
  static camera::SimulatedCameraConfig camera_config(const MissionConfig& config) {
    camera::SimulatedCameraConfig c;
    c.noise = config.noise;
    c.seed = config.seed;
    return c;
  }
  void schedule() {
    if (stopped_.load()) return;
    clock_.call_at(platform::Clock::time_point(camera_->next_capture()), this,
                   [this] { capture(); });
  }
  void capture() {
    const sim::SimTime now = clock_.now().time_since_epoch();
    {
      std::lock_guard lock(mutex_);
      sent_ += broadcaster_.run_until(now);
      pump_.sent(sent_);  // virtual time waits until the feed has these frames
      for (int i = 0; i < arena_.robots(); ++i)
        trajectories_[static_cast<std::size_t>(i)].push_back(arena_.simulator().state(i).position);
    }
    if (config_.on_frame) config_.on_frame(port());
    if (config_.on_snapshot) {
      MissionSnapshot snapshot;
      snapshot.time = sim::seconds(now);
      for (int i = 0; i < arena_.robots(); ++i) {
        snapshot.positions.push_back(arena_.simulator().state(i).position);
        snapshot.headings.push_back(arena_.simulator().state(i).heading);
      }
      snapshot.states = timeline_.states();
      snapshot.fleet = config_.fleet.has_value();
      snapshot.goal_of = timeline_.goal_of();
      snapshot.alive = timeline_.alive();
      snapshot.took_over = timeline_.took_over();
      snapshot.landmarks = landmarks_;
      snapshot.stations = stations_;
      config_.on_snapshot(snapshot);
    }
    schedule();
  }

  const MissionConfig& config_;
  Arena& arena_;
  platform::Clock& clock_;
  const Timeline& timeline_;
  std::unique_ptr<camera::FrameSource> camera_;
  camera::CameraFeedReceiver feed_;
  camera::CameraBroadcaster broadcaster_;
  FeedPump pump_;
  std::mutex mutex_;
  std::atomic<bool> stopped_{false};
  std::size_t sent_ = 0;
  std::vector<std::vector<sim::Vec2>> trajectories_;
  std::vector<sim::Vec2> landmarks_, stations_;
};

// The broker's verdict, awaited with the wall-time limit.
class Verdict {
 public:
  void set(const MissionOutcome& outcome) {
    std::lock_guard lock(mutex_);
    outcome_ = outcome;
    done_ = true;
    cv_.notify_all();
  }
  void cancel() { set({false, "the mission was cancelled", {}}); }
  MissionOutcome wait(std::chrono::milliseconds limit) {
    std::unique_lock lock(mutex_);
    if (!cv_.wait_for(lock, limit, [&] { return done_; }))
      return {false, "the mission did not end within the wall-time limit", {}};
    return outcome_;
  }

 private:
  std::mutex mutex_;
  std::condition_variable cv_;
  bool done_ = false;
  MissionOutcome outcome_;
};

}  // namespace

// The mission from its parts: the clock, the arena, the camera, the platform with the robots'
// container and the broker.
class Mission::Parts {
 public:
  // The thesis' mission: landmarks and stations are the tasks' goals, `motion` makes robot k's
  // motion. The fleet's: the fleet's goals and the robots' starts, and no motion.
  using MotionFactory = std::function<std::unique_ptr<TaskMotion>(int robot)>;
  Parts(MissionConfig config, std::vector<sim::Vec2> landmarks, std::vector<sim::Vec2> stations,
        MotionFactory motion)
      : config_(std::move(config)),
        clock_(platform::make_clock(config_.speed)),
        sim_clock_(*clock_),
        landmarks_(std::move(landmarks)),
        stations_(std::move(stations)),
        motion_(std::move(motion)),
        timeline_(config_, *clock_, config_.robots),
        arena_(config_, config_.starts.empty() ? stations_ : config_.starts, sim_clock_),
        camera_(config_, arena_, *clock_, sim_clock_, timeline_, landmarks_, stations_) {}

  void cancel() { verdict_.cancel(); }

  MissionResult run() {
    const auto wall_start = std::chrono::steady_clock::now();
    MissionResult result;
    result.landmarks = landmarks_;
    result.stations = stations_;
    {
      // Nothing moves virtual time until every part is in place.
      std::optional<platform::ClockHold> starting(std::in_place, *clock_);
      platform::PlatformOptions options;
      options.clock = clock_;
      platform::Platform platform(options);
      platform.add_message_observer(
          [this](const acl::AclMessage& m) { timeline_.add("acl", describe(m)); });
      if (config_.on_platform_start) config_.on_platform_start(platform);
      auto report = [this](const RobotEvent& e) { timeline_.robot_event(e); };
      std::vector<std::shared_ptr<RobotAgent>> robots;
      std::vector<std::shared_ptr<FleetRobotAgent>> fleet_robots;
      if (config_.start_remote_robots) {
        config_.start_remote_robots(remote_endpoints(), report);
      } else if (config_.fleet) {
        fleet_robots = start_fleet_robots(platform, report);
      } else {
        robots = start_robots(platform, report);
      }
      camera_.start();
      auto verdict = [this](const MissionOutcome& o) { verdict_.set(o); };
      if (config_.fleet) {
        start_fleet_broker(platform, verdict);
      } else {
        BrokerConfig bc = config_.broker;
        bc.robots = config_.robots;
        platform.create_agent<BrokerAgent>("broker", bc, verdict);
      }
      starting.reset();

      result.outcome = verdict_.wait(config_.wall_limit);
      clock_->cancel(&kills_);
      result.sim_seconds = sim::seconds(clock_->now().time_since_epoch());
      result.messages = platform.messages_routed();
      for (const auto& robot : robots) result.robot_statistics.push_back(robot->statistics());
      for (const auto& robot : fleet_robots) result.robot_statistics.push_back(robot->statistics());
      camera_.stop();
      if (config_.on_platform_end) config_.on_platform_end(platform);
    }
    camera_.collect(result);
    result.timeline = timeline_.take();
    result.contacts = arena_.simulator().contacts();
    result.success = result.outcome.success && result.contacts.empty();
    {
      std::lock_guard lock(rounds_mutex_);
      result.rounds = rounds_;
    }
    if (config_.fleet) result.goal_of = timeline_.goal_of();
    result.wall_seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
    return result;
  }

 private:
  // Every robot agent in one container: they cost no thread of their own.
  std::vector<std::shared_ptr<RobotAgent>> start_robots(
      platform::Platform& platform, const std::function<void(const RobotEvent&)>& report) {
    platform::SchedulerOptions workers;
    workers.threads = config_.robot_workers;
    auto& container = platform.create_container("robots", workers);
    std::vector<std::shared_ptr<RobotAgent>> robots;
    for (int i = 0; i < config_.robots; ++i) {
      RobotAgentConfig rc = config_.robot;
      rc.robot_index = i;
      rc.seed = robot_seed(config_.seed, i);
      if (static_cast<std::size_t>(i) < config_.led_colors.size())
        rc.led_color = config_.led_colors[static_cast<std::size_t>(i)];
      robots.push_back(container.create_agent<RobotAgent>(
          "robot" + std::to_string(i), rc, motion_(i), arena_.link(i), camera_.feed(), report));
      std::weak_ptr<RobotAgent> robot = robots.back();
      camera_.pump().subscribe([robot] {
        if (auto r = robot.lock()) r->frame_arrived();
      });
    }
    return robots;
  }

  // The fleet's robot agents, all in one container as the thesis' are.
  std::vector<std::shared_ptr<FleetRobotAgent>> start_fleet_robots(
      platform::Platform& platform, const std::function<void(const RobotEvent&)>& report) {
    platform::SchedulerOptions workers;
    workers.threads = config_.robot_workers;
    auto& container = platform.create_container("robots", workers);
    std::vector<std::shared_ptr<FleetRobotAgent>> robots;
    for (int i = 0; i < config_.robots; ++i) {
      FleetRobotConfig rc = config_.fleet->robot;
      rc.robot_index = i;
      rc.robots = config_.robots;
      rc.seed = robot_seed(config_.seed, i);
      if (static_cast<std::size_t>(i) < config_.led_colors.size())
        rc.led_color = config_.led_colors[static_cast<std::size_t>(i)];
      robots.push_back(container.create_agent<FleetRobotAgent>(
          "robot" + std::to_string(i), rc, *config_.fleet->policy, arena_.link(i), camera_.feed(),
          report));
      std::weak_ptr<FleetRobotAgent> robot = robots.back();
      camera_.pump().subscribe([robot] {
        if (auto r = robot.lock()) r->frame_arrived();
      });
    }
    return robots;
  }

  // The fleet's broker, its rounds recorded and shown, and the robots' deaths on the clock.
  void start_fleet_broker(platform::Platform& platform,
                          std::function<void(const MissionOutcome&)> verdict) {
    FleetBrokerConfig bc = config_.fleet->broker;
    bc.robots = config_.robots;
    bc.goals.clear();
    for (std::size_t g = 0; g < config_.fleet->goals.size(); ++g)
      bc.goals.push_back(
          {static_cast<int>(g), config_.fleet->goals[g].x, config_.fleet->goals[g].y});
    bc.on_round = [this, &platform](const AllocationRound& r) {
      if (r.round == 1)
        schedule_kills(platform, platform::Clock::time_point(
                                     std::chrono::duration_cast<platform::Clock::duration>(
                                         std::chrono::duration<double>(r.started_at))));
      std::string text =
          "allocation round " + std::to_string(r.round) + ": " + std::to_string(r.goals.size()) +
          " goal" + (r.goals.size() == 1 ? "" : "s") + ", " + std::to_string(r.proposed.size()) +
          " proposed, " + std::to_string(r.refused.size()) + " refused, " +
          std::to_string(r.silent.size()) + " silent;";
      for (const auto& a : r.awards) {
        text += " " + a.robot + "→goal" + std::to_string(a.goal);
        timeline_.allocated(a.robot, a.goal);
      }
      timeline_.add("round", text);
      std::lock_guard lock(rounds_mutex_);
      rounds_.push_back(r);
    };
    platform.create_agent<FleetBrokerAgent>("broker", bc, std::move(verdict));
  }

  // The kills, timed from the task's start (the first call for proposals): robot agents in
  // other processes take seconds to start and join before it.
  void schedule_kills(platform::Platform& platform, platform::Clock::time_point task_start) {
    for (const auto& kill : config_.fleet->kills) {
      const auto at = task_start + std::chrono::duration_cast<platform::Clock::duration>(
                                       std::chrono::duration<double>(kill.seconds));
      const int k = kill.robot;
      clock_->call_at(at, &kills_, [this, &platform, k] {
        if (config_.kill_remote_robot) {
          config_.kill_remote_robot(k);
        } else {
          platform.kill_agent("robot" + std::to_string(k));
        }
        // Its robot stops where it is (a Sphero's motion timeout does so on the real robot).
        arena_.simulator().stop(k, clock_->now().time_since_epoch());
        timeline_.killed(k);
        timeline_.add("state", "robot" + std::to_string(k) + "  KILLED  (its container stopped)");
      });
    }
  }

  RemoteRobotEndpoints remote_endpoints() {
    RemoteRobotEndpoints endpoints;
    endpoints.camera_port = camera_.port();
    endpoints.speed = config_.speed;
    endpoints.clock_start = static_cast<platform::ScaledClock&>(*clock_).start();
    arena_.serve(endpoints);
    for (int i = 0; i < config_.robots; ++i) endpoints.seeds.push_back(robot_seed(config_.seed, i));
    return endpoints;
  }

  const MissionConfig config_;
  std::shared_ptr<platform::Clock> clock_;
  PlatformSimClock sim_clock_;
  std::vector<sim::Vec2> landmarks_, stations_;
  MotionFactory motion_;
  Timeline timeline_;
  Arena arena_;
  Camera camera_;
  Verdict verdict_;
  const char kills_ = 0;  // the owner of the kills' timers
  std::mutex rounds_mutex_;
  std::vector<AllocationRound> rounds_;
};

Mission::Mission(const policy::TeamPolicy& landmarks, const policy::TeamPolicy& stations,
                 MissionConfig config) {
  check_mission(landmarks, stations, config);
  std::map<std::string, policy::TeamPolicy> policies;
  policies.emplace(kLandmarksTask, landmarks);
  policies.emplace(kStationsTask, stations);
  auto landmark_points = vec2_points(landmarks.features().goals());
  auto station_points = vec2_points(stations.features().goals());
  const bool greedy = config.robot.greedy;
  parts_ = std::make_unique<Parts>(
      std::move(config), std::move(landmark_points), std::move(station_points),
      [policies, greedy](int robot) { return team_motion(policies, robot, greedy); });
}

Mission::Mission(MissionConfig config) {
  core::require(!(config.fleet && config.shared), "mission: both a fleet task and shared tasks",
                "give one of MissionConfig::fleet and MissionConfig::shared");
  if (config.shared) {
    check_shared_mission(config);
    auto landmarks = vec2_points(config.shared->landmarks);
    auto stations = vec2_points(config.shared->stations);
    auto shared = *config.shared;
    parts_ = std::make_unique<Parts>(
        std::move(config), std::move(landmarks), std::move(stations),
        [shared = std::move(shared)](int robot) { return shared_motion(shared, robot); });
    return;
  }
  check_fleet_mission(config);
  auto goals = config.fleet->goals;
  auto starts = config.starts;
  parts_ = std::make_unique<Parts>(std::move(config), std::move(goals), std::move(starts),
                                   Parts::MotionFactory{});
}

Mission::~Mission() = default;

MissionResult Mission::run() {
  if (ran_.exchange(true))
    throw core::Error("mission: run() was called twice", "make a new Mission");
  return parts_->run();
}

void Mission::cancel() { parts_->cancel(); }

MissionResult run_mission(const policy::TeamPolicy& landmarks, const policy::TeamPolicy& stations,
                          const MissionConfig& config) {
  return Mission(landmarks, stations, config).run();
}

}  // namespace coral::robots::agents
