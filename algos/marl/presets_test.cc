// The training commands' presets (algos/marl/presets.h): "paper" and "thesis" are the configs'
// own defaults, "coral" the recipe the README reports; a name that is not a preset is named.

#include "algos/marl/presets.h"

#include <gtest/gtest.h>

#include "core/error.h"

namespace coral::algos::marl {
namespace {

TEST(Presets, PaperIsTheMappoPapersSettingsAndCoralTheRecipe) {
  const MappoConfig paper = mappo_preset("paper"), defaults;
  EXPECT_EQ(paper.to_json(), defaults.to_json());
  const MappoConfig coral = mappo_preset("coral");
  EXPECT_EQ(coral.env_steps, 3'000'000);
  EXPECT_EQ(coral.envs, 32);
  EXPECT_EQ(coral.epochs, 5);
  EXPECT_TRUE(coral.time_feature);
  EXPECT_TRUE(coral.assigned_landmark);
  EXPECT_EQ(coral.actor_lr, defaults.actor_lr);  // what the recipe does not name is the paper's
  EXPECT_EQ(coral.hidden, defaults.hidden);
}

TEST(Presets, TheFleetRecipeScalesWithTheTeam) {
  using envs::fleet::Task;
  const FleetPpoConfig assigned = fleet_ppo_preset("coral", Task::kAssigned, 0);
  EXPECT_EQ(assigned.env.robots, 16);
  EXPECT_EQ(assigned.curriculum, (std::vector<int>{4, 8}));
  EXPECT_EQ(assigned.robot_steps, 24'000'000);
  EXPECT_TRUE(assigned.env.shaping && assigned.env.shield);
  EXPECT_FALSE(assigned.env.free_goals);
  EXPECT_EQ(assigned.env.goal_scale, 8);
  EXPECT_EQ(assigned.env.max_steps, 500);
  const FleetPpoConfig any = fleet_ppo_preset("coral", Task::kAny, 0);
  EXPECT_EQ(any.env.robots, 8);
  EXPECT_EQ(any.curriculum, (std::vector<int>{4}));
  EXPECT_EQ(any.robot_steps, 32'000'000);
  EXPECT_TRUE(any.env.free_goals);
  EXPECT_TRUE(fleet_ppo_preset("coral", Task::kAny, 4).curriculum.empty());
  EXPECT_EQ(fleet_ppo_preset("coral", Task::kAny, 64).curriculum, (std::vector<int>{4, 8, 16, 32}));
  EXPECT_NO_THROW(fleet_ppo_preset("coral", Task::kAny, 64).validate());
}

TEST(Presets, ThesisIsTheThesisArena) {
  const FleetPpoConfig thesis = fleet_ppo_preset("thesis", envs::fleet::Task::kAssigned, 0);
  FleetPpoConfig defaults;
  defaults.env.task = envs::fleet::Task::kAssigned;
  defaults.env.robots = 2;
  EXPECT_EQ(thesis.to_json(), defaults.to_json());
  EXPECT_EQ(fleet_ppo_preset("thesis", envs::fleet::Task::kAny, 5).env.robots, 5);
}

TEST(Presets, AnUnknownNameIsNamedWithTheAlternatives) {
  try {
    mappo_preset("thesis");
    FAIL() << "no error";
  } catch (const core::Error& e) {
    EXPECT_NE(std::string(e.what()).find("unknown preset \"thesis\""), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("paper"), std::string::npos) << e.what();
  }
  EXPECT_THROW(fleet_ppo_preset("paper", envs::fleet::Task::kAny, 2), core::Error);
}

}  // namespace
}  // namespace coral::algos::marl
