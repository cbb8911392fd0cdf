// The mission of SPEC §6 with many robot agents (issue 13): robot agents cost no thread, so a
// fleet of 64 runs on the threads of a fleet of 2. Untrained team policies (every action equally
// likely) drive N robots in virtual time until the task limit; reported: peak threads (sampled at
// every camera frame), peak resident memory, robot actions, simulated and wall seconds.
// Usage: mission_bench [N...]   (default 2 8 16 32 64; at most 64)

#include <sys/resource.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <vector>

#include "bench/args.h"
#include "bench/process_stats.h"
#include "robots/agents/mission.h"

namespace {

using namespace coral;

// N goals on an 8 × 8 grid 45 units apart, shifted by `offset` (the robots start at the
// stations; far apart, a random walk of 10 s rarely makes two touch).
policy::TeamPolicy untrained(int robots, double offset) {
  std::vector<policy::XY> goals;
  for (int i = 0; i < robots; ++i)
    goals.push_back({40.0 + 45.0 * (i % 8) + offset, 40.0 + 45.0 * (i / 8) + offset});
  policy::TeamFeatures features(policy::TeamFeatureSet::kLocal, goals, 400 * std::sqrt(2.0), 22.0);
  return policy::TeamPolicy("untrained", features, policy::ActionRule::kSoftmax, false);
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<int> fleets;
  for (int i = 1; i < argc; ++i) {
    int n = 0;
    if (!bench::whole_number(argv[i], 1, 64, n)) {
      std::fprintf(
          stderr,
          "mission_bench: \"%s\" is not a team size (1 to 64)\nusage: mission_bench [N...]\n",
          argv[i]);
      return 2;
    }
    fleets.push_back(n);
  }
  if (fleets.empty()) fleets = {2, 8, 16, 32, 64};
  std::printf(
      "| robots | peak threads | peak RSS (MB) | actions | contacts | simulated s | wall s | "
      "actions/s (wall) |\n");
  std::printf("|---:|---:|---:|---:|---:|---:|---:|---:|\n");
  for (int robots : fleets) {
    robots::agents::MissionConfig config;
    config.robots = robots;
    config.speed = 0;  // virtual time
    config.seed = 1;
    config.robot.task_limit = robots::sim::milliseconds(10000);
    std::atomic<int> peak{0};
    config.on_frame = [&](std::uint16_t) { peak = std::max(peak.load(), bench::thread_count()); };
    const auto result =
        robots::agents::run_mission(untrained(robots, 20), untrained(robots, 0), config);
    std::size_t actions = 0;
    for (const auto& s : result.robot_statistics) actions += s.actions;
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    std::printf("| %d | %d | %.1f | %zu | %zu | %.1f | %.2f | %.0f |\n", robots, peak.load(),
                static_cast<double>(usage.ru_maxrss) / 1024.0, actions, result.contacts.size(),
                result.sim_seconds, result.wall_seconds,
                static_cast<double>(actions) / result.wall_seconds);
    std::fflush(stdout);
  }
  return 0;
}
