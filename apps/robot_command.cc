// coral robot: one robot agent (SPEC §6.1) in a container of its own, joined to a platform over
// MQTT: what runs on each robot's computer in the thesis (a Raspberry Pi per Sphero). It drives its
// Sphero through a link, reads the camera feed over UDP, and takes its orders from the broker
// agent in the main container:
//   coral robot --mqtt URL --robot K --policy-landmarks F --policy-stations F --sphero-udp
//   HOST:PORT
// or the same agent driving with the fleet's goal-assigned policy behind the shield (issue 34;
// robot K to its landmark of the N-robot arena and back to station K):
//   coral robot --mqtt URL --robot K --robots N --policy-shared F --sphero-udp HOST:PORT
// or, one of the fleet's robots (issue 16; fleet_robot_agent.h), answering the broker's Contract
// Net and driving with the goal-assigned policy:
//   coral robot --mqtt URL --robot K --robots N --policy-fleet F --sphero-udp HOST:PORT
// `coral demo --mqtt` starts one per robot, with the Sphero link carried over UDP to its simulator.
// Or the thesis' robot agent on a platform of its own with an ACC, registered in a JADE platform's
// directory and answering the thesis' JADE broker (issue 29; --simulated: a simulated robot and
// camera of its own, robot K of the thesis' arena):
//   coral robot --jade-df df@PLATFORM,http://HOST:PORT/acc --name NAME --http HOST:PORT
//   [--simulated] [--robot K]
// Speaks apps/robot_protocol.h on stdout: "ready" once joined, "state" on each change of its
// agent, and its counters ("stats") when it leaves: when stdin closes or on "quit"; with --service
// (a systemd unit: stdin is /dev/null) when it gets SIGTERM or SIGINT instead.

#include <pthread.h>

#include <csignal>
#include <cstdio>
#include <future>
#include <iostream>
#include <mutex>
#include <string>
#include <vector>

#include "apps/command.h"
#include "apps/endpoint_options.h"
#include "apps/fleet_task.h"
#include "apps/mqtt_link.h"
#include "apps/output.h"
#include "apps/permissions_option.h"
#include "apps/robot_protocol.h"
#include "apps/tls_option.h"
#include "core/error.h"
#include "platform/platform.h"
#include "platform/protocols/contract_net.h"
#include "platform/protocols/request_initiator.h"
#include "platform/remote_df.h"
#include "policy/fleet_policy.h"
#include "policy/team_policy_file.h"
#include "robots/agents/feed_pump.h"
#include "robots/agents/fleet_robot_agent.h"
#include "robots/agents/mission_content.h"
#include "robots/agents/platform_time.h"
#include "robots/agents/robot_agent.h"
#include "robots/agents/simulated_robot.h"
#include "robots/camera/feed_receiver.h"
#include "robots/sphero/udp_link.h"
#include "robots/vision/led_color.h"
#include "transport/http_mtp/http_mtp.h"
#include "transport/mqtt/mqtt_container.h"

