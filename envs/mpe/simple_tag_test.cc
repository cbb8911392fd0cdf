// simple_tag_v3 by hand: options, observation sizes and layout, the rewards of a catch and of the
// out-of-area penalty, the curriculum's prey speed (also after a given start), termination.

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "core/json.h"
#include "envs/mpe/env.h"
#include "envs/mpe/registry.h"
#include "envs/mpe/simple_tag.h"
#include "envs/mpe/testing/scenario_checks.h"

namespace coral::envs::mpe {
namespace {

std::string error_of(const core::Json& options) { return option_error("simple_tag_v3", options); }

TEST(SimpleTag, OptionErrorsNameTheOption) {
  EXPECT_NE(error_of({{"num_good", -1}}).find("num_good"), std::string::npos);
  EXPECT_NE(error_of({{"num_adversaries", 1.5}}).find("num_adversaries"), std::string::npos);
  EXPECT_NE(error_of({{"num_agent_neighbors", 0}}).find("num_agent_neighbors"), std::string::npos);
  EXPECT_NE(error_of({{"num_landmark_neighbors", "2"}}).find("num_landmark_neighbors"),
            std::string::npos);
  EXPECT_NE(error_of({{"curriculum", 1}}).find("curriculum"), std::string::npos);
  EXPECT_NE(error_of({{"N", 3}}).find("no option N"), std::string::npos);
  EXPECT_NE(error_of({{"num_good", 0}, {"num_adversaries", 0}}).find("num_good"),
            std::string::npos);
  // MPE2's full signature is accepted, nulls included.
  EXPECT_EQ(error_of({{"num_good", 1},
                      {"num_adversaries", 3},
                      {"num_obstacles", 2},
                      {"max_cycles", 25},
                      {"continuous_actions", false},
                      {"dynamic_rescaling", false},
                      {"benchmark_data", false},
                      {"curriculum", false},
                      {"terminate_on_success", false},
                      {"num_agent_neighbors", nullptr},
                      {"num_landmark_neighbors", nullptr}}),
            "");
}

TEST(SimpleTag, AgentsAndObservationSizesAreMpe2s) {
  const auto tag = make_scenario("simple_tag_v3", core::Json::object());
  ASSERT_EQ(tag->agents(), 4);
  EXPECT_EQ(tag->agent_name(0), "adversary_0");
  EXPECT_EQ(tag->agent_name(2), "adversary_2");
  EXPECT_EQ(tag->agent_name(3), "agent_0");
  // MPE2's docstring: (16) for the predators (they see the prey's velocity), (14) for the prey.
  for (int i = 0; i < 3; ++i) EXPECT_EQ(tag->observation_size(i), 16);
  EXPECT_EQ(tag->observation_size(3), 14);
  EXPECT_EQ(tag->world().entities.size(), 6u);
  EXPECT_EQ(tag->world().entities[0].size, 0.075);
  EXPECT_EQ(tag->world().entities[3].max_speed, 1.3);
  EXPECT_EQ(tag->world().entities[4].size, 0.2);
  EXPECT_TRUE(tag->memory().empty());
  EXPECT_EQ(tag->stages(), 1);
  // Partial observability: k_l obstacle slots, k_a agent slots and k_a velocity slots for all.
  const auto po = make_scenario("simple_tag_v3", {{"num_good", 2},
                                                  {"num_adversaries", 4},
                                                  {"num_obstacles", 3},
                                                  {"num_agent_neighbors", 3},
                                                  {"num_landmark_neighbors", 1}});
  for (int i = 0; i < 6; ++i) EXPECT_EQ(po->observation_size(i), 4 + 2 + 6 + 6) << i;
  EXPECT_EQ(make_scenario("simple_tag_v3", {{"curriculum", true}})->stages(), 3);
}

// Prey at (0.95, −1.2) touched by predator 0 (0.1 away < 0.125) and not by predator 1:
// the prey gets −10 − (0.95 − 0.9)·10 − min(exp(2·1.2 − 2), 10); every predator +10.
TEST(SimpleTag, ACatchAndTheBoundPenaltyByHand) {
  TagConfig config;
  config.adversaries = 2;
  config.obstacles = 1;
  Env env(simple_tag(config));
  const std::vector<Vec2> pos = {{0.95, -1.1}, {-0.5, 0.5}, {0.95, -1.2}},
                          vel = {{0, 0}, {0, 0}, {0, 0}}, obstacles = {{0.0, 0.0}};
  env.set_state(pos, vel, obstacles);
  env.step(std::vector<int>{0, 0, 0});
  // Positions integrate the old (zero) velocity: still where they were.
  ASSERT_EQ(env.position(2).x, 0.95);
  const double want = -10.0 - (0.95 - 0.9) * 10 - std::exp(2 * 1.2 - 2);
  EXPECT_EQ(env.rewards()[2], want);
  EXPECT_NEAR(env.rewards()[2], -10.0 - 0.5 - 1.4918246976412703, 1e-12);
  EXPECT_EQ(env.rewards()[0], 10.0);
  EXPECT_EQ(env.rewards()[1], 10.0);
  EXPECT_EQ(env.collisions(0), 1);
  EXPECT_EQ(env.collisions(1), 0);
  EXPECT_EQ(env.collisions(2), 0);
  EXPECT_FALSE(env.terminated());  // terminate_on_success is off
  // Far outside the penalty is capped at 10 per coordinate; inside 0.9 it is 0.
  EXPECT_EQ(tag_bound(3.0), 10.0);
  EXPECT_EQ(tag_bound(0.8999), 0.0);
  EXPECT_EQ(tag_bound(1.0), 1.0);
}

TEST(SimpleTag, TerminatesWhenEveryPreyIsCaught) {
  TagConfig config;
  config.good = 2;
  config.adversaries = 1;
  config.obstacles = 0;
  config.terminate_on_success = true;
  Env env(simple_tag(config));
  const std::vector<Vec2> vel = {{0, 0}, {0, 0}, {0, 0}}, none;
  // The predator touches prey 0 (0.12 < 0.125) and prey 1 (0.1 away the other way).
  env.set_state(std::vector<Vec2>{{0.0, 0.0}, {0.12, 0.0}, {-0.1, 0.0}}, vel, none);
  env.step(std::vector<int>{0, 0, 0});
  EXPECT_TRUE(env.terminated());
  EXPECT_EQ(env.rewards()[0], 20.0);
  EXPECT_EQ(env.collisions(0), 2);
  env.set_state(std::vector<Vec2>{{0.0, 0.0}, {0.12, 0.0}, {-0.5, 0.0}}, vel, none);
  env.step(std::vector<int>{0, 0, 0});
  EXPECT_FALSE(env.terminated());
  EXPECT_EQ(env.rewards()[0], 10.0);
}

// Stage 1 of the curriculum: the prey's accel 4·0.75 = 3 and max speed 1.3·0.75, at a reset
// and at a given start alike; the predators keep theirs.
TEST(SimpleTag, TheCurriculumSetsThePreysSpeedAtEveryStart) {
  TagConfig config;
  config.curriculum = true;
  Env env(simple_tag(config));
  env.set_curriculum_stage(1);
  env.reset(7);
  EXPECT_EQ(env.world().accel(0, 3), 3.0);
  EXPECT_EQ(env.world().max_speed(0, 3), 1.3 * 0.75);
  EXPECT_EQ(env.world().accel(0, 0), 3.0);
  EXPECT_EQ(env.world().max_speed(0, 0), 1.0);
  env.set_curriculum_stage(0);
  const std::vector<Vec2> pos = {{-0.5, 0}, {-0.5, 0.5}, {-0.5, -0.5}, {0.5, 0}},
                          vel = {{0, 0}, {0, 0}, {0, 0}, {0.0, 0.6}},
                          obstacles = {{0, 0.8}, {0, -0.8}};
  env.set_state(pos, vel, obstacles);
  EXPECT_EQ(env.world().max_speed(0, 3), 0.65);
  env.step(std::vector<int>{0, 0, 0, 2});  // the prey pushes +x with accel 2
  EXPECT_EQ(env.action_force(3).x, 2.0);
  EXPECT_EQ(env.action_force(0).x, 0.0);
  // v = (0, 0.6·0.75) + (2·0.1, 0) = (0.2, 0.45), speed 0.492… < 0.65: not clamped.
  EXPECT_EQ(env.velocity(3).x, 2.0 * 0.1);
  EXPECT_EQ(env.velocity(3).y, 0.6 * 0.75);
  env.set_curriculum_stage(2);
  env.set_state(pos, vel, obstacles);
  EXPECT_EQ(env.world().accel(0, 3), 4.0);
  EXPECT_EQ(env.world().max_speed(0, 3), 1.3);
  env.set_curriculum_stage(9);  // clamped to the last stage, as MPE2's set_curriculum_stage
  EXPECT_EQ(env.curriculum_stage(), 2);
}

// Full observability: [v, p, obstacles − p, others − p, the prey's velocities].
// Partial (k_a = 2): the two nearest others, a predator's velocity slot zero.
TEST(SimpleTag, ObservationLayout) {
  TagConfig config;
  config.good = 2;
  config.adversaries = 1;
  config.obstacles = 1;
  const std::vector<Vec2> pos = {{0.5, 0.0}, {0.0, 0.0}, {0.25, 0.0}},
                          vel = {{1.0, 0.0}, {0.0, 2.0}, {0.0, 3.0}}, obstacles = {{0.0, 0.75}};
  Env full(simple_tag(config));
  full.set_state(pos, vel, obstacles);
  EXPECT_EQ(observation(full, 0),
            (std::vector<float>{1, 0, 0.5, 0, -0.5, 0.75, -0.5, 0, -0.25, 0, 0, 2, 0, 3}));
  EXPECT_EQ(observation(full, 1), (std::vector<float>{0, 2, 0, 0, 0, 0.75, 0.5, 0, 0.25, 0, 0, 3}));
  config.agent_neighbors = 2;
  config.landmark_neighbors = 2;
  Env po(simple_tag(config));
  po.set_state(pos, vel, obstacles);
  // Prey 0 (agent 1): prey 1 is nearer (0.25) than the predator (0.5); one obstacle, padded.
  EXPECT_EQ(observation(po, 1),
            (std::vector<float>{0, 2, 0, 0, 0, 0.75, 0, 0, 0.25, 0, 0.5, 0, 0, 3, 0, 0}));
  config.agent_neighbors = 3;  // more than there are: zero slots
  Env padded(simple_tag(config));
  padded.set_state(pos, vel, obstacles);
  EXPECT_EQ(observation(padded, 0),
            (std::vector<float>{1,    0, 0.5, 0, -0.5, 0.75, 0, 0, -0.25, 0,
                                -0.5, 0, 0,   0, 0,    3,    0, 2, 0,     0}));
}

}  // namespace
}  // namespace coral::envs::mpe
