// simple_reference_v3's own checks beside the replays of MPE2's episodes (scenarios_test.cc): its
// options, agents and action spaces, observations and rewards computed by hand (local_ratio,
// Python's sum from the integer 0), its memory, and its own recorded episodes replayed number
// for number.

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/json.h"
#include "envs/mpe/env.h"
#include "envs/mpe/registry.h"
#include "envs/mpe/simple_reference.h"
#include "envs/mpe/testing/scenario_checks.h"

namespace coral::envs::mpe {
namespace {

std::string error_of(const core::Json& options) {
  return option_error("simple_reference_v3", options);
}

TEST(SimpleReference, OptionsAreMpe2sAndErrorsNameTheOption) {
  const auto s = make_scenario("simple_reference", core::Json::object());
  EXPECT_EQ(s->name(), "simple_reference_v3");
  EXPECT_EQ(s->max_cycles(), 25);
  EXPECT_FALSE(s->continuous_actions());
  EXPECT_EQ(dynamic_cast<const ReferenceScenario&>(*s).config().local_ratio, 0.5);
  const auto t = make_scenario("simple_reference_v3", core::Json{{"local_ratio", 0.25},
                                                                 {"max_cycles", 7},
                                                                 {"continuous_actions", true},
                                                                 {"dynamic_rescaling", true},
                                                                 {"benchmark_data", true}});
  EXPECT_EQ(t->max_cycles(), 7);
  EXPECT_TRUE(t->continuous_actions());
  EXPECT_EQ(dynamic_cast<const ReferenceScenario&>(*t).config().local_ratio, 0.25);
  for (const double bad : {-0.1, 1.5}) {
    const std::string e = error_of({{"local_ratio", bad}});
    EXPECT_NE(e.find("local_ratio"), std::string::npos) << e;
  }
  EXPECT_NE(error_of({{"local_ratio", "half"}}).find("local_ratio"), std::string::npos);
  EXPECT_NE(error_of({{"N", 2}}).find("N"), std::string::npos);
  EXPECT_NE(error_of({{"max_cycles", 0}}).find("max_cycles"), std::string::npos);
  EXPECT_THROW(simple_reference({1.01, 25, false}), core::Error);
}

TEST(SimpleReference, AgentsActionsAndObservationSizesAreMpe2s) {
  const auto s = simple_reference();
  ASSERT_EQ(s->agents(), 2);
  EXPECT_EQ(s->agent_name(0), "agent_0");
  EXPECT_EQ(s->agent_name(1), "agent_1");
  EXPECT_EQ(s->observation_size(), 21);
  EXPECT_EQ(s->observation_total(), 42);
  const auto& w = s->world();
  ASSERT_EQ(w.entities.size(), 5u);
  EXPECT_EQ(w.dim_c, 10);
  for (int m = 0; m < 2; ++m) {
    EXPECT_TRUE(w.entities[m].movable);
    EXPECT_FALSE(w.entities[m].silent);
    EXPECT_EQ(w.entities[m].accel, 5.0);
    EXPECT_EQ(w.entities[m].max_speed, 0.0);
  }
  for (const auto& entity : w.entities) {
    EXPECT_FALSE(entity.collide);
    EXPECT_EQ(entity.size, 0.05);
  }
  const Worlds worlds(w, 1);
  for (int i = 0; i < 2; ++i) {
    EXPECT_EQ(worlds.discrete_actions(i), 50);  // 5 movements × 10 words
    EXPECT_EQ(worlds.action_width(i), 15);
  }
}

TEST(SimpleReference, MemoryIsEachAgentsGoalDrawnIndependently) {
  const auto s = simple_reference();
  const auto fields = s->memory();
  ASSERT_EQ(fields.size(), 1u);
  EXPECT_EQ(fields[0].name, "goal");
  EXPECT_TRUE(fields[0].integer);
  EXPECT_EQ(fields[0].offset, 0);
  EXPECT_EQ(fields[0].count, 2);
  int pairs[3][3] = {};
  Worlds worlds(s->world(), 1);
  for (std::uint64_t seed = 0; seed < 300; ++seed) {
    core::Rng rng(seed);
    worlds.clear(0);
    s->reset(worlds, 0, rng);
    const int a = worlds.ints(0)[0], b = worlds.ints(0)[1];
    ASSERT_TRUE(a >= 0 && a < 3 && b >= 0 && b < 3) << a << " " << b;
    ++pairs[a][b];
  }
  for (const auto& row : pairs)
    for (const int n : row) EXPECT_GT(n, 10);
}

// Agent 0 at the origin, agent 1 at (2, 4); landmarks (1, 0), (0, 1), (−1, 0); goals: agent 0's
// landmark 2, agent 1's landmark 1. r_0 = −|p_1 − l_2| = −|(3, 4)| = −5, r_1 = −|p_0 − l_1| = −1,
// global (−5 − 1) / 2 = −3: with λ = 0.5 the rewards are −4 and −2, with λ = 0.25 −3.5 and −2.5.
// Agent 0 says word 7 without moving (action 35), agent 1 says word 0 moving +y (action 4).
TEST(SimpleReference, ObservationsAndRewardsComputedByHand) {
  const std::vector<Vec2> pos = {{0.0, 0.0}, {2.0, 4.0}}, vel = {{0, 0}, {0, 0}},
                          landmarks = {{1.0, 0.0}, {0.0, 1.0}, {-1.0, 0.0}};
  const std::vector<int> goals = {2, 1};
  StartState start;
  start.agent_pos = pos;
  start.agent_vel = vel;
  start.other_pos = landmarks;
  start.ints = goals;
  Env env(simple_reference());
  env.set_state(start);
  env.step(std::vector<int>{35, 4});
  EXPECT_EQ(env.rewards()[0], -4.0);
  EXPECT_EQ(env.rewards()[1], -2.0);
  std::vector<float> o0(21), o1(21);
  env.observe(0, o0);
  env.observe(1, o1);
  const std::vector<float> want0 = {0, 0, 1, 0, 0, 1, -1, 0, 0.25f, 0.25f, 0.75f,
                                    1, 0, 0, 0, 0, 0, 0,  0, 0,     0};
  const std::vector<float> want1 = {0, 0.5f, -1, -4, -2, -3, -3, -4, 0.25f, 0.75f, 0.25f,
                                    0, 0,    0,  0,  0,  0,  0,  1,  0,     0};
  EXPECT_EQ(o0, want0);
  EXPECT_EQ(o1, want1);
  Env quarter(simple_reference({0.25, 25, false}));
  quarter.set_state(start);
  quarter.step(std::vector<int>{0, 0});
  EXPECT_EQ(quarter.rewards()[0], -3.5);
  EXPECT_EQ(quarter.rewards()[1], -2.5);
  const std::vector<int> wrong = {0, 3};
  start.ints = wrong;
  EXPECT_THROW(env.set_state(start), core::Error);
}

// Both agents' terms −0.0 (each guides the other onto its goal exactly): Python's sum from the
// integer 0 makes the global term +0.0, so even with λ = 1 (0.0·0 + −0.0·1) the reward is +0.0;
// a sum from −0.0 would give −0.0.
TEST(SimpleReference, AZeroRewardIsPositiveAsPythonsSumMakesIt) {
  const std::vector<Vec2> pos = {{0.0, 1.0}, {1.0, 0.0}}, vel = {{0, 0}, {0, 0}},
                          landmarks = {{1.0, 0.0}, {0.0, 1.0}, {-1.0, 0.0}};
  const std::vector<int> goals = {0, 1};
  StartState start;
  start.agent_pos = pos;
  start.agent_vel = vel;
  start.other_pos = landmarks;
  start.ints = goals;
  Env env(simple_reference({1.0, 25, false}));
  env.set_state(start);
  env.step(std::vector<int>{0, 0});
  for (int i = 0; i < 2; ++i) {
    EXPECT_EQ(env.rewards()[i], 0.0);
    EXPECT_FALSE(std::signbit(env.rewards()[i])) << i;
  }
}

}  // namespace
}  // namespace coral::envs::mpe
