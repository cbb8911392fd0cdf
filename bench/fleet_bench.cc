// The fleet (issue 16): whole missions of N robots on N goals allocated by Contract Net, every
// robot driving with the built-in goal-assigned policy (data/policies/fleet_assigned.json), in
// virtual time; and one Contract Net round at N robots in one container, in real time.
//
// Missions: simulated and wall seconds, ACL messages, allocation rounds, contacts, peak threads
// (sampled at every camera frame) and peak resident memory. Beside each mission's allocation, the
// assignment a user would write first — each goal in turn to the nearest robot still free —
// computed from the same costs: its total travel against the Hungarian's.
//
// Rounds: a broker and N scripted robots that propose at once (their costs drawn from the seed),
// the time from the cfp to the last acceptance sent (wall clock), over `--rounds` platforms.
//
// Usage: fleet_bench POLICY.json [--missions N…] [--round-robots N] [--rounds K]

#include <sys/resource.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "bench/args.h"
#include "bench/process_stats.h"
#include "core/assignment.h"
#include "core/error.h"
#include "core/rng.h"
#include "platform/platform.h"
#include "platform/protocols/contract_net.h"
#include "platform/test_util.h"
#include "policy/policy_file.h"
#include "robots/agents/fleet_broker_agent.h"
#include "robots/agents/fleet_content.h"
#include "robots/agents/mission.h"
#include "robots/agents/mission_content.h"
#include "robots/agents/robot_agent.h"

namespace {

using namespace coral;
using acl::AclMessage;
using acl::Performative;

// Each goal in turn to the nearest robot still free (the greedy a user writes first).
double greedy_cost(const std::vector<robots::sim::Vec2>& starts,
                   const std::vector<robots::sim::Vec2>& goals) {
  std::vector<bool> taken(starts.size(), false);
  double total = 0;
  for (const auto& g : goals) {
    int best = -1;
    double best_d = INFINITY;
    for (std::size_t r = 0; r < starts.size(); ++r) {
      const double d = std::hypot(starts[r].x - g.x, starts[r].y - g.y);
      if (!taken[r] && d < best_d) best = static_cast<int>(r), best_d = d;
    }
    taken[static_cast<std::size_t>(best)] = true;
    total += best_d;
  }
  return total;
}

void missions(const std::shared_ptr<const policy::FleetPolicy>& policy,
              const std::vector<int>& sizes) {
  std::printf(
      "| robots = goals | success | simulated s | wall s | ACL messages | rounds | contacts | "
      "peak threads | peak RSS (MB) | Hungarian travel | greedy travel | greedy / Hungarian |\n");
  std::printf("|---:|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n");
  for (int n : sizes) {
    robots::agents::MissionConfig config;
    config.robots = n;
    config.speed = 0;
    config.seed = 1;
    const robots::agents::FleetRobotConfig robot;
    const auto& spec = policy->spec();
    auto layout = robots::agents::draw_fleet_layout(
        n, n, config.seed,
        2 * spec.success_distance + spec.collision_distance + spec.move + robot.shield.margin + 2,
        spec.collision_distance + 2 * spec.move, 10, spec.side);
    robots::agents::FleetTask task;
    task.goals = layout.goals;
    task.policy = policy;
    config.starts = layout.starts;
    config.fleet = task;
    std::atomic<int> peak{0};
    config.on_frame = [&](std::uint16_t) { peak = std::max(peak.load(), bench::thread_count()); };
    const auto result = robots::agents::Mission(config).run();
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    const double hungarian = result.rounds.empty() ? NAN : result.rounds.front().total_cost;
    const double greedy = greedy_cost(layout.starts, layout.goals);
    std::printf("| %d | %s | %.1f | %.2f | %zu | %zu | %zu | %d | %.1f | %.0f | %.0f | %.3f |\n", n,
                result.success ? "yes" : ("no: " + result.outcome.detail).c_str(),
                result.sim_seconds, result.wall_seconds, result.messages, result.rounds.size(),
                result.contacts.size(), peak.load(), static_cast<double>(usage.ru_maxrss) / 1024.0,
                hungarian, greedy, greedy / hungarian);
    std::fflush(stdout);
  }
}

// One round on a fresh platform (real time): N scripted robots propose their row at once.
double one_round(int n, std::uint64_t seed) {
  platform::PlatformOptions options;
  options.scheduler.threads = 2;
  platform::Platform platform(options);
  platform::SchedulerOptions workers;
  workers.threads = 2;
  auto& container = platform.create_container("robots", workers);
  auto rng = core::Rng::stream(seed, "fleet-bench-round");
  std::vector<double> costs(static_cast<std::size_t>(n * n));
  for (auto& c : costs) c = rng.uniform(0, 560);
  for (int r = 0; r < n; ++r) {
    container.create_agent<platform::testing::LambdaAgent>(
        "robot" + std::to_string(r), [r, n, &costs](platform::Agent& a) {
          robots::agents::register_robot_service(a, r, platform::kFipaContractNet);
          a.add_behaviour(
              std::make_unique<platform::LambdaCyclic>([&a, r, n, &costs](platform::Behaviour& b) {
                auto m =
                    a.receive(acl::MessageTemplate::match_protocol(platform::kFipaContractNet));
                if (!m) return b.block();
                if (m->performative != Performative::kCfp) return;
                AclMessage reply = m->create_reply(Performative::kPropose);
                std::vector<robots::agents::GoalCost> row;
                for (const auto& g : robots::agents::parse_cfp(*m))
                  row.push_back({g.id, costs[static_cast<std::size_t>(r * n + g.id)]});
                reply.content = robots::agents::costs_content(row);
                a.send(std::move(reply));
              }));
        });
  }
  platform::testing::Counter rounds;
  double seconds = NAN;
  robots::agents::FleetBrokerConfig config;
  config.robots = n;
  for (int g = 0; g < n; ++g) config.goals.push_back({g, 10.0 + g, 10.0});
  config.search_period = std::chrono::milliseconds(5);
  config.on_round = [&](const robots::agents::AllocationRound& r) {
    seconds = r.seconds;
    rounds.add();
  };
  platform.create_agent<robots::agents::FleetBrokerAgent>(
      "broker", config, [](const robots::agents::MissionOutcome&) {});
  if (!rounds.wait_for(1, std::chrono::seconds(30))) std::fprintf(stderr, "no round\n");
  return seconds;
}

void round_times(int n, int repeats) {
  std::vector<double> ms;
  for (int k = 0; k < repeats; ++k)
    ms.push_back(1000 * one_round(n, static_cast<std::uint64_t>(k)));
  std::sort(ms.begin(), ms.end());
  std::printf(
      "one Contract Net round, %d robots in one container, %d rounds: p50 %.2f ms, "
      "min %.2f ms, max %.2f ms\n",
      n, repeats, ms[ms.size() / 2], ms.front(), ms.back());
}

}  // namespace

