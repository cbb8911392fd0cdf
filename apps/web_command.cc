// coral web: the dashboard (web/dashboard.h) for a live platform in this process.
//   coral web --web HOST:PORT [--runs DIR]... [--showcase] [--robots N] [--duration SECONDS]
// Prints "dashboard http://HOST:PORT/" once it serves (the real port when PORT is 0), then serves
// until SIGINT or SIGTERM (or for --duration seconds). --showcase runs the showcase scene
// (web/showcase_scene.h): real agents exchanging fipa-request/agree/inform and moving robots;
// it is a scene for looking at the dashboard, not the mission of `coral demo`.

#include <signal.h>

#include <ctime>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "apps/command.h"
#include "apps/endpoint_options.h"
#include "core/error.h"
#include "platform/platform.h"
#include "web/dashboard.h"
#include "web/showcase_scene.h"

namespace coral::apps {
namespace {

struct WebArgs {
  std::string web = "127.0.0.1:8080";
  std::vector<std::string> runs;
  bool showcase = false;
  int robots = 3;
  double duration = 0;
};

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
  web::Dashboard dashboard(endpoint.host, endpoint.port);
  for (const auto& folder : args.runs) {
    try {
      dashboard.add_run_folder(folder);
    } catch (const core::Error& e) {
      throw CLI::ValidationError("--runs", e.what());
    }
  }
  dashboard.attach(platform);
  std::unique_ptr<web::ShowcaseScene> scene;
  if (args.showcase) {
    web::ShowcaseOptions options;
    options.robots = args.robots;
    scene = std::make_unique<web::ShowcaseScene>(
        platform, [&dashboard](const web::ArenaSnapshot& frame) { dashboard.publish_arena(frame); },
        options);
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
  scene.reset();
  dashboard.stop();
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
  web->add_option("--runs", args->runs, "Run folders whose learning curves to show");
  web->add_flag("--showcase", args->showcase,
                "Run the showcase scene: agents exchanging fipa-request and moving robots");
  web->add_option("--robots", args->robots, "Robots of the showcase scene (1 to 6)")
      ->capture_default_str();
  web->add_option("--duration", args->duration,
                  "Stop after this many seconds (0 = at SIGINT/SIGTERM)")
      ->capture_default_str();
  web->callback([args] { run_web(*args); });
}

}  // namespace

CORAL_REGISTER_COMMAND("web", setup_web);

}  // namespace coral::apps
