// coral robot: one robot agent (SPEC §6.1) in a container of its own, joined to a platform over
// MQTT: what runs on each robot's computer in the thesis (a Raspberry Pi per Sphero). It drives its
// Sphero through a link, reads the camera feed over UDP, and takes its orders from the broker
// agent in the main container:
//   coral robot --mqtt URL --robot K --policy-landmarks F --policy-stations F --sphero-udp
//   HOST:PORT
// `coral demo --mqtt` starts one per robot, with the Sphero link carried over UDP to its simulator.
// Prints "ready robot K container robotK" once joined, "state <t> robotK <STATE> [detail]" on
// each change, and its counters ("stats actions …") when it leaves: when stdin closes or on "quit".

#include <cstdio>
#include <iostream>

#include "apps/command.h"
#include "apps/endpoint_options.h"
#include "apps/output.h"
#include "core/error.h"
#include "platform/platform.h"
#include "policy/team_policy_file.h"
#include "robots/agents/mission_content.h"
#include "robots/agents/robot_agent.h"
#include "robots/camera/feed_receiver.h"
#include "robots/sphero/udp_link.h"
#include "transport/mqtt/mqtt_container.h"

namespace coral::apps {
namespace {

struct RobotArgs {
  std::string mqtt, platform = "coral", user, password, ca_file, policy_landmarks, policy_stations,
                    sphero_udp;
  int robot = 0;
  int reply_port = 0;
  int camera_port = robots::camera::kDefaultCameraPort;
  double speed = 1.0;
  long long clock_start_ns = -1;
  std::uint64_t seed = 1;
};

void run_robot(const RobotArgs& a) {
  // Both policies drive the same team (the stations one is checked against the landmarks one).
  auto landmarks = policy::read_team_policy_file(a.policy_landmarks, std::nullopt);
  const int team = landmarks.num_agents();
  std::map<std::string, policy::TeamPolicy> policies;
  policies.emplace(robots::agents::kStationsTask,
                   policy::read_team_policy_file(a.policy_stations, team));
  policies.emplace(robots::agents::kLandmarksTask, std::move(landmarks));
  if (a.robot >= team)
    throw CLI::ValidationError("--robot", "the policies drive " + std::to_string(team) +
                                              " robots; there is no robot " +
                                              std::to_string(a.robot));
  const auto sphero = core::parse_host_port(a.sphero_udp, 1);  // checked by --sphero-udp

  const auto start =
      a.clock_start_ns >= 0
          ? std::chrono::steady_clock::time_point(std::chrono::nanoseconds(a.clock_start_ns))
          : std::chrono::steady_clock::now();
  robots::sim::ScaledSteadyClock clock(a.speed, start);
  robots::agents::RobotAgentConfig rc;
  rc.robot_index = a.robot;
  rc.seed = a.seed;
  robots::sphero::LinkConfig link_config;
  link_config.command_interval = rc.roll_time;  // roll for 50 ms, then stop, as in the mission
  robots::sphero::UdpSpheroLink link(sphero.host, static_cast<std::uint16_t>(sphero.port),
                                     static_cast<std::uint16_t>(a.reply_port), clock, link_config);
  robots::camera::FeedReceiverConfig feed_config;
  feed_config.port = static_cast<std::uint16_t>(a.camera_port);
  robots::camera::CameraFeedReceiver feed(clock, feed_config);

  const std::string name = "robot" + std::to_string(a.robot);
  platform::PlatformOptions po;
  po.name = a.platform;
  po.management_agents = false;
  po.scheduler.threads = 1;  // the agent drives one action at a time, as on the robot's computer
  po.scheduler.spin = std::chrono::microseconds(0);
  platform::Platform platform(po);
  transport::mqtt::MqttOptions mo;
  mo.url = a.mqtt;
  mo.container = name;
  mo.user = a.user;
  mo.password = a.password;
  mo.ca_file = a.ca_file;
  std::shared_ptr<transport::mqtt::MqttContainer> mqtt;
  try {
    mqtt = std::make_shared<transport::mqtt::MqttContainer>(platform, mo);
  } catch (const core::Error& e) {
    throw CLI::ValidationError("--mqtt", e.what());
  }
  platform.add_transport(mqtt);
  auto observer = [](const robots::agents::RobotEvent& e) {
    char t[32];
    std::snprintf(t, sizeof t, "%.3f", robots::sim::seconds(e.time));
    print_line("state " + std::string(t) + " " + e.agent + " " +
               robots::agents::to_string(e.state) + (e.detail.empty() ? "" : " " + e.detail));
  };
  mqtt->start();  // the main container first knows the container, then the agent (its status)
  auto agent = platform.create_agent<robots::agents::RobotAgent>(name, rc, policies, link, feed,
                                                                 clock, nullptr, observer);
  print_line("ready robot " + std::to_string(a.robot) + " container " + name);
  std::string line;
  while (std::getline(std::cin, line) && line != "quit") {
  }
  const auto stats = agent->statistics();
  print_line("stats actions " + std::to_string(stats.actions) + " stale_stops " +
             std::to_string(stats.stale_stops) + " collisions " + std::to_string(stats.collisions) +
             " malformed " + std::to_string(feed.statistics().malformed()));
  mqtt->stop();
}

void setup_robot(CLI::App& root) {
  auto a = std::make_shared<RobotArgs>();
  CLI::App* robot = root.add_subcommand(
      "robot", "one robot agent in its own container, joined to a platform over MQTT");
  robot->add_option("--mqtt", a->mqtt, "MQTT v5 broker URL of the platform")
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
  robot->add_option("--speed", a->speed, "simulated time relative to real time (default 1)")
      ->check(CLI::Range(0.001, 1000.0));
  robot->add_option("--clock-start", a->clock_start_ns,
                    "simulated time 0, in steady-clock nanoseconds (default: now)");
  robot->add_option("--seed", a->seed, "seed of the action sampling (default 1)");
  robot->add_option("--user", a->user, "broker user name");
  robot->add_option("--password", a->password, "broker password");
  robot->add_option("--ca-file", a->ca_file, "TLS: CA certificates (PEM) to trust (ssl:// URL)")
      ->check(CLI::ExistingFile);
  robot->callback([a] { run_robot(*a); });
}

CORAL_REGISTER_COMMAND("robot", setup_robot);

}  // namespace
}  // namespace coral::apps
