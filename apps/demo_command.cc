// coral demo: the benchmark application of thesis ch. 5 (SPEC §6) — the MAAC policies learned in
// the simulated arena drive simulated Spheros through the agent platform: a broker agent asks the
// robot agents (one container each) to cover the landmarks and return to their stations, the
// robot agents read positions from a simulated camera over UDP on loopback. Prints the timeline
// of ACL messages and robot states, draws the trajectories, exits 0 only if the mission succeeded.

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "algos/marl/marl.h"
#include "apps/arena_view.h"
#include "apps/child_process.h"
#include "apps/command.h"
#include "apps/demo_broker_df.h"
#include "apps/endpoint_options.h"
#include "apps/fleet_task.h"
#include "apps/marl_common.h"
#include "apps/mqtt_link.h"
#include "apps/registry.h"
#include "apps/robot_protocol.h"
#include "apps/run_folder.h"
#include "apps/tls_option.h"
#include "apps/vision_hook.h"
#include "apps/web_options.h"
#include "core/error.h"
#include "policy/team_policy_file.h"
#include "robots/agents/mission.h"
#include "robots/vision/led_color.h"
#include "transport/http_mtp/http_mtp.h"
#include "transport/mqtt/mqtt_container.h"
#include "viz/figure.h"
#include "viz/trajectory.h"
#include "web/dashboard.h"

