#pragma once
/// \file
/// Helpers shared by the multi-agent commands (`coral marl ...`, `coral arena ...`, `coral plot`):
/// run folders, blocks.csv, the printed Fig 3.2 table and its picture.

#include <filesystem>
#include <iosfwd>
#include <string>
#include <utility>
#include <vector>

#include "algos/marl/marl.h"
#include "envs/coverage/coverage_world.h"
#include "policy/team_policy.h"

namespace coral::apps {

/// Writes a run folder: config.json, metrics.csv (episode,steps,return,outcome), policy.json
/// (kind "team-linear"), summary.json.
void write_marl_run_folder(const std::filesystem::path& dir, const std::string& command,
                           const algos::marl::MarlConfig& config, const envs::CoverageConfig& env,
                           const algos::marl::MarlResult& result, double seconds);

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
