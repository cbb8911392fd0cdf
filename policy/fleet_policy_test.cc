// The fleet policy on the platform's side: its observation computed by hand, the shield's rule,
// the move of each action, and policy files whose env is not a fleet's assigned task named. (Its
// equality with the fleet arena's own observation is tested in algos/marl/fleet_ppo_test.cc.)

#include "policy/fleet_policy.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "core/error.h"

namespace coral::policy {
namespace {

core::Json env_config() {
  return {{"task", "assigned"},
          {"robots", 8},
          {"side", 400},
          {"move", 4},
          {"neighbours", 2},
          {"neighbour_scale", 40.0},
          {"goal_scale", 8.0},
          {"goal_spacing", 24},
          {"success_distance", 5.0},
          {"collision_distance", 10.0},
          {"shield", true}};
}

TEST(FleetPolicy, TheObservationByHand) {
  const auto spec = FleetObservationSpec::from_env_config(env_config(), "f.json");
  ASSERT_EQ(spec.observation_size(), 2 + 2 + 2 + 3 * 2);
  EXPECT_TRUE(spec.shield);
  std::vector<float> out(static_cast<std::size_t>(spec.observation_size()));
  std::vector<int> scratch;
  // Self at (100, 200), goal at (104, 180); others at (150, 200) (50 away), (90, 190) (14.1),
  // (300, 300) (far).
  const std::vector<XY> others = {{150, 200}, {90, 190}, {300, 300}};
  fleet_observation(spec, {100, 200}, {104, 180}, others, out, scratch);
  const std::vector<float> expected = {
      100.0f / 400, 200.0f / 400,        // own position ÷ side
      4.0f / 400,   -20.0f / 400,        // goal ÷ side
      0.5f,         -1.0f,               // goal ÷ 8, clipped
      -10.0f / 40,  -10.0f / 40,  1.0f,  // the nearest other, ÷ 40
      1.0f,         0.0f,         1.0f,  // the next: 50 / 40 clipped to 1
  };
  ASSERT_EQ(out.size(), expected.size());
  for (std::size_t i = 0; i < out.size(); ++i) EXPECT_FLOAT_EQ(out[i], expected[i]) << i;
  // Fewer others than k: the missing slots are zeros.
  fleet_observation(spec, {100, 200}, {104, 180}, std::vector<XY>{{90, 190}}, out, scratch);
  EXPECT_FLOAT_EQ(out[6], -0.25f);
  for (std::size_t i = 9; i < 12; ++i) EXPECT_EQ(out[i], 0.0f);
  // Equal distances: the lower index first.
  fleet_observation(spec, {100, 200}, {104, 180}, std::vector<XY>{{110, 200}, {90, 200}}, out,
                    scratch);
  EXPECT_FLOAT_EQ(out[6], 0.25f);
  EXPECT_FLOAT_EQ(out[9], -0.25f);
}

TEST(FleetPolicy, MovesAndTheShield) {
  const auto spec = FleetObservationSpec::from_env_config(env_config(), "f.json");
  EXPECT_DOUBLE_EQ(fleet_move(spec, {10, 20}, 0).x, 14);
  EXPECT_DOUBLE_EQ(fleet_move(spec, {10, 20}, 1).y, 24);
  EXPECT_DOUBLE_EQ(fleet_move(spec, {10, 20}, 2).x, 6);
  EXPECT_DOUBLE_EQ(fleet_move(spec, {10, 20}, 3).y, 16);
  EXPECT_DOUBLE_EQ(fleet_move(spec, {10, 20}, 4).x, 10);
  const std::vector<XY> other = {{30, 20}};  // 20 to the right
  // Moving right ends 16 away: allowed at clearance 14, barred at 18.
  EXPECT_TRUE(shield_allows(spec, {10, 20}, 0, other, 14));
  EXPECT_FALSE(shield_allows(spec, {10, 20}, 0, other, 18));
  // Moving away ends 24 away; staying is always allowed.
  EXPECT_TRUE(shield_allows(spec, {10, 20}, 2, other, 18));
  EXPECT_TRUE(shield_allows(spec, {10, 20}, 4, std::vector<XY>{{10, 20}}, 18));
}

TEST(FleetPolicy, ADetourLeadsAroundRobotsStandingInTheWay) {
  const auto spec = FleetObservationSpec::from_env_config(env_config(), "f.json");
  // A robot at (293, 105) whose goal (253, 107) lies behind two robots standing at (285, 117)
  // and (298, 89): the straight moves left and down are barred at clearance 14.
  const XY self{293, 105}, goal{253, 107};
  const std::vector<XY> standing = {{285, 117}, {298, 89}};
  EXPECT_FALSE(shield_allows(spec, self, 2, standing, 14));
  EXPECT_FALSE(shield_allows(spec, self, 3, standing, 14));
  const auto detour = fleet_detour(spec, self, goal, standing, 14, 15);
  ASSERT_FALSE(detour.empty());
  XY at = self;
  for (int a : detour) {
    ASSERT_TRUE(shield_allows(spec, at, a, standing, 14)) << "a barred move";
    at = fleet_move(spec, at, a);
  }
  EXPECT_LT(std::hypot(at.x - goal.x, at.y - goal.y),
            std::hypot(self.x - goal.x, self.y - goal.y) - 4);
  // Walled in on every side: no detour.
  const std::vector<XY> walls = {{305, 105}, {281, 105}, {293, 117}, {293, 93}};
  EXPECT_TRUE(fleet_detour(spec, self, goal, walls, 14, 15).empty());
  // Nothing nearer than where it is (at the goal already): none either.
  EXPECT_TRUE(fleet_detour(spec, goal, goal, standing, 14, 15).empty());
}

TEST(FleetPolicy, FilesThatAreNotAFleetsAssignedTaskAreNamed) {
  auto message = [](const core::Json& config) {
    try {
      FleetObservationSpec::from_env_config(config, "fleet.json");
    } catch (const core::Error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  auto any = env_config();
  any["task"] = "any";
  EXPECT_NE(message(any).find("fleet.json: env.config.task is \"any\""), std::string::npos);
  auto no_side = env_config();
  no_side.erase("side");
  EXPECT_NE(message(no_side).find("side"), std::string::npos) << message(no_side);
  auto negative = env_config();
  negative["move"] = -4;
  EXPECT_NE(message(negative).find("move"), std::string::npos);

  // A network whose input does not match the observation.
  PolicyDocument document;
  document.kind = kSharedActorKind;
  document.env_name = kFleetArenaEnv;
  document.env_config = env_config();
  document.source = "fleet.json";
  document.body =
      SharedActorPolicy(Mlp({5, 5}, Activation::kIdentity), SharedActorPolicy::Rule::kGreedy)
          .to_json();
  try {
    read_fleet_policy(document);
    ADD_FAILURE() << "no error";
  } catch (const core::Error& e) {
    EXPECT_NE(std::string(e.what()).find("fleet.json: fleet policy: the network reads 5"),
              std::string::npos)
        << e.what();
  }
  document.env_name = "simple_spread_v3";
  EXPECT_THROW(read_fleet_policy(document), core::Error);
  // The right sizes act.
  document.env_name = kFleetArenaEnv;
  document.body =
      SharedActorPolicy(Mlp({12, 5}, Activation::kIdentity), SharedActorPolicy::Rule::kGreedy)
          .to_json();
  auto policy = read_fleet_policy(document);
  core::Rng rng(1);
  const int action = policy.act({100, 100}, {120, 100}, std::vector<XY>{{50, 50}}, rng);
  EXPECT_GE(action, 0);
  EXPECT_LT(action, 5);
}

}  // namespace
}  // namespace coral::policy