namespace coral::apps {
namespace {

struct DemoOptions {
  int robots = 2, episodes = 5000, goals = 0;
  std::string task = "thesis", policy, camera = "simulated", noise = "none", policy_landmarks,
              policy_stations, policy_fleet, mqtt, out = "demo", web, camera_key, robot_command,
              broker_df, http, web_token;
  TlsArgs tls;
  int search_depth = 0;
  std::vector<std::string> kills;
  double linger = 0.0;
  std::uint64_t seed = 0;
  double speed = 1.0;
  bool quiet = false;
};

/// The camera noises of --noise.
const Registry<robots::camera::CameraNoise (*)()>& camera_noises() {
  using robots::camera::CameraNoise;
  static const Registry<CameraNoise (*)()> noises("camera noise",
                                                  {{"none", "", &CameraNoise::none},
                                                   {"low", "", &CameraNoise::low},
                                                   {"high", "", &CameraNoise::high}});
  return noises;
}

/// --robot-command split at its spaces: the program and its leading arguments (empty: this
/// coral's own coral-robot).
std::vector<std::string> robot_command(const DemoOptions& o) {
  std::vector<std::string> words;
  std::istringstream in(o.robot_command);
  for (std::string word; in >> word;) words.push_back(word);
  return words;
}

/// The mission's heading's end: where the robot containers run, with --mqtt.
std::string processes_text(const DemoOptions& o) {
  if (o.mqtt.empty()) return "";
  std::string text = ", robot containers in their own processes through " + o.mqtt;
  if (!o.robot_command.empty()) text += " (started by " + o.robot_command + ")";
  return text;
}

/// The most robots the thesis' MAAC policies keep apart (issue 34: from 5 robots on, 0 of 9
/// missions ended without two robots touching).
constexpr int kMaacMaxRobots = 4;

/// The thesis' task's policy option: --policy as given, or (none) the thesis' MAAC for up to two
/// robots or with the team policies given as files, and the shared goal-assigned one for more.
std::string thesis_policy(const DemoOptions& o) {
  if (!o.policy.empty()) return o.policy;
  return o.robots <= 2 || !o.policy_landmarks.empty() ? "maac" : "shared";
}

/// The options that depend on one another (exit status 2).
void check_options(const DemoOptions& o) {
  if (!o.http.empty())
    throw CLI::ValidationError("--http", "--http is the ACC of --broker-df's platform: give both");
  if (o.web.empty() && (o.tls.given() || !o.web_token.empty()))
    throw CLI::ValidationError(o.web_token.empty() ? "--tls-cert" : "--web-token",
                               "the dashboard's --web-token and --tls-* go with --web (or "
                               "--tls-* with --broker-df)");
  if (!o.tls.ca.empty() || !o.tls.friends.empty() || o.tls.require_client)
    throw CLI::ValidationError("--tls-ca",
                               "the dashboard takes no client certificates (its visitors log in "
                               "with --web-token): --tls-ca, --tls-friends and "
                               "--tls-require-client are --broker-df's");
  if (o.search_depth != 0)
    throw CLI::ValidationError("--search-depth", "--search-depth is --broker-df's: give both");
  const bool fleet = o.task == "any";
  if (fleet && !o.policy.empty())
    throw CLI::ValidationError("--policy",
                               "--task any drives the goal-assigned policy: give --policy-fleet");
  const std::string policy = fleet ? "" : thesis_policy(o);
  if (policy == "maac" && o.robots > kMaacMaxRobots)
    throw CLI::ValidationError(
        "--policy", "the thesis' MAAC policies keep at most " + std::to_string(kMaacMaxRobots) +
                        " robots apart, not " + std::to_string(o.robots) +
                        ": give --policy shared (the fleet's goal-assigned policy behind the "
                        "shield, any team up to 64)");
  if (policy == "shared" && (!o.policy_landmarks.empty() || !o.policy_stations.empty()))
    throw CLI::ValidationError("--policy-landmarks",
                               "--policy-landmarks and --policy-stations are team policies: give "
                               "--policy maac, or --policy-fleet with --policy shared");
  if (!fleet && (o.goals != 0 || !o.kills.empty()))
    throw CLI::ValidationError("--task", "--goals and --kill are the fleet's: give --task any");
  if (policy == "maac" && !o.policy_fleet.empty())
    throw CLI::ValidationError("--policy-fleet",
                               "the goal-assigned policy drives --task any or --policy shared");
  if (fleet && o.goals > o.robots) {
    throw CLI::ValidationError("--goals", std::to_string(o.goals) + " goals for " +
                                              std::to_string(o.robots) +
                                              " robots: give at most one goal per robot");
  }
  if (fleet && (!o.policy_landmarks.empty() || !o.policy_stations.empty())) {
    throw CLI::ValidationError("--policy-landmarks",
                               "the fleet's task runs one goal-assigned policy: --policy-fleet");
  }
  if (o.camera == "vision" && o.robots > static_cast<int>(robots::vision::default_palette().size()))
    throw CLI::ValidationError(
        "--camera", "the vision camera tells " +
                        std::to_string(robots::vision::default_palette().size()) +
                        " robots apart by their LED colours, not " + std::to_string(o.robots));
  if (fleet && o.camera == "vision") {
    throw CLI::ValidationError("--camera", "the fleet's task runs with the simulated camera");
  }
  for (const auto& k : o.kills) parse_kill(k, o.robots);
  if (o.camera == "vision" && !o.mqtt.empty()) {
    throw CLI::ValidationError(
        "--camera",
        "the vision camera runs with the robot agents in this process: leave out --mqtt");
  }
  if (!o.mqtt.empty() && o.speed == 0) {
    throw CLI::ValidationError(
        "--mqtt", "robot agents in other processes run in real time: give --speed > 0, not 0");
  }
  if (o.policy_landmarks.empty() != o.policy_stations.empty()) {
    throw CLI::ValidationError("--policy-landmarks",
                               "give both --policy-landmarks and --policy-stations, or neither");
  }
}

/// The run folder of the training of `task` in the demo's folder.

/// The policy of `task`: read from `path`, or (no path) trained with MAAC as `coral arena train`
/// trains it, into the run folder train-TASK/ of `folder` (the dashboard shows its curve).
policy::TeamPolicy task_policy(const std::string& task, const std::string& path,
                               const DemoOptions& o, const RunFolder& folder) {
  if (!path.empty()) {
    auto team = policy::read_team_policy_file(path, o.robots);
    std::printf("  %-9s %s (%s)\n", task.c_str(), path.c_str(), team.algo().c_str());
    return team;
  }
  auto training = train_arena_team(task, o.robots, algos::marl::MarlMethod::kActorCritic,
                                   o.episodes, o.seed, folder.folder(training_folder(task)));
  std::printf("  %-9s MAAC, %d episodes, seed %llu: %.2f s; 200 random starts: success %.1f %%\n",
              task.c_str(), o.episodes, static_cast<unsigned long long>(o.seed), training.seconds,
              100 * training.evaluation.success_rate);
  return std::move(training.result.policy);
}

/// `--mqtt`: the main container (broker agent, AMS, DF) in this process, linked through the MQTT
/// broker to one `coral robot` process per robot agent; the simulated robots stay here and each
/// robot process drives its own over the Sphero link carried by UDP. The processes speak
/// apps/robot_protocol.h; a line that is not of it is an error (`start`, `check`).
class RobotProcesses {
 public:
  using Report = std::function<void(const robots::agents::RobotEvent&)>;

