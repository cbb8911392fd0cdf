#include "apps/demo_broker_df.h"

#include <cstdio>
#include <future>

#include <fmt/format.h>

#include "apps/fleet_task.h"
#include "apps/output.h"
#include "core/error.h"
#include "platform/platform.h"
#include "robots/agents/broker_agent.h"
#include "robots/agents/fleet_broker_agent.h"
#include "transport/http_mtp/http_mtp.h"

namespace coral::apps {

namespace {

using Steady = std::chrono::steady_clock;

/// A timeline line: seconds since `start`, then `line`.
void print_timed(Steady::time_point start, const std::string& line) {
  const std::chrono::duration<double> t = Steady::now() - start;
  char stamp[32];
  std::snprintf(stamp, sizeof stamp, "%7.2f s  ", t.count());
  print_line(stamp + line);
}

struct Ended {
  bool success = false;
  std::string detail;
  double seconds = 0;
};

/// Runs `Broker` (created with `config` and its outcome callback) until the mission ends.
template <class Broker, class Config>
Ended run_broker(platform::Platform& platform, Config config, Steady::time_point start) {
  std::promise<robots::agents::MissionOutcome> ended;
  platform.create_agent<Broker>(
      "broker", std::move(config),
      [&ended](const robots::agents::MissionOutcome& o) { ended.set_value(o); });
  const auto outcome = ended.get_future().get();
  const std::chrono::duration<double> took = Steady::now() - start;
  return {outcome.success, outcome.detail, took.count()};
}

/// The thesis' broker: a request per robot and task, landmarks then stations.
Ended run_thesis_broker(platform::Platform& platform, const acl::AgentId& df,
                        const BrokerDfDemo& demo) {
  const auto start = Steady::now();
  robots::agents::BrokerConfig config;
  config.robots = demo.robots;
  config.remote_df = df;
  config.search_depth = demo.search_depth;
  config.search_period = std::chrono::milliseconds(1000);
  config.search_deadline = demo.search_deadline;
  if (!demo.quiet) config.on_event = [start](const std::string& line) { print_timed(start, line); };
  return run_broker<robots::agents::BrokerAgent>(platform, std::move(config), start);
}

/// The fleet's broker: the arena's landmarks allocated by Contract Net rounds.
Ended run_fleet_broker(platform::Platform& platform, const acl::AgentId& df,
                       const BrokerDfDemo& demo) {
  const auto start = Steady::now();
  robots::agents::FleetBrokerConfig config;
  const auto landmarks = thesis_shared_tasks("", demo.robots).landmarks;
  const int goals = demo.goals > 0 ? demo.goals : demo.robots;
  for (int g = 0; g < goals; ++g) {
    const auto& landmark = landmarks.at(static_cast<std::size_t>(g));
    config.goals.push_back({g, landmark.x, landmark.y});
  }
  config.robots = demo.robots;
  config.remote_df = df;
  config.search_depth = demo.search_depth;
  config.search_period = std::chrono::milliseconds(1000);
  config.search_limit = demo.search_deadline;
  config.search_deadline = demo.search_deadline;
  if (!demo.quiet) {
    config.on_event = [start](const std::string& line) { print_timed(start, line); };
    config.on_round = [start](const robots::agents::AllocationRound& r) {
      std::string awards;
      for (const auto& a : r.awards)
        awards += fmt::format("{}{} → goal {} ({:.1f})", awards.empty() ? "" : ", ", a.robot,
                              a.goal, a.cost);
      print_timed(start, fmt::format("round {}: {} goals, {} proposed, {} refused, {} silent; "
                                     "awarded in {:.4f} s: {}",
                                     r.round, r.goals.size(), r.proposed.size(), r.refused.size(),
                                     r.silent.size(), r.seconds, awards));
    };
  }
  return run_broker<robots::agents::FleetBrokerAgent>(platform, std::move(config), start);
}

}  // namespace

void run_broker_df_demo(const BrokerDfDemo& demo) {
  const auto df = transport::http_mtp::parse_agent_address(demo.df);
  auto acc = transport::http_mtp::parse_endpoint(demo.http);
  acc.tls = demo.mtp.server.tls != nullptr;
  platform::PlatformOptions options;
  options.name = demo.platform;
  options.addresses = {acc.url()};
  platform::Platform platform(options);
  transport::http_mtp::HttpMtp http(platform, acc, demo.mtp);
  http.start();
  platform.add_transport(http.transport());

  std::printf("== Mission: %d robots from %s at %s; coral's %sbroker at %s\n", demo.robots,
              df.name.c_str(), df.addresses.at(0).c_str(), demo.contract_net ? "fleet " : "",
              acc.url().c_str());
  std::fflush(stdout);
  const auto outcome = demo.contract_net ? run_fleet_broker(platform, df, demo)
                                         : run_thesis_broker(platform, df, demo);
  std::printf("== Result\n%s: %s (%.2f s)\n",
              outcome.success ? "mission succeeded" : "mission FAILED", outcome.detail.c_str(),
              outcome.seconds);
  std::fflush(stdout);
  if (!outcome.success) throw core::Error("the mission failed: " + outcome.detail);
}

}  // namespace coral::apps
