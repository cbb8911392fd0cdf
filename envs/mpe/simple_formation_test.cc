// simple_formation_v1's own checks beside the replays of MPE2's episodes (scenarios_test.cc): its
// options and sizes, scipy's choices among equal assignments, numpy's pairwise sum, rewards and
// the success test computed by hand.

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/json.h"
#include "envs/mpe/env.h"
#include "envs/mpe/registry.h"
#include "envs/mpe/simple_formation.h"
#include "envs/mpe/testing/scenario_checks.h"

namespace coral::envs::mpe {
namespace {

std::string error_of(const core::Json& options) {
  return option_error("simple_formation_v1", options);
}

TEST(SimpleFormation, OptionsAreMpe2sAndErrorsNameTheOption) {
  const auto s = make_scenario("simple_formation", core::Json::object());
  EXPECT_EQ(s->name(), "simple_formation_v1");
  EXPECT_EQ(s->agents(), 4);
  EXPECT_EQ(s->max_cycles(), 25);
  EXPECT_FALSE(s->continuous_actions());
  const auto t = make_scenario("simple_formation_v1", core::Json{{"N", 6},
                                                                 {"max_cycles", 9},
                                                                 {"continuous_actions", true},
                                                                 {"dynamic_rescaling", false},
                                                                 {"benchmark_data", true},
                                                                 {"terminate_on_success", true}});
  EXPECT_EQ(t->agents(), 6);
  EXPECT_EQ(t->max_cycles(), 9);
  EXPECT_TRUE(t->continuous_actions());
  EXPECT_NE(error_of({{"N", 0}}).find("option N"), std::string::npos) << error_of({{"N", 0}});
  EXPECT_NE(error_of({{"terminate_on_success", 1}}).find("terminate_on_success"),
            std::string::npos);
  EXPECT_NE(error_of({{"local_ratio", 0.5}}).find("has no option local_ratio"), std::string::npos)
      << error_of({{"local_ratio", 0.5}});
  EXPECT_THROW(FormationScenario({.agents = 0}), core::Error);
}

TEST(SimpleFormation, AgentsAndSizesAreMpe2s) {
  const auto s = simple_formation({.agents = 3});
  EXPECT_EQ(s->agent_name(2), "agent_2");
  EXPECT_EQ(s->observation_size(), 6);
  EXPECT_TRUE(s->memory().empty());
  const auto& w = s->world();
  ASSERT_EQ(w.entities.size(), 4u);
  EXPECT_EQ(w.dim_c, 0);
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(w.entities[i].size, 0.05);
    EXPECT_EQ(w.entities[i].accel, 5.0);
    EXPECT_EQ(w.entities[i].max_speed, 0.0);
    EXPECT_TRUE(w.entities[i].movable && w.entities[i].collide && w.entities[i].silent);
  }
  EXPECT_EQ(w.entities[3].size, 0.03);
  EXPECT_FALSE(w.entities[3].movable || w.entities[3].collide);
}

std::vector<int> assign(const std::vector<double>& costs, int n) {
  ScipyAssignment solver;
  std::vector<int> out(static_cast<std::size_t>(n));
  solver.solve(costs.data(), n, out.data());
  return out;
}

// scipy 1.10.1's answers (linear_sum_assignment(m)[1]) where several assignments are optimal.
TEST(SimpleFormation, AmongEqualAssignmentsScipysIsChosen) {
  EXPECT_EQ(assign(std::vector<double>(9, 0.7), 3), (std::vector<int>{0, 1, 2}));
  EXPECT_EQ(assign({1, 1, 0, 0, 1, 1, 1, 0, 1}, 3), (std::vector<int>{2, 0, 1}));
  EXPECT_EQ(assign({2, 1, 1, 1, 2, 1, 1, 1, 2}, 3), (std::vector<int>{2, 0, 1}));  // or 1, 2, 0
  EXPECT_EQ(assign({0, 0, 1, 0, 0, 1, 1, 1, 0}, 3), (std::vector<int>{0, 1, 2}));
  EXPECT_EQ(assign({1, 2, 2, 1, 2, 1, 1, 2, 1, 2, 2, 1, 2, 1, 1, 2}, 4),
            (std::vector<int>{0, 1, 3, 2}));
  EXPECT_EQ(assign({5}, 1), (std::vector<int>{0}));
  // A unique optimum away from the diagonal.
  EXPECT_EQ(assign({4, 1, 3, 2, 0, 5, 3, 2, 2}, 3), (std::vector<int>{1, 0, 2}));
}

// numpy's pairwise float64 sum: of these 9 numbers 4.19, where adding them in order gives
// 4.1899999999999995 (both numpy 1.24.2's and Python's results).
TEST(SimpleFormation, SumsAsNumpyDoes) {
  const double a[9] = {0.3, 0.42, 0.03, 0.12, 0.67, 0.65, 0.62, 0.38, 1.0};
  EXPECT_EQ(numpy_sum(a, 9), 4.19);
  double in_order = 0;
  for (double x : a) in_order += x;
  EXPECT_EQ(in_order, 4.1899999999999995);
  EXPECT_EQ(numpy_sum(a, 0), 0.0);
  EXPECT_EQ(numpy_sum(a, 3), (0.0 + 0.3 + 0.42) + 0.03);
}

struct Start {
  std::vector<Vec2> pos, vel, others;
  void set(Env& env) const {
    StartState s;
    s.agent_pos = pos;
    s.agent_vel = vel;
    s.other_pos = others;
    env.set_state(s);
  }
};

TEST(SimpleFormation, RewardsAndSuccessComputedByHand) {
  // One agent on its target: θ_min = atan2(0, 0.5) = 0, the target landmark + (0.5, 0). The
  // distance 0: −mean = −0.0, and MPE2's + 0.0·0 makes it +0.0. Success ends the episode.
  Env one(simple_formation({.agents = 1, .terminate_on_success = true}));
  Start s1{{{0.75, 0.25}}, {{0, 0}}, {{0.25, 0.25}}};
  s1.set(one);
  one.step(std::vector<int>{0});
  EXPECT_EQ(one.rewards()[0], 0.0);
  EXPECT_FALSE(std::signbit(one.rewards()[0]));
  EXPECT_TRUE(one.terminated());

  // Far away: the distance 2.5 is clipped to 2.
  Env far(simple_formation({.agents = 1, .terminate_on_success = true}));
  Start s2{{{3.0, 0.0}}, {{0, 0}}, {{0.0, 0.0}}};
  s2.set(far);
  far.step(std::vector<int>{0});
  EXPECT_EQ(far.rewards()[0], -2.0);
  EXPECT_FALSE(far.terminated());

  // Two agents at angles 0 and π/2 around the origin: targets (0.5, 0) and 0.5·(cos π, sin π);
  // agent 0 to target 0 (0.5 away), agent 1 to target 1.
  Env two(simple_formation({.agents = 2}));
  Start s3{{{1.0, 0.0}, {0.0, 1.0}}, {{0, 0}, {0, 0}}, {{0.0, 0.0}}};
  s3.set(two);
  const auto& scenario = static_cast<const FormationScenario&>(two.scenario());
  const Vec2 t1 = scenario.target(two.world(), 0, 1);
  EXPECT_EQ(t1.x, 0.5 * std::cos(3.141592653589793));
  EXPECT_EQ(t1.y, 0.5 * std::sin(3.141592653589793));
  two.step(std::vector<int>{0, 0});
  const double d11 = std::sqrt((0.0 - t1.x) * (0.0 - t1.x) + (1.0 - t1.y) * (1.0 - t1.y));
  const double want = -(((0.0 + 0.5) + d11) / 2) + 0.0;
  EXPECT_EQ(two.rewards()[0], want);
  EXPECT_EQ(two.rewards()[1], want);
  EXPECT_FALSE(two.terminated());  // terminate_on_success is off
  std::vector<float> obs(6);
  two.observe(1, obs);
  EXPECT_EQ(obs, (std::vector<float>{0, 0, 0, 1, 0, -1}));
}

}  // namespace
}  // namespace coral::envs::mpe
