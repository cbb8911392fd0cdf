// simple_push_v3's own checks beside the replays of MPE2's episodes (scenarios_test.cc): its
// options, agents and sizes, a reward and an observation computed by hand, the contact between
// its two agents, its memory.

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/json.h"
#include "envs/mpe/env.h"
#include "envs/mpe/registry.h"
#include "envs/mpe/simple_push.h"
#include "envs/mpe/testing/scenario_checks.h"

namespace coral::envs::mpe {
namespace {

std::string error_of(const core::Json& options) { return option_error("simple_push_v3", options); }

TEST(SimplePush, OptionsAreMpe2sAndErrorsNameTheOption) {
  const auto s = make_scenario("simple_push", core::Json::object());
  EXPECT_EQ(s->name(), "simple_push_v3");
  EXPECT_EQ(s->max_cycles(), 25);
  EXPECT_FALSE(s->continuous_actions());
  const auto t = make_scenario("simple_push_v3", core::Json{{"max_cycles", 7},
                                                            {"continuous_actions", true},
                                                            {"dynamic_rescaling", true},
                                                            {"benchmark_data", true}});
  EXPECT_EQ(t->max_cycles(), 7);
  EXPECT_TRUE(t->continuous_actions());
  EXPECT_NE(error_of({{"N", 3}}).find("has no option N"), std::string::npos)
      << error_of({{"N", 3}});
  EXPECT_NE(error_of({{"max_cycles", 0}}).find("max_cycles"), std::string::npos);
  EXPECT_NE(error_of({{"continuous_actions", 1}}).find("continuous_actions"), std::string::npos);
}

TEST(SimplePush, AgentsAndObservationSizesAreMpe2s) {
  const auto s = simple_push();
  ASSERT_EQ(s->agents(), 2);
  EXPECT_EQ(s->agent_name(0), "adversary_0");
  EXPECT_EQ(s->agent_name(1), "agent_0");
  EXPECT_EQ(s->observation_size(0), 8);
  EXPECT_EQ(s->observation_size(1), 19);
  EXPECT_EQ(s->observation_offset(1), 8);
  EXPECT_EQ(s->observation_total(), 27);
  EXPECT_THROW(s->observation_size(), core::Error);  // the agents' sizes differ
  const auto& w = s->world();
  ASSERT_EQ(w.entities.size(), 4u);
  EXPECT_EQ(w.dim_c, 2);
  for (int m = 0; m < 2; ++m) {
    EXPECT_TRUE(w.entities[m].movable && w.entities[m].collide && w.entities[m].silent);
    EXPECT_EQ(w.entities[m].accel, 5.0);
    EXPECT_EQ(w.entities[m].size, 0.05);
  }
  for (int m = 2; m < 4; ++m) EXPECT_FALSE(w.entities[m].movable || w.entities[m].collide);
}

TEST(SimplePush, MemoryIsTheGoalAndTheResetDrawsBothLandmarks) {
  const auto s = simple_push();
  const auto fields = s->memory();
  ASSERT_EQ(fields.size(), 1u);
  EXPECT_EQ(fields[0].name, "goal");
  EXPECT_TRUE(fields[0].integer);
  EXPECT_EQ(fields[0].offset, 0);
  EXPECT_EQ(fields[0].count, 1);
  int goals[2] = {0, 0};
  Worlds worlds(s->world(), 1);
  for (std::uint64_t seed = 0; seed < 64; ++seed) {
    core::Rng rng(seed);
    worlds.clear(0);
    s->reset(worlds, 0, rng);
    const int g = worlds.ints(0)[0];
    ASSERT_TRUE(g == 0 || g == 1) << g;
    ++goals[g];
    for (int m = 0; m < 4; ++m) {
      EXPECT_GE(worlds.position(0, m).x, -1.0);
      EXPECT_LT(worlds.position(0, m).y, 1.0);
    }
  }
  EXPECT_GT(goals[0], 10);
  EXPECT_GT(goals[1], 10);
}

// Adversary at the origin, good agent at (0.75, 2), landmarks (1, 0) and (0, 1), the goal
// landmark 1: |good − goal| = |(0.75, 1)| = 1.25 and |goal − adversary| = 1, all exact; far
// apart, so a step without actions moves no one. Rewards: good −1.25, adversary 1.25 − 1.
TEST(SimplePush, RewardsAndObservationsComputedByHand) {
  Env env(simple_push());
  const std::vector<Vec2> pos = {{0.0, 0.0}, {0.75, 2.0}}, vel = {{0, 0}, {0, 0}},
                          landmarks = {{1.0, 0.0}, {0.0, 1.0}};
  const std::vector<int> goal = {1};
  StartState start;
  start.agent_pos = pos;
  start.agent_vel = vel;
  start.other_pos = landmarks;
  start.ints = goal;
  env.set_state(start);
  env.step(std::vector<int>{0, 0});
  EXPECT_EQ(env.rewards()[0], 0.25);
  EXPECT_EQ(env.rewards()[1], -1.25);
  std::vector<float> adv(8), good(19);
  env.observe(0, adv);
  env.observe(1, good);
  const std::vector<float> want_adv = {0, 0, 1, 0, 0, 1, 0.75f, 2};
  EXPECT_EQ(adv, want_adv);
  const float n = static_cast<float>(0.1 + 0.8);  // MPE2's landmark colour component
  const std::vector<float> want_good = {0,     0,    -0.75f, -1,     0.25f, 0.25f, 0.75f,
                                        0.25f, -2,   -0.75f, -1,     0.1f,  n,     0.1f,
                                        0.1f,  0.1f, n,      -0.75f, -2};
  EXPECT_EQ(good, want_good);
  // Goal 0 colours the good agent's second component instead.
  const std::vector<int> goal0 = {0};
  start.ints = goal0;
  env.set_state(start);
  env.observe(1, good);
  EXPECT_EQ(good[4], 0.25f);
  EXPECT_EQ(good[5], 0.75f);
  EXPECT_EQ(good[6], 0.25f);
  EXPECT_EQ(good[2], 0.25f);  // landmark 0 − own position
  EXPECT_EQ(good[3], -2.0f);
}

TEST(SimplePush, AGoalThatIsNoLandmarkIsRefused) {
  Env env(simple_push());
  const std::vector<Vec2> pos = {{0, 0}, {1, 1}}, vel = {{0, 0}, {0, 0}}, lm = {{0, 1}, {1, 0}};
  const std::vector<int> goal = {2};
  StartState start;
  start.agent_pos = pos;
  start.agent_vel = vel;
  start.other_pos = lm;
  start.ints = goal;
  EXPECT_THROW(env.set_state(start), core::Error);
}

// The two agents collide (MPE2's Agent default): overlapping, at rest, they are pushed apart,
// equal and opposite.
TEST(SimplePush, TheAgentsPushEachOther) {
  Env env(simple_push());
  const std::vector<Vec2> pos = {{0.02, 0.0}, {-0.02, 0.0}}, vel = {{0, 0}, {0, 0}},
                          lm = {{0, 1}, {1, 0}};
  env.set_state(pos, vel, lm);
  env.step(std::vector<int>{0, 0});
  EXPECT_GT(env.velocity(0).x, 0.0);
  EXPECT_EQ(env.velocity(1).x, -env.velocity(0).x);
}

}  // namespace
}  // namespace coral::envs::mpe
