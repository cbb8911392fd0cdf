// simple_line_v1's own checks beside the replays of MPE2's episodes (scenarios_test.cc): its
// options and sizes, its memory (the line's direction), the reset's landmarks, the targets, a
// reward and the success test computed by hand.

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/json.h"
#include "envs/mpe/env.h"
#include "envs/mpe/registry.h"
#include "envs/mpe/simple_line.h"
#include "envs/mpe/testing/scenario_checks.h"

namespace coral::envs::mpe {
namespace {

std::string error_of(const core::Json& options) { return option_error("simple_line_v1", options); }

TEST(SimpleLine, OptionsAreMpe2sAndErrorsNameTheOption) {
  const auto s = make_scenario("simple_line", core::Json::object());
  EXPECT_EQ(s->name(), "simple_line_v1");
  EXPECT_EQ(s->agents(), 4);
  EXPECT_EQ(s->max_cycles(), 25);
  EXPECT_FALSE(s->continuous_actions());
  const auto t = make_scenario("simple_line_v1", core::Json{{"N", 1},
                                                            {"max_cycles", 3},
                                                            {"continuous_actions", true},
                                                            {"dynamic_rescaling", true},
                                                            {"benchmark_data", false},
                                                            {"terminate_on_success", true}});
  EXPECT_EQ(t->agents(), 1);
  EXPECT_EQ(t->max_cycles(), 3);
  EXPECT_TRUE(t->continuous_actions());
  EXPECT_NE(error_of({{"N", -2}}).find("option N"), std::string::npos) << error_of({{"N", -2}});
  EXPECT_NE(error_of({{"max_cycles", "x"}}).find("max_cycles"), std::string::npos);
  EXPECT_NE(error_of({{"num_landmarks", 2}}).find("has no option num_landmarks"),
            std::string::npos);
  EXPECT_THROW(LineScenario({.max_cycles = 0}), core::Error);
}

TEST(SimpleLine, AgentsSizesAndMemoryAreMpe2s) {
  const auto s = simple_line();
  EXPECT_EQ(s->agent_name(3), "agent_3");
  EXPECT_EQ(s->observation_size(), 8);
  const auto& w = s->world();
  ASSERT_EQ(w.entities.size(), 6u);
  EXPECT_EQ(w.dim_c, 0);
  EXPECT_EQ(w.entities[0].size, 0.03);
  EXPECT_TRUE(w.entities[0].movable && w.entities[0].collide && w.entities[0].silent);
  EXPECT_EQ(w.entities[0].accel, 5.0);
  for (int m = 4; m < 6; ++m) {
    EXPECT_EQ(w.entities[m].size, 0.02);
    EXPECT_FALSE(w.entities[m].movable || w.entities[m].collide);
  }
  const auto fields = s->memory();
  ASSERT_EQ(fields.size(), 1u);
  EXPECT_EQ(fields[0].name, "direction");
  EXPECT_FALSE(fields[0].integer);
  EXPECT_EQ(fields[0].offset, 0);
  EXPECT_EQ(fields[0].count, 2);
  EXPECT_EQ(w.memory_reals, 2);
}

// The reset: landmark 0 near the centre, landmark 1 at l0 + 1.25·direction inside the square,
// the direction a unit vector kept in the memory, the last target landmark 1 (up to rounding).
TEST(SimpleLine, TheResetPutsTheLineInsideTheSquare) {
  const auto s = simple_line({.agents = 5});
  Worlds worlds(s->world(), 1);
  for (std::uint64_t seed = 0; seed < 200; ++seed) {
    core::Rng rng(seed);
    worlds.clear(0);
    s->reset(worlds, 0, rng);
    const Vec2 l0 = worlds.position(0, 5), l1 = worlds.position(0, 6);
    const double dx = worlds.reals(0)[0], dy = worlds.reals(0)[1];
    EXPECT_LE(std::abs(l0.x), 0.25);
    EXPECT_LE(std::abs(l0.y), 0.25);
    EXPECT_LT(std::abs(l1.x), 1.0);
    EXPECT_LT(std::abs(l1.y), 1.0);
    EXPECT_EQ(l1.x, l0.x + 1.25 * dx);
    EXPECT_EQ(l1.y, l0.y + 1.25 * dy);
    EXPECT_NEAR(dx * dx + dy * dy, 1.0, 1e-15);
    const Vec2 last = s->target(worlds, 0, 4);
    EXPECT_NEAR(last.x, l1.x, 1e-15);
    EXPECT_NEAR(last.y, l1.y, 1e-15);
  }
}

struct Start {
  std::vector<Vec2> pos, vel, others;
  std::vector<double> reals;
  void set(Env& env) const {
    StartState s;
    s.agent_pos = pos;
    s.agent_vel = vel;
    s.other_pos = others;
    s.reals = reals;
    env.set_state(s);
  }
};

TEST(SimpleLine, TargetsRewardsAndSuccessComputedByHand) {
  // Three agents, the line from (−0.5, 0) along +x: targets −0.5, 0.125, 0.75 (sep 0.625).
  // Agents at x = 0.75, −0.5, 0.25 (y 0.5, 0, 0): matched 2, 0, 1 (distances 0.5, 0, 0.125).
  Env env(simple_line({.agents = 3, .terminate_on_success = true}));
  Start s{{{0.75, 0.5}, {-0.5, 0.0}, {0.25, 0.0}},
          {{0, 0}, {0, 0}, {0, 0}},
          {{-0.5, 0.0}, {0.75, 0.0}},
          {1.0, 0.0}};
  s.set(env);
  const auto& scenario = static_cast<const LineScenario&>(env.scenario());
  EXPECT_EQ(scenario.target(env.world(), 0, 1).x, -0.5 + 0.625 * 1.0);
  EXPECT_EQ(scenario.target(env.world(), 0, 2).x, 0.75);
  env.step(std::vector<int>{0, 0, 0});
  const double want = -(((0.0 + 0.5) + 0.0) + 0.125) / 3 + 0.0;
  EXPECT_EQ(env.rewards()[0], want);
  EXPECT_EQ(env.rewards()[2], want);
  EXPECT_FALSE(env.terminated());  // agent 0 is 0.5 from its target
  std::vector<float> obs(8);
  env.observe(2, obs);
  EXPECT_EQ(obs, (std::vector<float>{0, 0, 0.25f, 0, -0.75f, 0, 0.5f, 0}));

  // Everyone on a target: reward +0.0 (−0.0 + 0.0), success.
  Start on{{{0.75, 0.0}, {-0.5, 0.0}, {0.125, 0.0}},
           {{0, 0}, {0, 0}, {0, 0}},
           {{-0.5, 0.0}, {0.75, 0.0}},
           {1.0, 0.0}};
  on.set(env);
  env.step(std::vector<int>{0, 0, 0});
  EXPECT_EQ(env.rewards()[1], 0.0);
  EXPECT_FALSE(std::signbit(env.rewards()[1]));
  EXPECT_TRUE(env.terminated());

  // One agent: every target is landmark 0 (sep 0.0).
  Env one(simple_line({.agents = 1}));
  Start single{{{0.0, 0.0}}, {{0, 0}}, {{0.0, 4.0}, {1.25, 4.0}}, {1.0, 0.0}};
  single.set(one);
  one.step(std::vector<int>{0});
  EXPECT_EQ(one.rewards()[0], -2.0);  // 4 away, clipped to 2
}

}  // namespace
}  // namespace coral::envs::mpe