namespace coral::apps {
namespace {

struct RobotArgs {
  BrokerArgs broker;
  std::string platform = "coral", policy_landmarks, policy_stations, policy_fleet, policy_shared,
              sphero_udp, camera_key, led_color, jade_df, name, http, permissions;
  bool simulated = false, contract_net = false;
  TlsArgs tls;
  int robot = 0, robots = 0;
  bool service = false;
  int reply_port = 0;
  int camera_port = robots::camera::kDefaultCameraPort;
  double speed = 1.0;
  long long clock_start_ns = -1;
  std::uint64_t seed = 1;
};

using Policies = std::map<std::string, policy::TeamPolicy>;

/// The two task policies; both drive the same team (the stations one is checked against the
/// landmarks one), and robot --robot is one of it.
Policies read_policies(const RobotArgs& a) {
  if (a.policy_landmarks.empty() || a.policy_stations.empty())
    throw CLI::ValidationError("--policy-landmarks",
                               "give --policy-landmarks and --policy-stations (the thesis' task) "
                               "or --policy-fleet with --robots (the fleet's)");
  auto landmarks = policy::read_team_policy_file(a.policy_landmarks, std::nullopt);
  const int team = landmarks.num_agents();
  Policies policies;
  policies.emplace(robots::agents::kStationsTask,
                   policy::read_team_policy_file(a.policy_stations, team));
  policies.emplace(robots::agents::kLandmarksTask, std::move(landmarks));
  if (a.robot >= team)
    throw CLI::ValidationError("--robot", "the policies drive " + std::to_string(team) +
                                              " robots; there is no robot " +
                                              std::to_string(a.robot));
  return policies;
}

/// What the robot agent drives and reads: the platform's clock (the robot's time, which the link
/// and the feed read too), its Sphero link (over UDP), its camera feed and the feed's reader that
/// hands it the frames as events. Declared before the platform, so that they outlive the agent;
/// the clock is made first (the platform runs on it), the rest with the agent by
/// start_agent.
struct RobotParts {
  std::shared_ptr<platform::ScaledClock> platform_clock;
  std::unique_ptr<robots::agents::PlatformSimClock> clock;
  std::unique_ptr<robots::sphero::UdpSpheroLink> link;
  std::unique_ptr<robots::camera::CameraFeedReceiver> feed;
  std::unique_ptr<robots::agents::FeedPump> pump;
};

/// The robot's time: `--speed` times real time from `--clock-start` (the demo's), or from now.
void make_clock(const RobotArgs& a, RobotParts& parts) {
  const auto start =
      a.clock_start_ns >= 0
          ? std::chrono::steady_clock::time_point(std::chrono::nanoseconds(a.clock_start_ns))
          : std::chrono::steady_clock::now();
  parts.platform_clock = std::make_shared<platform::ScaledClock>(a.speed, start);
  parts.clock = std::make_unique<robots::agents::PlatformSimClock>(*parts.platform_clock);
}

/// The options of a robot process's platform: named --platform, on the robot's clock, one worker
/// without an idle spin (one robot agent: its timed steps need no second worker).
platform::PlatformOptions robot_platform_options(const RobotArgs& a, const RobotParts& parts) {
  platform::PlatformOptions po;
  po.name = a.platform;
  po.scheduler.threads = 1;
  po.scheduler.spin = std::chrono::microseconds(0);
  po.clock = parts.platform_clock;
  return po;
}

/// Declared after the platform: however the process ends, the feed's reader stops before the
/// platform (and its agent) go.
struct PumpStop {
  RobotParts& parts;
  ~PumpStop() {
    if (parts.pump) parts.pump->stop();
  }
};

/// The robot's LED colour of --led-color, if given.
std::optional<std::array<std::uint8_t, 3>> led_color(const RobotArgs& a) {
  if (a.led_color.empty()) return std::nullopt;
  try {
    const auto c = robots::vision::parse_led_color(a.led_color);
    return std::array<std::uint8_t, 3>{c.red, c.green, c.blue};
  } catch (const core::Error& e) {
    throw CLI::ValidationError("--led-color", e.what());
  }
}

/// The robot agent's link and feed (into `parts`), the agent `make(link, feed)` builds, and the
/// feed's reader that hands it the frames as events.
template <class A>
std::shared_ptr<A> start_agent(
    const RobotArgs& a, RobotParts& parts,
    const std::function<std::shared_ptr<A>(robots::sphero::SpheroLink&,
                                           robots::camera::CameraFeedReceiver&)>& make) {
  const auto sphero = core::parse_host_port(a.sphero_udp, 1);  // checked by --sphero-udp
  robots::sphero::LinkConfig link_config;
  link_config.command_interval = robots::agents::RobotAgentConfig{}.roll_time;  // as the mission
  parts.link = std::make_unique<robots::sphero::UdpSpheroLink>(
      sphero.host, static_cast<std::uint16_t>(sphero.port),
      static_cast<std::uint16_t>(a.reply_port), *parts.clock, link_config);
  robots::camera::FeedReceiverConfig feed_config;
  feed_config.port = static_cast<std::uint16_t>(a.camera_port);
  if (!a.camera_key.empty()) feed_config.key = robots::camera::CameraKey::load(a.camera_key);
  parts.feed = std::make_unique<robots::camera::CameraFeedReceiver>(*parts.clock, feed_config);
  auto agent = make(*parts.link, *parts.feed);
  parts.pump = std::make_unique<robots::agents::FeedPump>(*parts.feed, *parts.platform_clock);
  parts.pump->subscribe([robot = std::weak_ptr(agent)] {
    if (auto r = robot.lock()) r->frame_arrived();
  });
  parts.pump->start();
  return agent;
}

/// The policy options that go together (exit status 2): one of the thesis' two files, the
/// fleet's policy or the shared one, the last two with --robots.
void check_policy_options(const RobotArgs& a) {
  const bool team = !a.policy_landmarks.empty() || !a.policy_stations.empty();
  const int given =
      (team ? 1 : 0) + (a.policy_fleet.empty() ? 0 : 1) + (a.policy_shared.empty() ? 0 : 1);
  if (given > 1)
    throw CLI::ValidationError("--policy-fleet",
                               "give one of the thesis' two policies, --policy-fleet or "
                               "--policy-shared");
  const char* option = a.policy_fleet.empty() ? "--policy-shared" : "--policy-fleet";
  if ((!a.policy_fleet.empty() || !a.policy_shared.empty()) && a.robots < 1)
    throw CLI::ValidationError("--robots",
                               std::string(option) + " needs --robots, the team's size");
  if ((!a.policy_fleet.empty() || !a.policy_shared.empty()) && a.robot >= a.robots)
    throw CLI::ValidationError("--robot", "robot " + std::to_string(a.robot) +
                                              " is not one of the team's " +
                                              std::to_string(a.robots));
}

/// The agent's "state" lines, held back until "ready" is out: the protocol's first line is
/// "ready", however soon the agent's first step runs.
class ProtocolLines {
 public:
  void state(const std::string& line) {
    std::lock_guard lock(mutex_);
    if (ready_)
      print_line(line);
    else
      held_.push_back(line);
  }
  void ready(const std::string& line) {
    std::lock_guard lock(mutex_);
    print_line(line);
    for (const auto& held : held_) print_line(held);
    held_.clear();
    ready_ = true;
  }

