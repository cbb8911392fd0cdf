// Every MPE2 scenario against the episodes recorded from MPE2 (data/mpe/*.json in the format
// "mpe2-reference/2", tools/mpe2_episodes.py): from each recorded start and MPE2's actions (and,
// where the scenario draws during the episode, MPE2's draws), every observation (float32),
// reward, termination, truncation and the state after every step (positions, velocities,
// communication, the scenario's memory) must be the same number, bit for bit.

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <sstream>
#include <string>

#include "core/json.h"
#include "envs/mpe/reference.h"
#include "envs/mpe/registry.h"
#include "envs/mpe/testing/compare_json.h"

namespace coral::envs::mpe {
namespace {

std::vector<std::filesystem::path> recorded() {
  std::vector<std::filesystem::path> out;
  for (const auto& entry :
       std::filesystem::directory_iterator(std::string(CORAL_DATA_DIR) + "/mpe"))
    if (entry.path().extension() == ".json") out.push_back(entry.path());
  std::sort(out.begin(), out.end());
  return out;
}

// The numbers of a step that must match: MPE2's outputs and the state after it.
long compare_episode(const core::Json& ref, const core::Json& got, const std::string& file) {
  long numbers = compare_json(ref["reset_obs"], got["reset_obs"], file + " reset_obs");
  EXPECT_EQ(got["steps"].size(), ref["steps"].size()) << file;
  const auto steps = std::min(got["steps"].size(), ref["steps"].size());
  for (std::size_t t = 0; t < steps; ++t) {
    for (const char* key : {"obs", "rewards", "terminations", "truncations", "state_after"}) {
      numbers += compare_json(ref["steps"][t][key], got["steps"][t][key],
                              file + " step " + std::to_string(t + 1) + " " + key);
    }
  }
  return numbers;
}

TEST(AllScenarios, EveryRecordedEpisodeIsReproducedNumberForNumber) {
  std::map<std::string, int> files_of;
  long total = 0;
  for (const auto& path : recorded()) {
    const core::Json ref = core::read_json_file(path.string());
    const std::string file = path.filename().string();
    if (ref.value("format", "") != "mpe2-reference/2") continue;  // mpe_test's Replay reads them
    ++files_of[ref["env"].get<std::string>()];
    SCOPED_TRACE(file);
    core::Json got;
    try {
      got = replay_reference(ref, file);
    } catch (const std::exception& e) {
      ADD_FAILURE() << file << ": " << e.what();
      continue;
    }
    const long numbers = compare_episode(ref, got, file);
    EXPECT_GT(numbers, 0) << file;
    total += numbers;
  }
  std::cout << "compared " << total << " numbers of " << files_of.size() << " scenarios\n";
  for (const auto& name : scenario_names())
    EXPECT_GE(files_of[name], 3) << name << ": discrete, continuous and wide continuous episodes";
}

}  // namespace
}  // namespace coral::envs::mpe
