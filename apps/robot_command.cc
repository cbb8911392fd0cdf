// coral robot: one robot agent (SPEC §6.1) in a container of its own, joined to a platform over
// MQTT: what runs on each robot's computer in the thesis (a Raspberry Pi per Sphero). It drives its
// Sphero through a link, reads the camera feed over UDP, and takes its orders from the broker
// agent in the main container:
//   coral robot --mqtt URL --robot K --policy-landmarks F --policy-stations F --sphero-udp
//   HOST:PORT
// `coral demo --mqtt` starts one per robot, with the Sphero link carried over UDP to its simulator.
// Speaks apps/robot_protocol.h on stdout: "ready" once joined, "state" on each change of its
// agent, and its counters ("stats") when it leaves: when stdin closes or on "quit".

#include <cstdio>
#include <iostream>

#include "apps/command.h"
#include "apps/endpoint_options.h"
#include "apps/mqtt_link.h"
#include "apps/output.h"
#include "apps/robot_protocol.h"
#include "core/error.h"
#include "platform/platform.h"
#include "policy/team_policy_file.h"
#include "robots/agents/feed_pump.h"
#include "robots/agents/mission_content.h"
#include "robots/agents/platform_time.h"
#include "robots/agents/robot_agent.h"
#include "robots/camera/feed_receiver.h"
#include "robots/sphero/udp_link.h"
#include "robots/vision/led_color.h"
#include "transport/mqtt/mqtt_container.h"

namespace coral::apps {
namespace {

struct RobotArgs {
  BrokerArgs broker;
  std::string platform = "coral", policy_landmarks, policy_stations, sphero_udp, camera_key,
              led_color;
  int robot = 0;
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
/// start_robot_agent.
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

/// All of the robot agent's construction: its link, feed and feed reader (into `parts`) and the
/// agent itself, `name` on `platform`, reporting its state changes to `observer`.
std::shared_ptr<robots::agents::RobotAgent> start_robot_agent(
    const RobotArgs& a, const Policies& policies, const std::string& name,
    platform::Platform& platform, RobotParts& parts,
    std::function<void(const robots::agents::RobotEvent&)> observer) {
  const auto sphero = core::parse_host_port(a.sphero_udp, 1);  // checked by --sphero-udp
  robots::agents::RobotAgentConfig rc;
  rc.robot_index = a.robot;
  rc.seed = a.seed;
  if (!a.led_color.empty()) {
    robots::vision::LedColor c;
    try {
      c = robots::vision::parse_led_color(a.led_color);
    } catch (const core::Error& e) {
      throw CLI::ValidationError("--led-color", e.what());
    }
    rc.led_color = std::array<std::uint8_t, 3>{c.red, c.green, c.blue};
  }
  robots::sphero::LinkConfig link_config;
  link_config.command_interval = rc.roll_time;  // roll for 50 ms, then stop, as in the mission
  parts.link = std::make_unique<robots::sphero::UdpSpheroLink>(
      sphero.host, static_cast<std::uint16_t>(sphero.port),
      static_cast<std::uint16_t>(a.reply_port), *parts.clock, link_config);
  robots::camera::FeedReceiverConfig feed_config;
  feed_config.port = static_cast<std::uint16_t>(a.camera_port);
  if (!a.camera_key.empty()) feed_config.key = robots::camera::CameraKey::load(a.camera_key);
  parts.feed = std::make_unique<robots::camera::CameraFeedReceiver>(*parts.clock, feed_config);
  auto agent = platform.create_agent<robots::agents::RobotAgent>(name, rc, policies, *parts.link,
                                                                 *parts.feed, std::move(observer));
  parts.pump = std::make_unique<robots::agents::FeedPump>(*parts.feed, *parts.platform_clock);
  parts.pump->subscribe([robot = std::weak_ptr(agent)] {
    if (auto r = robot.lock()) r->frame_arrived();
  });
  parts.pump->start();
  return agent;
}

void run_robot(const RobotArgs& a) {
  const Policies policies = read_policies(a);
  const std::string name = "robot" + std::to_string(a.robot);
  RobotParts parts;  // before the platform: outlives the agent
  make_clock(a, parts);
  platform::PlatformOptions po;
  po.name = a.platform;
  po.management_agents = false;
  po.scheduler.threads = 1;  // one robot agent: its timed steps need no second worker
  po.scheduler.spin = std::chrono::microseconds(0);
  po.clock = parts.platform_clock;
  platform::Platform platform(po);
  // However this ends, the feed's reader stops before the platform (and its agent) go.
  struct PumpStop {
    RobotParts& parts;
    ~PumpStop() {
      if (parts.pump) parts.pump->stop();
    }
  } pump_stop{parts};
  const auto mqtt = make_link(platform, peripheral_link_options(a.broker, name), "--mqtt");
  platform.add_transport(mqtt);
  mqtt->start();  // the main container first knows the container, then the agent (its status)
  auto agent = start_robot_agent(
      a, policies, name, platform, parts, [](const robots::agents::RobotEvent& e) {
        print_line(robot_protocol::to_json_line(robot_protocol::State{
            e.agent, e.state, std::chrono::duration_cast<std::chrono::nanoseconds>(e.time),
            e.detail}));
      });
  print_line(robot_protocol::to_json_line(robot_protocol::Ready{a.robot, name}));
  std::string line;
  while (std::getline(std::cin, line) && line != "quit") {
  }
  parts.pump->stop();
  const auto stats = agent->statistics();
  print_line(robot_protocol::to_json_line(robot_protocol::Stats{
      stats.actions, stats.stale_stops, stats.collisions, parts.feed->statistics().malformed(),
      parts.feed->statistics().inauthentic()}));
  mqtt->stop();
}

void setup_robot(CLI::App& root) {
  auto a = std::make_shared<RobotArgs>();
  CLI::App* robot = root.add_subcommand(
      "robot", "one robot agent in its own container, joined to a platform over MQTT");
  robot->add_option("--mqtt", a->broker.url, "MQTT v5 broker URL of the platform")
      ->required()
      ->check(broker_url_check());
  robot->add_option("--platform", a->platform, "the platform to join (default coral)");
  robot
      ->add_option("--robot", a->robot,
                   "robot index K: agent robotK, container robotK, index in the policies")
      ->required()
      ->check(CLI::Range(0, 15));
  robot->add_option("--policy-landmarks", a->policy_landmarks, "the landmarks team policy")
      ->required()
      ->check(CLI::ExistingFile);
  robot->add_option("--policy-stations", a->policy_stations, "the stations team policy")
      ->required()
      ->check(CLI::ExistingFile);
  robot
      ->add_option("--sphero-udp", a->sphero_udp,
                   "HOST:PORT of the Sphero link carried over UDP (a simulated robot)")
      ->required()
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
  add_broker_credentials(*robot, a->broker, false);
  robot->callback([a] { run_robot(*a); });
}

CORAL_REGISTER_COMMAND("robot", setup_robot);

}  // namespace
}  // namespace coral::apps
