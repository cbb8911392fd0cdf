#include "policy/team_policy_file.h"

#include <cmath>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "core/error.h"

namespace coral::policy {
namespace {

namespace fs = std::filesystem;

/// A fresh folder for one test's files, removed after it.
class TeamPolicyFile : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("coral_team_policy_file_" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  /// Writes a team policy for `agents` agents (weights k + 0.5 for agent k) and returns its path.
  fs::path write_team(int agents, const std::string& name) {
    std::vector<XY> goals;
    for (int k = 0; k < agents; ++k) goals.push_back({10.0 * k, 5.0});
    TeamPolicy team("maac", TeamFeatures(TeamFeatureSet::kLocal, goals, 400 * std::sqrt(2.0), 30),
                    ActionRule::kSoftmax, false);
    for (int k = 0; k < agents; ++k) {
      auto weights = team.weights()[k].weights();
      for (auto& w : weights) w = k + 0.5;
      team.weights()[k].set_weights(weights);
    }
    PolicyDocument document;
    document.kind = kTeamLinearKind;
    document.env_name = "arena";
    document.env_config = {{"agents", agents}};
    document.learner_config = {{"algo", "maac"}};
    document.body = team.to_json();
    const auto path = dir_ / name;
    write_policy_file(path, document);
    return path;
  }

  static std::string error_of(const fs::path& path, std::optional<int> expected) {
    try {
      read_team_policy_file(path, expected);
    } catch (const core::Error& e) {
      return e.what();
    }
    return "";
  }

  fs::path dir_;
};

TEST_F(TeamPolicyFile, AGoodFileGivesItsPolicy) {
  const auto path = write_team(3, "three.json");
  const auto team = read_team_policy_file(path, 3);
  EXPECT_EQ(team.num_agents(), 3);
  EXPECT_EQ(team.algo(), "maac");
  EXPECT_EQ(team.weights()[2].weights().front(), 2.5);
  EXPECT_EQ(read_team_policy_file(path, std::nullopt).num_agents(), 3);  // any team size
}

TEST_F(TeamPolicyFile, AWrongAgentCountNamesFileCountsAndRemedy) {
  const auto path = write_team(2, "two.json");
  const auto error = error_of(path, 3);
  EXPECT_NE(error.find(path.string() + ": the policy drives 2 agents, 3 expected"),
            std::string::npos)
      << error;
  EXPECT_NE(error.find("use a policy learned for 3 agents"), std::string::npos) << error;
  EXPECT_NE(error.find("or run with 2 agents"), std::string::npos) << error;
}

TEST_F(TeamPolicyFile, ACorruptFileNamesTheFile) {
  const auto path = dir_ / "corrupt.json";
  std::ofstream(path) << "{not json";
  EXPECT_NE(error_of(path, 2).find("corrupt.json"), std::string::npos);

  // A policy file whose body lost an agent's weights.
  const auto cut = write_team(2, "cut.json");
  auto json = core::read_json_file(cut);
  json["policy"]["agents"][1]["weights"].erase(0);
  core::write_json_file(cut, json);
  const auto error = error_of(cut, 2);
  EXPECT_NE(error.find("cut.json"), std::string::npos) << error;
  EXPECT_NE(error.find(".agents[1].weights has 20 numbers, expected 21"), std::string::npos)
      << error;

  EXPECT_NE(error_of(dir_ / "missing.json", 2).find("missing.json"), std::string::npos);
}

TEST_F(TeamPolicyFile, AnotherKindIsNotATeamPolicy) {
  const auto path = write_team(2, "tabular.json");
  auto json = core::read_json_file(path);
  json["kind"] = "tabular";
  core::write_json_file(path, json);
  const auto error = error_of(path, 2);
  EXPECT_NE(error.find("tabular.json: a policy of kind \"tabular\", not a team policy"),
            std::string::npos)
      << error;
  EXPECT_NE(error.find("coral arena train"), std::string::npos) << error;
}

}  // namespace
}  // namespace coral::policy
