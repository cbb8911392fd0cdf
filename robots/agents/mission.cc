#include "robots/agents/mission.h"

#include <atomic>
#include <condition_variable>
#include <cstdlib>
#include <future>
#include <memory>
#include <mutex>
#include <thread>

#include "core/error.h"
#include "platform/platform.h"
#include "robots/agents/lockstep_clock.h"
#include "robots/agents/mission_content.h"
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

std::vector<sim::Vec2> goal_points(const policy::TeamPolicy& team) {
  std::vector<sim::Vec2> out;
  for (const auto& g : team.features().goals()) out.push_back({g.x, g.y});
  return out;
}

}  // namespace

MissionResult run_mission(const policy::TeamPolicy& landmarks, const policy::TeamPolicy& stations,
                          const MissionConfig& config) {
  const int n = config.robots;
  if (n < 1 || n > kMaxMissionRobots)
    throw core::Error("mission: robots must be 1.." + std::to_string(kMaxMissionRobots) + ", not " +
                      std::to_string(n));
  if (landmarks.num_agents() != n || stations.num_agents() != n) {
    throw core::Error("mission: the policies drive " + std::to_string(landmarks.num_agents()) +
                      " and " + std::to_string(stations.num_agents()) +
                      " robots, the mission has " + std::to_string(n));
  }
  if (config.speed < 0) throw core::Error("mission: speed must be > 0 (or 0 for virtual time)");
  const bool remote = static_cast<bool>(config.start_remote_robots);
  if (remote && config.speed == 0)
    throw core::Error(
        "mission: robot agents in other processes need real time (speed > 0), not virtual time");
  MissionResult result;
  result.landmarks = goal_points(landmarks);
  result.stations = goal_points(stations);
  const auto wall_start = std::chrono::steady_clock::now();

  // Time, robots, camera.
  std::unique_ptr<sim::Clock> clock;
  LockstepClock* lockstep = nullptr;
  if (config.speed == 0) {
    auto l = std::make_unique<LockstepClock>();
    lockstep = l.get();
    clock = std::move(l);
  } else {
    clock = std::make_unique<sim::ScaledSteadyClock>(config.speed);
  }
  std::vector<sim::Vec2> starts = config.starts.empty() ? result.stations : config.starts;
  if (static_cast<int>(starts.size()) != n)
    throw core::Error("mission: " + std::to_string(starts.size()) + " starts for " +
                      std::to_string(n) + " robots");
  sim::RobotSimulator simulator({}, starts);
  camera::SimulatedCameraConfig camera_config;
  camera_config.noise = config.noise;
  camera_config.seed = config.seed;
  camera::SimulatedCamera camera(simulator, camera_config);

  std::vector<std::unique_ptr<camera::CameraFeedReceiver>> feeds;
  camera::FeedReceiverConfig feed_config;
  feed_config.port = 0;
  for (int i = 0; i < (remote ? 1 : n); ++i) {  // remote: one receiver holds the port
    feeds.push_back(std::make_unique<camera::CameraFeedReceiver>(*clock, feed_config));
    feed_config.port = feeds.front()->port();  // every robot agent listens on the same port
  }
  const std::uint16_t port = feeds.front()->port();
  camera::CameraBroadcaster broadcaster(camera, camera::kLocalBroadcast, port);

  std::vector<std::unique_ptr<sphero::SimulatedSpheroLink>> links;
  sphero::SimulatedLinkConfig link_config;
  link_config.link.command_interval = config.robot.roll_time;  // roll for 50 ms, then stop
  for (int i = 0; i < n; ++i)
    links.push_back(
        std::make_unique<sphero::SimulatedSpheroLink>(simulator, i, *clock, link_config));
  // Remote robot agents reach their links over UDP.
  RemoteRobotEndpoints endpoints;
  std::vector<std::unique_ptr<sphero::UdpRobotServer>> servers;
  if (remote) {
    endpoints.camera_port = port;
    endpoints.speed = config.speed;
    endpoints.clock_start = static_cast<sim::ScaledSteadyClock&>(*clock).start();
    for (int i = 0; i < n; ++i) {
      const std::uint16_t reply_port =
          camera::free_udp_port();  // the robot agent's link listens there
      servers.push_back(std::make_unique<sphero::UdpRobotServer>(
          *links[static_cast<std::size_t>(i)], 0, "127.0.0.1", reply_port));
      endpoints.command_ports.push_back(servers.back()->command_port());
      endpoints.reply_ports.push_back(reply_port);
      endpoints.seeds.push_back(config.seed * 1000003ULL + static_cast<std::uint64_t>(i) + 1);
    }
  }

  // Timeline.
  std::mutex timeline_mutex;
  auto add_entry = [&](std::string kind, std::string text) {
    TimelineEntry e{sim::seconds(clock->now()), std::move(kind), std::move(text)};
    std::lock_guard lock(timeline_mutex);
    if (config.on_entry) config.on_entry(e);
    result.timeline.push_back(std::move(e));
  };

  // Each robot agent's latest state, for snapshots.
  std::mutex states_mutex;
  std::vector<std::string> states(static_cast<std::size_t>(n), "IDLE");

  // The mission's end.
  std::mutex done_mutex;
  std::condition_variable done_cv;
  bool done = false;

  // Camera thread: capture, broadcast, record the true positions.
  std::atomic<bool> stop{false};
  result.trajectories.assign(static_cast<std::size_t>(n), {});
  std::promise<void> following;
  std::thread camera_thread([&] {
    std::size_t sent = 0;
    if (lockstep) lockstep->follow();
    following.set_value();
    while (!stop.load()) {
      clock->sleep_until(camera.next_capture());
      if (stop.load()) break;
      sent += broadcaster.run_until(clock->now());
      if (lockstep) {
        // Virtual time must not run ahead of the datagrams: wait (real time, bounded) until every
        // robot agent's receiver has taken the frames sent so far.
        const auto give_up = std::chrono::steady_clock::now() + std::chrono::milliseconds(1000);
        for (const auto& feed : feeds) {
          while (std::chrono::steady_clock::now() < give_up) {
            const auto st = feed->statistics();
            if (st.accepted + st.out_of_order + st.stale >= sent) break;
            std::this_thread::yield();
          }
        }
      }
      for (int i = 0; i < n; ++i)
        result.trajectories[static_cast<std::size_t>(i)].push_back(simulator.state(i).position);
      if (config.on_frame) config.on_frame(port);
      if (config.on_snapshot) {
        MissionSnapshot snapshot;
        snapshot.time = sim::seconds(clock->now());
        for (int i = 0; i < n; ++i) {
          snapshot.positions.push_back(simulator.state(i).position);
          snapshot.headings.push_back(simulator.state(i).heading);
        }
        {
          std::lock_guard lock(states_mutex);
          snapshot.states = states;
        }
        snapshot.landmarks = result.landmarks;
        snapshot.stations = result.stations;
        config.on_snapshot(snapshot);
      }
    }
    if (lockstep) lockstep->unfollow();
  });

  // However the mission ends (a hook may throw: a broker that is not there), the camera stops.
  struct CameraStop {
    std::atomic<bool>& stop;
    LockstepClock* lockstep;
    std::thread& thread;
    ~CameraStop() {
      stop.store(true);
      if (lockstep) lockstep->shutdown();
      if (thread.joinable()) thread.join();
    }
  } camera_stop{stop, lockstep, camera_thread};
  following.get_future().wait();  // virtual time must not move before the camera follows it
  std::vector<std::shared_ptr<RobotAgent>> robots;
  {
    platform::Platform platform;
    platform.add_message_observer([&](const acl::AclMessage& m) { add_entry("acl", describe(m)); });
    if (config.on_platform_start) config.on_platform_start(platform);
    auto observer = [&](const RobotEvent& e) {
      add_entry("state", e.agent + "  " + to_string(e.state) +
                             (e.detail.empty() ? "" : "  (" + e.detail + ")"));
      if (e.agent.rfind("robot", 0) == 0) {
        const int index = std::atoi(e.agent.c_str() + 5);
        std::lock_guard lock(states_mutex);
        if (index >= 0 && index < n) states[static_cast<std::size_t>(index)] = to_string(e.state);
      }
    };
    std::map<std::string, policy::TeamPolicy> policies;
    policies.emplace(kLandmarksTask, landmarks);
    policies.emplace(kStationsTask, stations);
    if (remote) config.start_remote_robots(endpoints, observer);
    for (int i = 0; i < (remote ? 0 : n); ++i) {
      platform::SchedulerOptions one_worker;
      one_worker.threads = 1;
      auto& container =
          platform.create_container("robot" + std::to_string(i) + "-container", one_worker);
      RobotAgentConfig rc = config.robot;
      rc.robot_index = i;
      rc.seed = config.seed * 1000003ULL + static_cast<std::uint64_t>(i) + 1;
      robots.push_back(container.create_agent<RobotAgent>(
          "robot" + std::to_string(i), rc, policies, *links[static_cast<std::size_t>(i)],
          *feeds[static_cast<std::size_t>(i)], *clock, lockstep, observer));
    }
    BrokerConfig bc = config.broker;
    bc.robots = n;
    platform.create_agent<BrokerAgent>("broker", bc, [&](const MissionOutcome& outcome) {
      std::lock_guard lock(done_mutex);
      result.outcome = outcome;
      done = true;
      done_cv.notify_all();
    });

    std::unique_lock lock(done_mutex);
    if (!done_cv.wait_for(lock, config.wall_limit, [&] { return done; })) {
      result.outcome = {false, "the mission did not end within the wall-time limit", {}};
    }
    lock.unlock();
    result.sim_seconds = sim::seconds(clock->now());
    result.messages = platform.messages_routed();
    for (std::size_t i = 0; i < robots.size(); ++i)
      result.robot_statistics.push_back(robots[i]->statistics());
    for (const auto& feed : feeds) result.feed_statistics.push_back(feed->statistics());
    stop.store(true);
    if (lockstep) lockstep->shutdown();  // release every sleeper before the agents go
    camera_thread.join();
    if (config.on_platform_end) config.on_platform_end(platform);
  }
  result.contacts = simulator.contacts();
  result.frames_captured = camera.captured();
  result.frames_dropped = camera.dropped();
  result.success = result.outcome.success && result.contacts.empty();
  result.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return result;
}

}  // namespace coral::robots::agents