int main(int argc, char** argv) {
  auto usage = [] {
    std::fprintf(stderr,
                 "usage: fleet_bench POLICY.json [--missions N…] [--round-robots N] "
                 "[--rounds K]\n");
    return 2;
  };
  if (argc < 2 || argv[1][0] == '-') return usage();
  // A whole number from `least` to 100 000, else the usage.
  auto count = [](const char* text, int& out, int least = 1) {
    return bench::whole_number(text, least, 100000, out);
  };
  std::vector<int> sizes;
  int round_robots = 64, repeats = 21;
  for (int i = 2; i < argc; ++i) {
    int n = 0;
    if (!std::strcmp(argv[i], "--missions")) {
      while (i + 1 < argc && argv[i + 1][0] != '-') {
        if (!count(argv[++i], n)) return usage();
        sizes.push_back(n);
      }
    } else if (!std::strcmp(argv[i], "--round-robots") && i + 1 < argc && count(argv[i + 1], n)) {
      round_robots = n;
      ++i;
    } else if (!std::strcmp(argv[i], "--rounds") && i + 1 < argc && count(argv[i + 1], n, 0)) {
      repeats = n;
      ++i;
    } else {
      std::fprintf(stderr, "fleet_bench: unknown or incomplete argument %s\n", argv[i]);
      return usage();
    }
  }
  try {
    auto policy = std::make_shared<policy::FleetPolicy>(
        policy::read_fleet_policy(policy::read_policy_file(argv[1])));
    if (sizes.empty()) sizes = {2, 8, 16, 32, 64};
    missions(policy, sizes);
    if (repeats > 0) round_times(round_robots, repeats);
  } catch (const core::Error& error) {
    std::fprintf(stderr, "fleet_bench: %s\n", error.what());
    return 1;
  }
  return 0;
}
