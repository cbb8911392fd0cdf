// coral web: the dashboard (web/dashboard.h) for a live platform in this process.
//   coral web --web HOST:PORT [--runs DIR]... [--showcase] [--robots N] [--duration SECONDS]
// Prints "dashboard http://HOST:PORT/" once it serves (the real port when PORT is 0), then serves
// until SIGINT or SIGTERM (or for --duration seconds). --showcase runs the mission of `coral demo`
// over and over (robots/agents/showcase.h), with MAAC policies for --robots N robots trained
// first: the broker and the robot agents talking FIPA-ACL through the DF, the simulated robots and
// the camera, each mission on a fresh platform the dashboard follows.

#include <signal.h>
#include <unistd.h>

#include <ctime>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "apps/arena_view.h"
#include "apps/command.h"
#include "apps/endpoint_options.h"
#include "apps/marl_common.h"
#include "apps/run_folder.h"
#include "apps/web_options.h"
#include "core/error.h"
#include "platform/platform.h"
#include "robots/agents/showcase.h"
#include "web/dashboard.h"

namespace coral::apps {
namespace {

struct WebArgs {
  std::string web = "127.0.0.1:8080";
  std::vector<std::string> runs;
  bool showcase = false;
  int robots = 3;
  double speed = 1;
  double duration = 0;
  std::string web_token;
  TlsArgs tls;
};

/// The showcase's policies: MAAC, 5000 episodes per task, for `robots` robots, trained into
/// `folder` (whose run folders the dashboard shows as learning curves).
std::pair<policy::TeamPolicy, policy::TeamPolicy> showcase_policies(int robots,
                                                                    const RunFolder& folder) {
  auto train = [&](const std::string& task) {
    return std::move(train_arena_team(task, robots, algos::marl::MarlMethod::kActorCritic, 5000, 0,
                                      folder.folder(training_folder(task)))
                         .result.policy);
  };
  auto landmarks = train("landmarks");
  return {std::move(landmarks), train("stations")};
}

/// The showcase's missions, in real time (times `speed`), hooked to the dashboard: each mission's
/// platform while it runs, `idle` in between.
robots::agents::MissionConfig showcase_config(const WebArgs& args, web::Dashboard& dashboard,
                                              platform::Platform& idle) {
  robots::agents::MissionConfig config;
  config.robots = args.robots;
  config.speed = args.speed;
  config.on_platform_start = [&dashboard](platform::Platform& p) { dashboard.attach(p); };
  config.on_platform_end = [&dashboard, &idle](platform::Platform&) { dashboard.attach(idle); };
  config.on_snapshot = [&dashboard](const robots::agents::MissionSnapshot& s) {
    dashboard.publish_arena(arena_frame(s, "coral web --showcase"));
  };
  return config;
}

void run_web(const WebArgs& args) {
  const auto endpoint = core::parse_host_port(args.web);  // checked by --web
  if (args.robots < 1 || args.robots > 6) throw CLI::ValidationError("--robots", "must be 1 to 6");
  if (args.duration < 0) throw CLI::ValidationError("--duration", "must not be negative");

  // Block the stop signals before any thread starts, so only sigtimedwait below takes them.
  sigset_t stop_signals;
  sigemptyset(&stop_signals);
  sigaddset(&stop_signals, SIGINT);
  sigaddset(&stop_signals, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &stop_signals, nullptr);

  platform::Platform platform;  // outlives the dashboard and the scene
  web::Dashboard dashboard(endpoint.host, endpoint.port,
                           dashboard_options(args.tls, args.web_token));
  for (const auto& folder : args.runs) {
    try {
      dashboard.add_run_folder(folder);
    } catch (const core::Error& e) {
      throw CLI::ValidationError("--runs", e.what());
    }
  }
  dashboard.attach(platform);
  std::unique_ptr<robots::agents::Showcase> showcase;
  std::unique_ptr<RunFolder> training;
  std::filesystem::path training_dir;
  if (args.showcase) {
    training_dir =
        std::filesystem::temp_directory_path() / ("coral-showcase-" + std::to_string(::getpid()));
    training = std::make_unique<RunFolder>(training_dir);
    auto [landmarks, stations] = showcase_policies(args.robots, *training);
    for (const char* task : {"landmarks", "stations"})
      dashboard.add_run_folder(training->file(training_folder(task)));
    showcase = std::make_unique<robots::agents::Showcase>(
        std::move(landmarks), std::move(stations), showcase_config(args, dashboard, platform));
  }
  std::cout << "dashboard " << dashboard.url() << std::endl;

  if (args.duration > 0) {
    timespec timeout{static_cast<time_t>(args.duration),
                     static_cast<long>((args.duration - static_cast<time_t>(args.duration)) * 1e9)};
    while (sigtimedwait(&stop_signals, nullptr, &timeout) < 0 && errno == EINTR) {
    }
  } else {
    int signal_number = 0;
    sigwait(&stop_signals, &signal_number);
  }
  showcase.reset();  // cancels the running mission; the dashboard shows `platform` again
  dashboard.stop();
  if (!training_dir.empty()) std::filesystem::remove_all(training_dir);
  std::cout << "stopped" << std::endl;
}

void setup_web(CLI::App& root) {
  auto args = std::make_shared<WebArgs>();
  CLI::App* web = root.add_subcommand("web",
                                      "Serve the dashboard (arena, message sniffer, platform, "
                                      "learning curves) for a live platform");
  web->add_option("--web", args->web, "HOST:PORT to serve on (PORT 0 = any free port)")
      ->capture_default_str()
      ->check(host_port_check());
  add_web_token_option(web, args->web_token);
  add_certificate_options(web, args->tls, "the dashboard's certificate (PEM): it serves HTTPS");
  web->add_option("--runs", args->runs, "Run folders whose learning curves to show");
  web->add_flag("--showcase", args->showcase,
                "Run the mission of coral demo over and over (policies trained first)");
  web->add_option("--robots", args->robots, "Robots of the showcase (1 to 6)")
      ->capture_default_str();
  web->add_option("--speed", args->speed, "Showcase time relative to real time")
      ->check(CLI::Range(0.01, 100.0))
      ->capture_default_str();
  web->add_option("--duration", args->duration,
                  "Stop after this many seconds (0 = at SIGINT/SIGTERM)")
      ->capture_default_str();
  web->callback([args] { run_web(*args); });
}

}  // namespace

CORAL_REGISTER_COMMAND("web", setup_web);

}  // namespace coral::apps
