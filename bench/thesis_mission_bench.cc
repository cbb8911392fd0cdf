// The thesis' mission (landmarks, then stations; SPEC §6.1) for teams of any size (issue 34), each
// policy option of `coral demo --policy` side by side in one run: the thesis' MAAC team policies,
// trained for the team with the mission's seed as the demo trains them (5000 episodes per task),
// and the fleet's shared goal-assigned policy behind the shield (the built-in one). One process,
// virtual time, the simulated camera without noise (or --noise low|high). Per team size and
// policy: missions that succeeded (the broker's verdict and no contact), missions with a contact,
// the simulated mission time (p50, min–max of the successful ones) and the wall time (p50).
// MAAC is run here at every size asked for, also where `coral demo` refuses it (from 5 robots):
// that refusal rests on these figures.
// Usage: thesis_mission_bench [--seeds K] [--noise none|low|high] [--maac-up-to N] [N...]
//   (default: 20 seeds, noise none, MAAC up to 8 robots, N = 2 4 5 8 16 32 64)

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include "apps/fleet_task.h"
#include "apps/marl_common.h"
#include "apps/run_folder.h"
#include "bench/args.h"
#include "bench/percentile.h"
#include "robots/agents/mission.h"

namespace {

using namespace coral;
using bench::median;

struct Row {
  int succeeded = 0, with_contact = 0, runs = 0;
  std::vector<double> sim_seconds, wall_seconds;
};

void add(Row& row, const robots::agents::MissionResult& r) {
  ++row.runs;
  row.succeeded += r.success ? 1 : 0;
  row.with_contact += r.contacts.empty() ? 0 : 1;
  if (r.success) row.sim_seconds.push_back(r.sim_seconds);
  row.wall_seconds.push_back(r.wall_seconds);
}

robots::agents::MissionConfig base_config(int robots, std::uint64_t seed,
                                          const robots::camera::CameraNoise& noise) {
  robots::agents::MissionConfig config;
  config.robots = robots;
  config.seed = seed;
  config.speed = 0;
  config.noise = noise;
  return config;
}

Row run_maac(int robots, int seeds, const robots::camera::CameraNoise& noise,
             const std::filesystem::path& scratch) {
  Row row;
  for (int s = 0; s < seeds; ++s) {
    const auto seed = static_cast<std::uint64_t>(s);
    const apps::RunFolder folder(scratch /
                                 ("maac-" + std::to_string(robots) + "-" + std::to_string(s)));
    auto train = [&](const char* task) {
      return apps::train_arena_team(task, robots, algos::marl::MarlMethod::kActorCritic, 5000, seed,
                                    folder.folder(apps::training_folder(task)))
          .result.policy;
    };
    const auto landmarks = train("landmarks");
    const auto stations = train("stations");
    add(row, robots::agents::run_mission(landmarks, stations, base_config(robots, seed, noise)));
  }
  return row;
}

Row run_shared(int robots, int seeds, const robots::camera::CameraNoise& noise) {
  Row row;
  const auto tasks = apps::thesis_shared_tasks("", robots);
  for (int s = 0; s < seeds; ++s) {
    auto config = base_config(robots, static_cast<std::uint64_t>(s), noise);
    config.shared = tasks;
    add(row, robots::agents::Mission(std::move(config)).run());
  }
  return row;
}

void print(const char* policy, int robots, const Row& row) {
  const auto [low, high] =
      row.sim_seconds.empty()
          ? std::pair<double, double>{0, 0}
          : std::pair<double, double>{
                *std::min_element(row.sim_seconds.begin(), row.sim_seconds.end()),
                *std::max_element(row.sim_seconds.begin(), row.sim_seconds.end())};
  std::printf("| %s | %d | %d | %d | %d | %.1f | %.1f–%.1f | %.3f |\n", policy, robots, row.runs,
              row.succeeded, row.with_contact, median(row.sim_seconds), low, high,
              median(row.wall_seconds));
  std::fflush(stdout);
}

int usage() {
  std::fprintf(stderr,
               "usage: thesis_mission_bench [--seeds K] [--noise none|low|high] [--maac-up-to N] "
               "[N...] (N: 1 … 64)\n");
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  int seeds = 20, maac_up_to = 8;
  std::string noise_name = "none";
  std::vector<int> teams;
  for (int i = 1; i < argc; ++i) {
    int n = 0;
    if (std::strcmp(argv[i], "--seeds") == 0 && i + 1 < argc) {
      if (!bench::whole_number(argv[++i], 1, 1000, seeds)) return usage();
    } else if (std::strcmp(argv[i], "--maac-up-to") == 0 && i + 1 < argc) {
      if (!bench::whole_number(argv[++i], 0, 64, maac_up_to)) return usage();
    } else if (std::strcmp(argv[i], "--noise") == 0 && i + 1 < argc) {
      noise_name = argv[++i];
      if (noise_name != "none" && noise_name != "low" && noise_name != "high") return usage();
    } else if (bench::whole_number(argv[i], 1, 64, n)) {
      teams.push_back(n);
    } else {
      return usage();
    }
  }
  if (teams.empty()) teams = {2, 4, 5, 8, 16, 32, 64};
  using robots::camera::CameraNoise;
  const CameraNoise noise = noise_name == "low"    ? CameraNoise::low()
                            : noise_name == "high" ? CameraNoise::high()
                                                   : CameraNoise::none();
  const auto scratch = std::filesystem::temp_directory_path() /
                       ("thesis_mission_bench-" + std::to_string(::getpid()));
  std::printf("thesis' mission, virtual time, camera noise %s, %d seeds per row\n\n",
              noise_name.c_str(), seeds);
  std::printf(
      "| policy | robots | missions | succeeded | with a contact | simulated s p50 | simulated s "
      "min–max | wall s p50 |\n|---|---|---|---|---|---|---|---|\n");
  for (int robots : teams) {
    if (robots <= maac_up_to) print("maac", robots, run_maac(robots, seeds, noise, scratch));
    print("shared", robots, run_shared(robots, seeds, noise));
  }
  std::filesystem::remove_all(scratch);
  return 0;
}
