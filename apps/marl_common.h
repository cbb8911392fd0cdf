#pragma once
/// \file
/// Helpers shared by the multi-agent commands (`coral marl ...`, `coral arena ...`, `coral demo`,
/// `coral plot`): the methods, training a team in the arena, run folders, blocks.csv, the printed
/// Fig 3.2 table and its picture.

#include <filesystem>
#include <iosfwd>
#include <string>
#include <utility>
#include <vector>

#include "algos/marl/marl.h"
#include "apps/registry.h"
#include "apps/run_folder.h"
#include "envs/coverage/coverage_world.h"
#include "policy/team_policy.h"

namespace coral::apps {

/// The multi-agent methods by their --algo names: cq, hq, maac.
const Registry<algos::marl::MarlMethod>& marl_methods();

/// Writes a run folder: config.json, metrics.csv (episode,steps,return,outcome), policy.json
/// (kind "team-linear"), summary.json.
void write_marl_run_folder(const RunFolder& folder, const std::string& command,
                           const algos::marl::MarlConfig& config, const envs::CoverageConfig& env,
                           const algos::marl::MarlResult& result, double seconds);

/// A team trained in the benchmark arena, and how its policy does from 200 random starts.
struct ArenaTraining {
  envs::CoverageConfig env;
  algos::marl::MarlConfig config;
  algos::marl::MarlResult result;
  double seconds = 0.0;  ///< wall time of the training
  algos::marl::TeamEvaluation evaluation;
};

/// The run folder of a task's training inside a command's folder: "train-TASK".
inline std::string training_folder(const std::string& task) { return "train-" + task; }

/// `coral arena train` and the demo's training: `method` learns the arena task `task`
/// ("landmarks" or "stations") for `robots` robots (SPEC §4: γ = 1; the thesis' bearings features
/// for two robots, the local ones otherwise), writes the run folder `folder` (command "arena
/// train") and evaluates the policy from 200 random starts (seed + 1, sampling the softmax).
/// Throws CLI::ValidationError for centralized Q with more than two robots.
ArenaTraining train_arena_team(const std::string& task, int robots, algos::marl::MarlMethod method,
                               int episodes, std::uint64_t seed, const RunFolder& folder);

/// blocks.csv: block,mean,std,success_rate.
void write_blocks_csv(const std::filesystem::path& path,
                      const std::vector<algos::marl::BlockStats>& blocks);

/// Reads a blocks.csv; throws `core::Error` naming the file and line when malformed.
std::vector<algos::marl::BlockStats> read_blocks_csv(const std::filesystem::path& path);

/// The Fig 3.2 table: episodes, mean ± std, success.
void print_blocks(std::ostream& out, const std::vector<algos::marl::BlockStats>& blocks);

/// Fig 3.2: one curve (mean ± std per block of 200 episodes) per named method.
void draw_fig_3_2(
    const std::filesystem::path& path,
    const std::vector<std::pair<std::string, std::vector<algos::marl::BlockStats>>>& curves,
    int agents);

}  // namespace coral::apps