  /// `policy_args`: the processes' policy options (the thesis' two files, or the fleet's file
  /// and size); `camera_key`: the key file each robot process verifies the camera's frames with
  /// (empty: none).
  /// `command`: the program that runs `coral robot` (--robot-command; empty: this coral's).
  RobotProcesses(std::string url, std::vector<std::string> policy_args, std::string camera_key,
                 std::vector<std::string> command)
      : url_(std::move(url)),
        policy_args_(std::move(policy_args)),
        camera_key_(std::move(camera_key)),
        command_(std::move(command)) {}
  ~RobotProcesses() { stop(); }  // the children's reader threads use the members below

  void attach(platform::Platform& platform) {
    BrokerArgs broker;
    broker.url = url_;
    link_ = make_link(platform, main_link_options(broker), "--mqtt", [](const std::string& line) {
      std::printf("          mqtt   %s\n", line.c_str());
      std::fflush(stdout);
    });
    link_->start();
    platform_ = platform.name();
  }

  /// Starts one `coral robot` per robot and waits until each is ready; throws core::Error if one
  /// exits, says what is not of the protocol, or is not ready within 30 s.
  void start(const robots::agents::RemoteRobotEndpoints& e, const Report& report) {
    reader_ = std::make_unique<robot_protocol::Reader>([report](const robot_protocol::State& m) {
      report({m.agent, m.state, m.time, m.detail});
    });
    for (std::size_t k = 0; k < e.command_ports.size(); ++k) {
      children_.push_back(std::make_unique<ChildProcess>(
          command_, robot_args(e, k),
          [this, k](const std::string& line) { reader_->take(k, line); },
          [this, k] { reader_->ended(k); }));
    }
    try {
      reader_->wait_ready(children_.size(), std::chrono::seconds(30), url_);
    } catch (const core::Error&) {
      stop_children();  // now: their reader threads report into the mission, which unwinds
      throw;
    }
  }

  /// Throws core::Error naming the robot and the line when a robot process printed a line that
  /// is not of the protocol.
  void check() const {
    if (reader_) reader_->check();
  }

  /// Kills robot k's process at once (SIGKILL: its container's MQTT will tells the platform);
  /// thread-safe once start() returned.
  void kill(std::size_t k) {
    if (k < children_.size()) children_[k]->kill();
  }

  /// The robot processes' counters (each prints them when it leaves).
  robot_protocol::Stats totals() const {
    return reader_ ? reader_->totals() : robot_protocol::Stats{};
  }

  void stop() {
    stop_children();
    if (link_) link_->stop();
  }

 private:
  void stop_children() {
    for (auto& child : children_) child->stop();
    children_.clear();
  }

  std::vector<std::string> robot_args(const robots::agents::RemoteRobotEndpoints& e,
                                      std::size_t k) const {
    const long long start_ns =
        std::chrono::duration_cast<std::chrono::nanoseconds>(e.clock_start.time_since_epoch())
            .count();
    std::vector<std::string> args = {"robot",
                                     "--mqtt",
                                     url_,
                                     "--platform",
                                     platform_,
                                     "--robot",
                                     std::to_string(k),
                                     "--sphero-udp",
                                     "127.0.0.1:" + std::to_string(e.command_ports[k]),
                                     "--reply-port",
                                     std::to_string(e.reply_ports[k]),
                                     "--camera-port",
                                     std::to_string(e.camera_port),
                                     "--speed",
                                     std::to_string(e.speed),
                                     "--clock-start",
                                     std::to_string(start_ns),
                                     "--seed",
                                     std::to_string(e.seeds[k])};
    args.insert(args.end(), policy_args_.begin(), policy_args_.end());
    if (!camera_key_.empty()) args.insert(args.end(), {"--camera-key", camera_key_});
    return args;
  }

