// simple_world_comm_v3 by hand: options, agents and spaces, who sees whom through the forests,
// the rewards of a catch, a meal and the out-of-area penalty; and every recorded episode.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "core/json.h"
#include "envs/mpe/env.h"
#include "envs/mpe/registry.h"
#include "envs/mpe/simple_world_comm.h"
#include "envs/mpe/testing/scenario_checks.h"

namespace coral::envs::mpe {
namespace {

std::string error_of(const core::Json& options) {
  return option_error("simple_world_comm_v3", options);
}

TEST(SimpleWorldComm, OptionErrorsNameTheOption) {
  EXPECT_NE(error_of({{"num_good", 0}}).find("num_good"), std::string::npos);
  EXPECT_NE(error_of({{"num_food", 0}}).find("num_food"), std::string::npos);
  EXPECT_NE(error_of({{"num_forests", -1}}).find("num_forests"), std::string::npos);
  EXPECT_NE(error_of({{"num_obstacles", true}}).find("num_obstacles"), std::string::npos);
  EXPECT_NE(error_of({{"curriculum", true}}).find("no option curriculum"), std::string::npos);
  EXPECT_EQ(error_of({{"num_good", 2},
                      {"num_adversaries", 4},
                      {"num_obstacles", 1},
                      {"num_food", 2},
                      {"max_cycles", 25},
                      {"num_forests", 2},
                      {"continuous_actions", false},
                      {"dynamic_rescaling", false},
                      {"benchmark_data", false}}),
            "");
}

TEST(SimpleWorldComm, AgentsSpacesAndObservationSizesAreMpe2s) {
  const auto wc = make_scenario("simple_world_comm_v3", core::Json::object());
  ASSERT_EQ(wc->agents(), 6);
  const char* names[] = {"leadadversary_0", "adversary_0", "adversary_1",
                         "adversary_2",     "agent_0",     "agent_1"};
  for (int i = 0; i < 6; ++i) EXPECT_EQ(wc->agent_name(i), names[i]);
  // MPE2's docstring: (34) for the predators, (28) for the prey.
  for (int i = 0; i < 4; ++i) EXPECT_EQ(wc->observation_size(i), 34) << i;
  for (int i = 4; i < 6; ++i) EXPECT_EQ(wc->observation_size(i), 28) << i;
  // Landmarks: 1 obstacle (collides), 2 food, 2 forests (do not).
  const auto& entities = wc->world().entities;
  ASSERT_EQ(entities.size(), 11u);
  EXPECT_TRUE(entities[6].collide);
  EXPECT_EQ(entities[7].size, 0.03);
  EXPECT_FALSE(entities[8].collide);
  EXPECT_EQ(entities[9].size, 0.3);
  EXPECT_FALSE(entities[10].collide);
  EXPECT_EQ(entities[4].size, 0.045);
  EXPECT_TRUE(wc->memory().empty());
  EXPECT_EQ(wc->stages(), 1);
  // The leader speaks: Discrete(5 × 4) or Box(5 + 4); the others move only.
  Worlds worlds(wc->world(), 1);
  EXPECT_EQ(worlds.discrete_actions(0), 20);
  EXPECT_EQ(worlds.action_width(0), 9);
  EXPECT_EQ(worlds.discrete_actions(1), 5);
  EXPECT_EQ(worlds.discrete_actions(5), 5);
  // No predators: agent 0 is still the speaking leader.
  const auto alone = make_scenario("simple_world_comm_v3", {{"num_adversaries", 0}});
  EXPECT_EQ(alone->agent_name(0), "leadadversary_0");
  EXPECT_EQ(alone->agent_name(1), "agent_1");
  EXPECT_EQ(alone->observation_size(0), 4 + 10 + 2 + 2 + 2 + 4);
  EXPECT_EQ(alone->observation_size(1), 4 + 10 + 2 + 2 + 2);
}

// Leader 0 at (0, 0), predator 1 and prey 2 inside the forest at (0.5, 0.5), prey 3 outside at
// (−0.5, −0.5); one food at (−0.5, 0). The predator sees only prey 2 (their forest), prey 3
// only the leader (neither in a forest), the leader everyone; the leader's words reach the
// predators' observations.
TEST(SimpleWorldComm, ForestsHideAgentsExactlyAsMpe2) {
  WorldCommConfig config;
  config.adversaries = 2;
  config.good = 2;
  config.obstacles = 0;
  config.food = 1;
  config.forests = 1;
  Env env(simple_world_comm(config));
  const std::vector<Vec2> pos = {{0, 0}, {0.5, 0.5}, {0.75, 0.5}, {-0.5, -0.5}},
                          vel = {{0, 0}, {0, 0}, {0.125, 0}, {0, 0.25}},
                          landmarks = {{-0.5, 0}, {0.5, 0.5}};
  const std::vector<double> comm = {0, 0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0};
  StartState state;
  state.agent_pos = pos;
  state.agent_vel = vel;
  state.other_pos = landmarks;
  state.agent_c = comm;
  env.set_state(state);
  // [v, p, food, forest, others' positions, prey's velocities, in forest, the leader's words]
  EXPECT_EQ(observation(env, 0),
            (std::vector<float>{0,    0,    0,     0, -0.5, 0,    0.5, 0.5, 0.5, 0.5, 0.75, 0.5,
                                -0.5, -0.5, 0.125, 0, 0,    0.25, -1,  0,   0,   1,   0}));
  EXPECT_EQ(observation(env, 1),
            (std::vector<float>{0, 0, 0.5,   0.5, -1, -0.5, 0, 0, 0, 0, 0.25, 0,
                                0, 0, 0.125, 0,   0,  0,    1, 0, 0, 1, 0}));
  // A prey: [v, p, food, forest, others' positions, in forest, the other prey's velocity]
  EXPECT_EQ(observation(env, 2), (std::vector<float>{0.125, 0, 0.75, 0.5, -1.25, -0.5, -0.25, 0, 0,
                                                     0, -0.25, 0, 0, 0, 1, 0, 0}));
  EXPECT_EQ(observation(env, 3), (std::vector<float>{0, 0.25, -0.5, -0.5, 0, 0.5, 1, 1, 0.5, 0.5, 0,
                                                     0, 0, 0, -1, 0, 0}));
}

// Leader at (0.95, 0), the prey 0.1 above it (touching: < 0.075 + 0.045) and 0.05 below a food
// (touching: < 0.045 + 0.03), no forest. Prey: −5 − 2·(0.95 − 0.9)·10 + 2 − 0.05·0.05; leader:
// −0.1·0.1 + 5.
TEST(SimpleWorldComm, RewardsByHand) {
  WorldCommConfig config;
  config.adversaries = 1;
  config.good = 1;
  config.obstacles = 0;
  config.food = 2;
  config.forests = 0;
  Env env(simple_world_comm(config));
  const std::vector<Vec2> pos = {{0.95, 0.0}, {0.95, 0.1}}, vel = {{0, 0}, {0, 0}},
                          food = {{0.95, 0.15}, {-0.5, 0.5}};
  env.set_state(pos, vel, food);
  env.step(std::vector<int>{15, 0});  // the leader says word 3 and stays
  ASSERT_EQ(env.position(1).y, 0.1);
  const double to_food = std::sqrt((0.15 - 0.1) * (0.15 - 0.1));
  const double prey = -5.0 - 2 * ((0.95 - 0.9) * 10) + 2 - 0.05 * to_food;
  EXPECT_EQ(env.rewards()[1], prey);
  EXPECT_NEAR(env.rewards()[1], -5.0 - 1.0 + 2.0 - 0.0025, 1e-12);
  const double leader = 0.0 - 0.1 * std::sqrt(0.1 * 0.1) + 5;
  EXPECT_EQ(env.rewards()[0], leader);
  EXPECT_NEAR(env.rewards()[0], 4.99, 1e-12);
  EXPECT_EQ(env.collisions(0), 1);
  EXPECT_EQ(env.collisions(1), 0);
  const double* c = env.world().comm(0, 0);
  EXPECT_EQ(std::vector<double>(c, c + 4), (std::vector<double>{0, 0, 0, 1}));
  // Beyond |x| = 1 the penalty is 2·exp(2x − 2), capped at 2·10.
  env.set_state(std::vector<Vec2>{{-0.5, -0.5}, {1.25, 3.0}}, vel, food);
  env.step(std::vector<int>{0, 0});
  const double far = std::sqrt((-0.5 - 1.25) * (-0.5 - 1.25) + (0.5 - 3.0) * (0.5 - 3.0));
  const double near = std::sqrt((0.95 - 1.25) * (0.95 - 1.25) + (0.15 - 3.0) * (0.15 - 3.0));
  EXPECT_EQ(env.rewards()[1],
            0.0 - 2 * std::exp(2 * 1.25 - 2) - 2 * 10.0 - 0.05 * std::min(near, far));
}

}  // namespace
}  // namespace coral::envs::mpe