 private:
  std::mutex mutex_;
  bool ready_ = false;
  std::vector<std::string> held_;
};

/// With --service: SIGTERM and SIGINT blocked in this thread and every thread started after it,
/// so that wait_for_stop() takes them.
void block_stop_signals(sigset_t& signals) {
  sigemptyset(&signals);
  sigaddset(&signals, SIGTERM);
  sigaddset(&signals, SIGINT);
  pthread_sigmask(SIG_BLOCK, &signals, nullptr);
}

/// Returns when it is time to leave: stdin closed or "quit" (the demo's robot processes), or with
/// --service SIGTERM or SIGINT (systemd's stop).
void wait_for_stop(const RobotArgs& a, const sigset_t& signals) {
  if (a.service) {
    int signal = 0;
    sigwait(&signals, &signal);
    return;
  }
  std::string line;
  while (std::getline(std::cin, line) && line != "quit") {
  }
}

void run_jade_robot(const RobotArgs& a, const sigset_t& stop_signals);

/// Which of the two ways to run the options ask for, and what each needs (exit status 2).
void check_mode_options(const RobotArgs& a) {
  if (a.jade_df.empty()) {
    if (!a.permissions.empty())
      throw CLI::ValidationError("--permissions",
                                 "--permissions guards the ACC of --jade-df's platform: give "
                                 "--jade-df (over --mqtt the platform's containers are trusted)");
    if (a.tls.given())
      throw CLI::ValidationError("--tls-cert",
                                 "the --tls-* options are the ACC's of --jade-df's platform: give "
                                 "--jade-df (over --mqtt, give the broker's TLS options)");
    if (a.contract_net)
      throw CLI::ValidationError("--contract-net",
                                 "--contract-net goes with --jade-df (over --mqtt, --policy-fleet "
                                 "makes a fleet robot)");
    if (a.broker.url.empty())
      throw CLI::ValidationError("--mqtt",
                                 "give --mqtt (join a coral platform) or --jade-df (register in "
                                 "a JADE platform's directory)");
    if (a.sphero_udp.empty())
      throw CLI::ValidationError("--sphero-udp", "give --sphero-udp, the robot's Sphero link");
    return;
  }
  if (!a.broker.url.empty())
    throw CLI::ValidationError("--jade-df", "give --mqtt or --jade-df, not both");
  if (a.http.empty())
    throw CLI::ValidationError("--http",
                               "--jade-df needs --http HOST:PORT, this platform's ACC: the address "
                               "the remote platform reaches the agent at");
  if (!a.policy_fleet.empty() && !a.contract_net)
    throw CLI::ValidationError("--policy-fleet",
                               "--jade-df runs the thesis' robot agent (requests): give "
                               "--contract-net for the fleet's (calls for proposals)");
  if (a.contract_net && !a.simulated && (a.robots < 1 || a.robot >= a.robots))
    throw CLI::ValidationError("--robots",
                               "--contract-net with --sphero-udp needs --robots, the fleet's size "
                               "(the camera ids the robot avoids), and --robot one of them");
  if (a.contract_net && (!a.policy_shared.empty() || !a.policy_landmarks.empty()))
    throw CLI::ValidationError("--contract-net",
                               "the fleet's robot drives with --policy-fleet (or the built-in "
                               "goal-assigned policy), not the thesis' policies");
  if (a.simulated && !a.sphero_udp.empty())
    throw CLI::ValidationError("--simulated", "--simulated is a robot of its own: no --sphero-udp");
  if (!a.simulated && a.sphero_udp.empty())
    throw CLI::ValidationError("--sphero-udp",
                               "give --sphero-udp (the robot's Sphero link) or --simulated");
}

/// --simulated: robot K of the thesis' arena (for --robots robots, or the smallest with robot K)
/// in a world of its own (camera id 0), its landmark
/// the one the thesis' allocation gives it, driving with the goal-assigned policy (--policy-shared
/// or the built-in one) behind the shield.
robots::agents::SharedTasks own_world_tasks(const RobotArgs& a) {
  const int team = a.robots > 0 ? a.robots : std::max(2, a.robot + 1);
  auto arena = thesis_shared_tasks(a.policy_shared, team);
  const auto landmark_of = robots::agents::thesis_landmark_of(arena.stations, arena.landmarks);
  const auto k = static_cast<std::size_t>(a.robot);
  robots::agents::SharedTasks own = arena;
  own.landmarks = {arena.landmarks[static_cast<std::size_t>(landmark_of[k])]};
  own.stations = {arena.stations[k]};
  return own;
}

/// What a robot agent drives with: the thesis' two team policies, the shared policy's tasks
/// (--policy-shared, or --simulated's own world) or, for a fleet robot, the fleet's policy.
struct RobotDrive {
  Policies policies;
  std::optional<robots::agents::SharedTasks> tasks;
  std::shared_ptr<const policy::FleetPolicy> fleet_policy;  ///< set: a fleet robot
};

/// What the options say the robot drives with: the fleet's policy (--policy-fleet, or the
/// built-in one with --contract-net), --simulated's own world (with --jade-df; its station is
/// also where a simulated fleet robot starts), the shared policy's tasks (--policy-shared) or
/// the thesis' two team policies.
RobotDrive robot_drive(const RobotArgs& a) {
  RobotDrive drive;
  const bool fleet = a.contract_net || !a.policy_fleet.empty();
  if (fleet) drive.fleet_policy = load_fleet_policy(a.policy_fleet);
  if (a.simulated && !a.jade_df.empty()) {
    drive.tasks = own_world_tasks(a);  // where it starts (and, not a fleet robot, where it goes)
  } else if (!fleet && !a.policy_shared.empty()) {
    drive.tasks = thesis_shared_tasks(a.policy_shared, a.robots);
  } else if (!fleet) {
    drive.policies = read_policies(a);
  }
  return drive;
}

/// The agent a robot process runs and its counters.
struct StartedRobot {
  std::shared_ptr<platform::Agent> agent;
  std::function<robots::agents::RobotStatistics()> statistics;
};

/// Starts on `platform` the fleet's robot agent (drive.fleet_policy set; `fleet_size` camera ids
/// to avoid) or the thesis' (thesis_jobs: any request is a job, as the thesis' JADE robots take
/// them), driving robot `local.robot` through `local`'s link and feed; its state lines go to
/// `lines`.
StartedRobot start_robot_agent(const RobotArgs& local, int fleet_size, bool thesis_jobs,
                               RobotParts& parts, platform::Platform& platform,
                               const RobotDrive& drive, ProtocolLines& lines,
                               const std::string& name) {
  auto observer = [&lines](const robots::agents::RobotEvent& e) {
    lines.state(robot_protocol::to_json_line(robot_protocol::State{
        e.agent, e.state, std::chrono::duration_cast<std::chrono::nanoseconds>(e.time), e.detail}));
  };
  using robots::camera::CameraFeedReceiver;
  using robots::sphero::SpheroLink;
  StartedRobot started;
  if (drive.fleet_policy) {
    robots::agents::FleetRobotConfig rc;
    rc.robot_index = local.robot;
    rc.robots = fleet_size;
    rc.seed = local.seed;
    rc.led_color = led_color(local);
    auto fleet = start_agent<robots::agents::FleetRobotAgent>(
        local, parts, [&](SpheroLink& link, CameraFeedReceiver& feed) {
          return platform.create_agent<robots::agents::FleetRobotAgent>(
              name, rc, *drive.fleet_policy, link, feed, observer);
        });
    started.statistics = [fleet] { return fleet->statistics(); };
    started.agent = fleet;
  } else {
    robots::agents::RobotAgentConfig rc;
    rc.robot_index = local.robot;
    rc.seed = local.seed;
    rc.led_color = led_color(local);
    rc.thesis_jobs = thesis_jobs;
    auto thesis = start_agent<robots::agents::RobotAgent>(
        local, parts, [&](SpheroLink& link, CameraFeedReceiver& feed) {
          auto motion = drive.tasks
                            ? robots::agents::shared_motion(*drive.tasks, local.robot)
                            : robots::agents::team_motion(drive.policies, local.robot, rc.greedy);
          return platform.create_agent<robots::agents::RobotAgent>(name, rc, std::move(motion),
                                                                   link, feed, observer);
        });
    started.statistics = [thesis] { return thesis->statistics(); };
    started.agent = thesis;
  }
  return started;
}

void run_robot(const RobotArgs& a) {
  check_mode_options(a);
  if (a.jade_df.empty() || (!a.simulated && !a.contract_net)) check_policy_options(a);
  sigset_t stop_signals;
  if (a.service) block_stop_signals(stop_signals);  // before any thread starts
  if (!a.jade_df.empty()) return run_jade_robot(a, stop_signals);
  const RobotDrive drive = robot_drive(a);  // before the platform: outlives the agent
  const std::string name = "robot" + std::to_string(a.robot);
  ProtocolLines lines;  // before the platform: outlives the agent
  RobotParts parts;     // before the platform: outlives the agent
  make_clock(a, parts);
  auto po = robot_platform_options(a, parts);
  po.management_agents = false;
  platform::Platform platform(po);
  const PumpStop pump_stop{parts};
  const auto mqtt = make_link(platform, peripheral_link_options(a.broker, name), "--mqtt");
  platform.add_transport(mqtt);
  mqtt->start();  // the main container first knows the container, then the agent (its status)
  const StartedRobot started =
      start_robot_agent(a, a.robots, false, parts, platform, drive, lines, name);
  lines.ready(robot_protocol::to_json_line(robot_protocol::Ready{a.robot, name}));
  wait_for_stop(a, stop_signals);
  parts.pump->stop();
  const auto stats = started.statistics();
  print_line(robot_protocol::to_json_line(robot_protocol::Stats{
      stats.actions, stats.stale_stops, stats.collisions, parts.feed->statistics().malformed(),
      parts.feed->statistics().inauthentic()}));
  mqtt->stop();
}

/// The remote DF's registration of the agent `name` as a robot speaking `protocol` (named as the
/// agent, as the thesis' BasicAgent.registerwithDF does); its lines go to stderr, `finished` is set
/// when it ends.
std::unique_ptr<platform::RemoteDfRegistration> jade_registration(const acl::AgentId& df,
                                                                  const std::string& name,
                                                                  int robot,
                                                                  const std::string& protocol,
                                                                  std::promise<void>& finished) {
  platform::RemoteDfOptions options;
  options.df = df;
  options.description = robots::agents::robot_service_description(name, robot, protocol);
  return std::make_unique<platform::RemoteDfRegistration>(
      options, [name](const std::string& line) { print_error_line(name + ": " + line); },
      [&finished] { finished.set_value(); });
}

/// --jade-df: the thesis' robot agent (thesis_jobs) on a platform of its own whose ACC is at
/// --http, kept registered in the remote DF until it leaves, when it deregisters.
void run_jade_robot(const RobotArgs& a, const sigset_t& stop_signals) {
  const auto df = transport::http_mtp::parse_agent_address(a.jade_df);
  auto acc = transport::http_mtp::parse_endpoint(a.http);
  const std::string name = a.name.empty() ? "robot" + std::to_string(a.robot) : a.name;
  transport::http_mtp::HttpMtpOptions mtp_options;
  mtp_options.permissions = read_permissions(a.permissions);
  apply_tls(a.tls, mtp_options);
  acc.tls = mtp_options.server.tls != nullptr;
  const auto& permissions = mtp_options.permissions;
  const RobotDrive drive = robot_drive(a);  // before the platform: outlives the agent
  ProtocolLines lines;                      // before the platform: outlives the agent
  RobotParts parts;                         // before the platform: outlives the agent
  make_clock(a, parts);
  std::promise<void> finished;  // the registration ended; before the platform: outlives the agent
  RobotArgs local = a;          // with --simulated, the own robot's ports
  std::unique_ptr<robots::agents::SimulatedRobot> simulated;
  if (a.simulated) {
    const auto& start = drive.tasks->stations[0];
    simulated = std::make_unique<robots::agents::SimulatedRobot>(
        robots::sim::Vec2{start.x, start.y}, *parts.platform_clock, *parts.clock,
        robots::agents::RobotAgentConfig{}.roll_time);
    local.sphero_udp = "127.0.0.1:" + std::to_string(simulated->sphero_port());
    local.reply_port = simulated->reply_port();
    local.camera_port = simulated->camera_port();
    local.robot = 0;  // its world's only robot
  }
  auto po = robot_platform_options(a, parts);
  po.addresses = {acc.url()};
  platform::Platform platform(po);
  const PumpStop pump_stop{parts};
  transport::http_mtp::HttpMtp http(platform, acc, mtp_options);
  http.start();
  platform.add_transport(http.transport());
  const StartedRobot started = start_robot_agent(local, a.simulated ? 1 : a.robots, true, parts,
                                                 platform, drive, lines, name);
  const auto& agent = started.agent;
  if (simulated) simulated->start();
  platform::RemoteDfRegistration* registration = nullptr;
  std::promise<void> added;
  agent->post([&] {
    registration =
        static_cast<platform::RemoteDfRegistration*>(agent->add_behaviour(jade_registration(
            df, name, a.robot, a.contract_net ? platform::kFipaContractNet : platform::kFipaRequest,
            finished)));
    added.set_value();
  });
  added.get_future().wait();
  print_error_line(name + ": ACC at " + acc.url() + ", registering with " + df.name + " at " +
                   df.addresses.at(0));
  lines.ready(robot_protocol::to_json_line(robot_protocol::Ready{a.robot, name}));
  wait_for_stop(a, stop_signals);
  agent->post([registration] { registration->deregister(); });
  finished.get_future().wait_for(std::chrono::seconds(10));
  parts.pump->stop();
  if (simulated) simulated->stop();
  const auto stats = started.statistics();
  if (permissions)
    print_error_line(name + ": permitted " + std::to_string(permissions->permitted()) +
                     " messages, refused " + std::to_string(permissions->refused()));
  print_line(robot_protocol::to_json_line(robot_protocol::Stats{
      stats.actions, stats.stale_stops, stats.collisions, parts.feed->statistics().malformed(),
      parts.feed->statistics().inauthentic()}));
}

void setup_robot(CLI::App& root) {
  auto a = std::make_shared<RobotArgs>();
  CLI::App* robot = root.add_subcommand(
      "robot", "one robot agent in its own container, joined to a platform over MQTT");
  robot->add_option("--mqtt", a->broker.url, "MQTT v5 broker URL of the platform")
      ->check(broker_url_check());
  robot->add_option("--platform", a->platform, "the platform to join (default coral)");
  robot
      ->add_option("--robot", a->robot,
                   "robot index K: agent robotK, container robotK, index in the policies "
                   "(default 0)")
      ->check(CLI::Range(0, 63));
  robot->add_option("--policy-landmarks", a->policy_landmarks, "the landmarks team policy")
      ->check(CLI::ExistingFile);
  robot->add_option("--policy-stations", a->policy_stations, "the stations team policy")
      ->check(CLI::ExistingFile);
  robot
      ->add_option("--policy-fleet", a->policy_fleet,
                   "instead of the thesis' two: one of the fleet's robots, driving with this "
                   "goal-assigned policy (coral arena train --task assigned)")
      ->check(CLI::ExistingFile);
  robot
      ->add_option("--policy-shared", a->policy_shared,
                   "the thesis' robot agent driving with this goal-assigned policy behind the "
                   "shield instead of the two team policies: to its landmark of the --robots "
                   "arena, and back to its station")
      ->check(CLI::ExistingFile);
  robot
      ->add_option(
          "--robots", a->robots,
          "with --policy-fleet or --policy-shared: the team's size (camera ids); with --simulated: "
          "the arena robot K of which starts at its station")
      ->check(CLI::Range(1, 64));
  robot
      ->add_option("--sphero-udp", a->sphero_udp,
                   "HOST:PORT of the Sphero link carried over UDP (a simulated robot)")
      ->check(host_port_check(1));
  robot
      ->add_option("--reply-port", a->reply_port,
                   "UDP port for the robot's answers (default: any free port)")
      ->check(CLI::Range(0, 65535));
  robot->add_option("--camera-port", a->camera_port, "UDP port of the camera feed (default 55000)")
      ->check(CLI::Range(1, 65535));
  robot
      ->add_option("--camera-key", a->camera_key,
                   "shared key file: take only camera frames authenticated with it (HMAC-SHA256); "
                   "unsigned, forged and replayed ones are ignored and counted, and the robot "
                   "stops when no valid fix arrives")
      ->check(CLI::ExistingFile);
  robot->add_option("--speed", a->speed, "simulated time relative to real time (default 1)")
      ->check(CLI::Range(0.001, 1000.0));
  robot->add_option("--clock-start", a->clock_start_ns,
                    "simulated time 0, in steady-clock nanoseconds (default: now)");
  robot->add_option("--seed", a->seed, "seed of the action sampling (default 1)");
  robot->add_option(
      "--led-color", a->led_color,
      "set the Sphero's LED to this colour at start (green, red, … or #rrggbb), the one "
      "coral camera track looks for");
  robot->add_flag("--service", a->service,
                  "run as a system service: leave on SIGTERM or SIGINT instead of when stdin "
                  "closes (the systemd unit of the coral-robot package)");
  add_broker_credentials(*robot, a->broker, false);
  robot
      ->add_option("--jade-df", a->jade_df,
                   "instead of --mqtt: the thesis' robot agent on a platform of its own, "
                   "registered as service type robot in this DF (NAME@PLATFORM,ACC-URL, e.g. "
                   "df@jadeplat,http://127.0.0.1:7778/acc), answering the thesis' JADE broker")
      ->check(agent_address_check());
  robot->add_option("--name", a->name, "with --jade-df: the agent's name (default robotK)");
  robot
      ->add_option("--http", a->http,
                   "with --jade-df: HOST:PORT of this platform's ACC, the address the remote "
                   "platform reaches the agent at")
      ->check(host_port_check(1));
  robot->add_option("--permissions", a->permissions, kPermissionsHelp)->check(CLI::ExistingFile);
  add_tls_options(robot, a->tls);
  robot->add_flag("--contract-net", a->contract_net,
                  "with --jade-df: the fleet's robot agent, answering Contract Net calls for "
                  "proposals (a JADE ContractNetInitiator's, or coral demo --task any "
                  "--broker-df's) and driving to the goal it is awarded with --policy-fleet or "
                  "the built-in goal-assigned policy");
  robot->add_flag("--simulated", a->simulated,
                  "with --jade-df: a simulated Sphero and camera of its own (robot K of the "
                  "thesis' arena, driving with the goal-assigned policy behind the shield)");
  robot->callback([a] { run_robot(*a); });
}

CORAL_REGISTER_COMMAND("robot", setup_robot);

}  // namespace
}  // namespace coral::apps