  std::string url_;
  std::vector<std::string> policy_args_;
  std::string camera_key_, platform_;
  std::vector<std::string> command_;
  std::shared_ptr<transport::mqtt::MqttContainer> link_;
  std::unique_ptr<robot_protocol::Reader> reader_;  // before the children: their threads use it
  std::vector<std::unique_ptr<ChildProcess>> children_;
};

/// The mission's settings from the options, with the dashboard and the robot processes (either
/// may be null) hooked to the platform's start and end.
robots::agents::MissionConfig mission_config(const DemoOptions& o, web::Dashboard* dashboard,
                                             RobotProcesses* processes,
                                             std::function<void()>& report_vision) {
  robots::agents::MissionConfig config;
  if (o.camera == "vision") {
    if (!vision_camera_hook())
      throw core::Error("this executable has no vision camera", "run coral demo from coral-vision");
    report_vision = vision_camera_hook()(config, o.noise, o.robots, o.seed);
  }
  if (processes) {
    config.start_remote_robots = [processes](const robots::agents::RemoteRobotEndpoints& e,
                                             const RobotProcesses::Report& report) {
      processes->start(e, report);
    };
  }
  config.on_platform_start = [=](platform::Platform& p) {
    if (processes) processes->attach(p);
    if (dashboard) dashboard->attach(p);
  };
  config.on_platform_end = [=](platform::Platform&) {
    if (dashboard) dashboard->detach();
    if (processes) processes->stop();
  };
  if (dashboard) {
    config.on_snapshot = [dashboard](const robots::agents::MissionSnapshot& s) {
      dashboard->publish_arena(arena_frame(s, "coral demo"));
    };
  }
  config.robots = o.robots;
  config.seed = o.seed;
  config.speed = o.speed;
  config.noise = camera_noises().at(o.noise)();
  if (!o.camera_key.empty()) config.camera_key = robots::camera::CameraKey::load(o.camera_key);
  if (!o.quiet) {
    config.on_entry = [](const robots::agents::TimelineEntry& e) {
      std::printf("%9.3f s  %-5s  %s\n", e.time, e.kind.c_str(), e.text.c_str());
      std::fflush(stdout);
    };
  }
  return config;
}

/// Draws the robots' trajectories, the landmarks and the stations to `picture`.
void draw_mission(const std::filesystem::path& picture, const DemoOptions& o,
                  const robots::agents::MissionResult& result) {
  viz::TrajectoryFigure figure;
  const bool fleet = o.task == "any";
  figure.title = std::string("coral demo: ") + std::to_string(o.robots) + " robots" +
                 (fleet ? ", " + std::to_string(result.landmarks.size()) + " goals" : "") +
                 ", noise " + o.noise + ", " +
                 (result.success ? "mission succeeded" : "mission FAILED");
  for (const auto& trajectory : result.trajectories) {
    std::vector<std::pair<double, double>> path;
    for (const auto& p : trajectory) path.push_back({p.x, p.y});
    figure.paths.push_back(std::move(path));
  }
  auto points = [](const std::vector<robots::sim::Vec2>& v) {
    std::vector<std::pair<double, double>> out;
    for (const auto& p : v) out.push_back({p.x, p.y});
    return out;
  };
  if (fleet) {
    figure.goals = {{"goal", points(result.landmarks)}};  // the starts are the paths' rings
    for (const auto& k : o.kills) figure.killed.push_back(parse_kill(k, o.robots).robot);
    // Every round after the first offers goals a lost robot left; its awards took them over.
    for (std::size_t r = 1; r < result.rounds.size(); ++r) {
      for (const auto& award : result.rounds[r].awards) {
        figure.reallocated_goals.push_back(award.goal);
        figure.takeover_robots.push_back(std::atoi(award.robot.c_str() + 5));  // "robotK"
      }
    }
  } else {
    figure.goals = {{"landmark", points(result.landmarks)}, {"station", points(result.stations)}};
  }
  viz::render_trajectories(picture, figure);
}

/// Prints the outcome and the counters (the robot processes' too, with --mqtt).
void print_result(const robots::agents::MissionResult& result, const RobotProcesses* processes,
                  const std::filesystem::path& picture) {
  std::size_t malformed = 0, inauthentic = 0, stale_stops = 0, actions = 0;
  for (const auto& s : result.feed_statistics)
    malformed += s.malformed(), inauthentic += s.inauthentic();
  for (const auto& s : result.robot_statistics) stale_stops += s.stale_stops, actions += s.actions;
  if (processes) {  // the robot agents ran in their own processes
    const auto totals = processes->totals();
    actions += totals.actions, stale_stops += totals.stale_stops, malformed += totals.malformed;
    inauthentic += totals.inauthentic;
  }
  std::printf("== Result\n%s: %s\n", result.success ? "mission succeeded" : "mission FAILED",
              result.outcome.detail.c_str());
  std::printf(
      "simulated %.1f s in %.2f s of wall time; %zu ACL messages; %zu actions; camera frames %u "
      "(%u dropped); "
      "%zu stale-fix stops; %zu malformed and %zu inauthentic datagrams; %zu contacts\npicture: "
      "%s\n",
      result.sim_seconds, result.wall_seconds, result.messages, actions, result.frames_captured,
      result.frames_dropped, stale_stops, malformed, inauthentic, result.contacts.size(),
      picture.string().c_str());
}

/// Keeps the dashboard up for --linger, then fails unless the mission succeeded.
void finish_demo(const DemoOptions& o, web::Dashboard* dashboard,
                 const robots::agents::MissionResult& result) {
  if (dashboard && o.linger > 0) {
    std::printf("the dashboard stays at %s for %.0f s\n", dashboard->url().c_str(), o.linger);
    std::fflush(stdout);
    std::this_thread::sleep_for(std::chrono::duration<double>(o.linger));
  }
  if (!result.success) {
    throw core::Error("the mission failed: " +
                      (result.contacts.empty() ? result.outcome.detail : "two robots touched"));
  }
}

/// The goal-assigned policy's file for the robot processes: the given one, or the built-in one
/// written into the run folder (an absolute path).
std::string fleet_policy_file(const DemoOptions& o, const RunFolder& folder) {
  std::filesystem::path file = o.policy_fleet;
  if (file.empty()) {
    file = folder.file("fleet_policy.json");
    std::ofstream(file) << embedded_fleet_policy();
  }
  return std::filesystem::absolute(file).string();
}

/// The goal-assigned policy's name and inputs, as the demo prints it.
void print_fleet_policy(const DemoOptions& o, const policy::FleetPolicy& policy) {
  std::printf("  %-9s %s (goal-assigned shared actor, %d inputs%s)\n",
              o.task == "any" ? "fleet" : "shared",
              o.policy_fleet.empty() ? "built in (data/policies/fleet_assigned.json)"
                                     : o.policy_fleet.c_str(),
              policy.spec().observation_size(), policy.spec().shield ? ", trained shielded" : "");
}

/// `--task any`: the fleet's goals allocated by Contract Net, every robot driving with the
/// goal-assigned policy (issue 16).
void run_fleet_demo(const DemoOptions& o, web::Dashboard* dashboard, const RunFolder& folder,
                    const std::filesystem::path& picture) {
  auto policy = load_fleet_policy(o.policy_fleet);
  print_fleet_policy(o, *policy);
  std::unique_ptr<RobotProcesses> processes;
  if (!o.mqtt.empty()) {
    processes = std::make_unique<RobotProcesses>(
        o.mqtt,
        std::vector<std::string>{"--policy-fleet", fleet_policy_file(o, folder), "--robots",
                                 std::to_string(o.robots)},
        o.camera_key, robot_command(o));
  }
  std::function<void()> report_vision;
  auto config = mission_config(o, dashboard, processes.get(), report_vision);
  if (processes)
    config.kill_remote_robot = [p = processes.get()](int k) {
      p->kill(static_cast<std::size_t>(k));
    };
  const int goals = o.goals > 0 ? o.goals : o.robots;
  set_fleet_task(config, std::move(policy), goals, o.kills);
  std::printf("== Mission: the fleet, %d robots, %d goals, camera %s, noise %s, seed %llu, %s%s\n",
              o.robots, goals, o.camera.c_str(), o.noise.c_str(),
              static_cast<unsigned long long>(o.seed),
              o.speed == 0 ? "virtual time" : ("speed " + viz::format_number(o.speed)).c_str(),
              processes_text(o).c_str());
  for (const auto& k : config.fleet->kills)
    std::printf("  robot%d's container stops %s s after the task's start\n", k.robot,
                viz::format_number(k.seconds).c_str());
  const auto result = robots::agents::Mission(std::move(config)).run();
  if (processes) processes->check();
  draw_mission(picture, o, result);
  print_result(result, processes.get(), picture);
  std::printf("allocation: %zu rounds;", result.rounds.size());
  for (const auto& r : result.rounds)
    std::printf(" round %d %zu goals → %zu awarded (cost %.1f, %.3f s)", r.round, r.goals.size(),
                r.awards.size(), r.total_cost, r.seconds);
  std::printf("\n");
  finish_demo(o, dashboard, result);
}

void run_thesis_demo(const DemoOptions& o, web::Dashboard* dashboard, const RunFolder& folder,
                     const std::filesystem::path& picture);

/// --broker-df: coral's broker alone, with the robots of another platform's directory.
void run_broker_df(CLI::App& demo, const DemoOptions& o) {
  if (o.http.empty())
    throw CLI::ValidationError("--http",
                               "--broker-df needs --http HOST:PORT, this platform's ACC: the "
                               "address the remote robots answer the broker at");
  for (const char* name : {"--kill", "--policy", "--policy-fleet", "--policy-landmarks",
                           "--policy-stations", "--camera", "--noise", "--mqtt", "--robot-command",
                           "--camera-key", "--web", "--speed", "--web-token"}) {
    if (demo.count(name) > 0)
      throw CLI::ValidationError(name,
                                 std::string("--broker-df runs coral's broker alone, the "
                                             "robots are the remote directory's: leave out ") +
                                     name);
  }
  if (o.goals > o.robots)
    throw CLI::ValidationError("--goals", std::to_string(o.goals) + " goals for " +
                                              std::to_string(o.robots) +
                                              " robots: give at most one goal per robot");
  if (o.goals > 0 && o.task != "any")
    throw CLI::ValidationError("--task", "--goals are the fleet's: give --task any");
  BrokerDfDemo d;
  d.df = o.broker_df;
  d.http = o.http;
  apply_tls(o.tls, d.mtp);
  d.robots = o.robots;
  d.contract_net = o.task == "any";
  d.goals = o.goals;
  d.search_depth = o.search_depth;
  d.quiet = o.quiet;
  run_broker_df_demo(d);
}

void run_demo(const DemoOptions& o) {
  check_options(o);
  const RunFolder folder(o.out);
  const auto picture = folder.file("mission.png");
  // The dashboard (issue 8): the platform view and sniffer follow the mission's platform, the
  // arena view its camera frames.
  std::unique_ptr<web::Dashboard> dashboard;
  if (!o.web.empty()) {
    const auto endpoint = core::parse_host_port(o.web);  // checked by --web
    dashboard = std::make_unique<web::Dashboard>(endpoint.host, endpoint.port,
                                                 dashboard_options(o.tls, o.web_token));
    std::printf("dashboard %s\n", dashboard->url().c_str());
    std::fflush(stdout);
  }

  std::printf("== Policies\n");
  if (o.task == "any") return run_fleet_demo(o, dashboard.get(), folder, picture);
  run_thesis_demo(o, dashboard.get(), folder, picture);
}

/// The thesis' mission (landmarks, then stations) with its MAAC team policies or the shared
/// goal-assigned one (--policy).
void run_thesis_demo(const DemoOptions& o, web::Dashboard* dashboard, const RunFolder& folder,
                     const std::filesystem::path& picture) {
  const bool shared = thesis_policy(o) == "shared";
  std::optional<policy::TeamPolicy> landmarks, stations;
  std::optional<robots::agents::SharedTasks> tasks;
  std::vector<std::string> policy_args;  // the robot processes' policy options
  if (shared) {
    tasks = thesis_shared_tasks(o.policy_fleet, o.robots);
    print_fleet_policy(o, *tasks->policy);
    if (!o.mqtt.empty())
      policy_args = {"--policy-shared", fleet_policy_file(o, folder), "--robots",
                     std::to_string(o.robots)};
  } else {
    landmarks = task_policy("landmarks", o.policy_landmarks, o, folder);
    stations = task_policy("stations", o.policy_stations, o, folder);
    if (dashboard && o.policy_landmarks.empty()) {
      for (const char* task : {"landmarks", "stations"})
        dashboard->add_run_folder(folder.file(training_folder(task)));
    }
    auto policy_path = [&](const std::string& given, const std::string& task) {
      return std::filesystem::absolute(given.empty()
                                           ? folder.file(training_folder(task)) / RunFolder::kPolicy
                                           : std::filesystem::path(given))
          .string();
    };
    policy_args = {"--policy-landmarks", policy_path(o.policy_landmarks, "landmarks"),
                   "--policy-stations", policy_path(o.policy_stations, "stations")};
  }
  std::unique_ptr<RobotProcesses> processes;
  if (!o.mqtt.empty())
    processes =
        std::make_unique<RobotProcesses>(o.mqtt, policy_args, o.camera_key, robot_command(o));
  std::printf("== Mission: %d robots, %s, camera %s, noise %s, seed %llu, %s%s\n", o.robots,
              shared ? "shared goal-assigned policy behind the shield" : "MAAC team policies",
              o.camera.c_str(), o.noise.c_str(), static_cast<unsigned long long>(o.seed),
              o.speed == 0 ? "virtual time" : ("speed " + viz::format_number(o.speed)).c_str(),
              processes_text(o).c_str());
  std::function<void()> report_vision;
  auto config = mission_config(o, dashboard, processes.get(), report_vision);
  robots::agents::MissionResult result;
  if (shared) {
    config.shared = std::move(tasks);
    result = robots::agents::Mission(std::move(config)).run();
  } else {
    result = robots::agents::run_mission(*landmarks, *stations, config);
  }
  if (processes) processes->check();

  draw_mission(picture, o, result);
  print_result(result, processes.get(), picture);
  if (report_vision) report_vision();
  finish_demo(o, dashboard, result);
}

void setup_demo(CLI::App& root) {
  auto o = std::make_shared<DemoOptions>();
  CLI::App* demo = root.add_subcommand("demo",
                                       "the benchmark application: learned policies drive "
                                       "simulated Spheros through the agent platform");
  demo->add_option(
          "--task", o->task,
          "thesis (default: the thesis' landmarks and stations, 1 … 64 robots) or any (the "
          "fleet's: --goals goals allocated by Contract Net, up to 64 robots)")
      ->check(CLI::IsMember({"thesis", "any"}));
  demo->add_option("--robots", o->robots, "robots (default 2, the thesis'; 1 … 64)")
      ->check(CLI::Range(1, 64));
  demo->add_option("--goals", o->goals,
                   "--task any: goals drawn from the seed (default: one per robot)")
      ->check(CLI::Range(1, 64));
  demo->add_option("--kill", o->kills,
                   "--task any: stop robot ROBOT's container SECONDS simulated seconds after the "
                   "task's start, the broker's first cfp (ROBOT@SECONDS, e.g. robot3@5; "
                   "repeatable)");
  demo->add_option("--policy", o->policy,
                   "the thesis' task: maac (the thesis' team policies, trained here or given as "
                   "--policy-landmarks/--policy-stations; up to 4 robots) or shared (the fleet's "
                   "goal-assigned policy behind the shield, robot k to its landmark and back to "
                   "station k; any team). Default: maac for 1 or 2 robots, shared for more")
      ->check(CLI::IsMember({"maac", "shared"}));
  demo->add_option("--policy-fleet", o->policy_fleet,
                   "--task any or --policy shared: the goal-assigned policy (coral arena train "
                   "--task assigned; default: the built-in one)")
      ->check(CLI::ExistingFile);
  demo->add_option(
          "--camera", o->camera,
          "the positions' source: simulated (default; the simulated camera's exact positions "
          "with --noise) or vision (rendered frames, --noise of the footage, seen by the LED "
          "tracker)")
      ->check(CLI::IsMember({"simulated", "vision"}));
  demo->add_option("--noise", o->noise, "camera noise: none (default), low or high")
      ->check(camera_noises().check());
  demo->add_option("--seed", o->seed,
                   "seed of training, camera noise and action sampling (default 0)");
  demo->add_option(
          "--speed", o->speed,
          "simulated time relative to real time (default 1); 0 = virtual time, as fast as possible")
      ->check(CLI::Range(0.0, 1000.0));
  demo->add_option("--episodes", o->episodes, "MAAC training episodes per task (default 5000)")
      ->check(CLI::PositiveNumber);
  demo->add_option("--policy-landmarks", o->policy_landmarks,
                   "load the landmarks policy instead of training it")
      ->check(CLI::ExistingFile);
  demo->add_option("--policy-stations", o->policy_stations,
                   "load the stations policy instead of training it")
      ->check(CLI::ExistingFile);
  demo->add_option("--out", o->out, "folder for the trajectory picture (default ./demo)");
  demo->add_option("--web", o->web,
                   "serve the dashboard (arena, sniffer, platform) at http://HOST:PORT/ (PORT 0: "
                   "any free port; https:// with --tls-cert)")
      ->check(host_port_check());
  add_web_token_option(demo, o->web_token);
  demo->add_option("--linger", o->linger,
                   "with --web: keep serving this many seconds after the mission (default 0)")
      ->check(CLI::Range(0.0, 86400.0));
  demo->add_option("--mqtt", o->mqtt,
                   "run each robot agent's container as a process of its own (coral robot), linked "
                   "through this MQTT v5 broker")
      ->check(broker_url_check());
  demo->add_option("--robot-command", o->robot_command,
                   "with --mqtt: the program that starts each robot process, then its own "
                   "arguments, split at spaces; it is given `robot` and the robot's options "
                   "(default: the coral-robot beside this coral), e.g. \"qemu-aarch64-static "
                   "build-arm64/coral-robot\"")
      ->needs("--mqtt");
  demo->add_option("--camera-key", o->camera_key,
                   "shared key file: the camera signs its frames (HMAC-SHA256) and the robots take "
                   "only frames that verify")
      ->check(CLI::ExistingFile);
  demo->add_flag("--quiet", o->quiet, "print no timeline, only the result");
  demo->add_option("--broker-df", o->broker_df,
                   "coral's broker alone, running the mission with the robots it finds in this "
                   "remote DF (NAME@PLATFORM,ACC-URL, e.g. df@jadeplat,http://127.0.0.1:7778/acc): "
                   "the thesis' JADE robot agents, or coral robot --jade-df ones")
      ->check(agent_address_check());
  demo->add_option("--search-depth", o->search_depth,
                   "with --broker-df: max-depth of the robots' DF search (default 0; 1 also "
                   "finds the robots of the DFs federated with that one)")
      ->check(CLI::Range(0, 8));
  demo->add_option("--http", o->http,
                   "with --broker-df: HOST:PORT of this platform's ACC, the address the remote "
                   "robots answer the broker at")
      ->check(host_port_check(1));
  add_tls_options(demo, o->tls);
  demo->callback([o, demo] {
    if (!o->broker_df.empty()) return run_broker_df(*demo, *o);
    run_demo(*o);
  });
}

CORAL_REGISTER_COMMAND("demo", setup_demo);

}  // namespace
}  // namespace coral::apps
