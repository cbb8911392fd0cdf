// simple_formation_v1's own checks beside the replays of MPE2's episodes (scenarios_test.cc): its
// options and sizes, scipy's choices among equal assignments, numpy's pairwise sum, rewards and
// the success test computed by hand.

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/json.h"
#include "core/rng.h"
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

// The shortcut for n ≤ 4 (every assignment tried, a clear optimum taken) answers as scipy's own
// method does on every table: random reals (where it decides), small integers with many ties and
// near ties 1e-12 apart (where it must leave the table to the augmenting paths).
TEST(SimpleFormation, TryingEveryAssignmentAnswersAsTheAugmentingPaths) {
  core::Rng rng(17);
  ScipyAssignment solver;
  double reals[12];
  int ints[16];
  char flags[8];
  int decided = 0;
  for (int n = 1; n <= 4; ++n) {
    const AssignmentWork work{reals,        reals + n,    reals + 2 * n, ints,     ints + n,
                              ints + 2 * n, ints + 3 * n, flags,         flags + n};
    for (int table = 0; table < 60000; ++table) {
      std::vector<double> costs(static_cast<std::size_t>(n * n));
      for (double& c : costs) {
        switch (table % 3) {
          case 0:
            c = rng.uniform(0.0, 3.0);
            break;
          case 1:
            c = static_cast<double>(rng.uniform_int(0, 2));
            break;
          default:
            c = static_cast<double>(rng.uniform_int(0, 2)) + 1e-12 * rng.uniform_int(0, 1);
        }
      }
      std::vector<int> fast(static_cast<std::size_t>(n)), paths(fast.size());
      assign_like_scipy(costs.data(), n, fast.data(), work);
      assign_by_augmenting_paths(costs.data(), n, paths.data(), work);
      ASSERT_EQ(fast, paths) << "n = " << n << ", table " << table;
      decided += table % 3 == 0;
    }
  }
  EXPECT_EQ(decided, 4 * 20000);
}

// θ_min with atan2 for the few agents near the smallest diamond angle equals Python's min over
// every agent's angle, bit for bit: random places, equal directions at other distances, agents
// on the landmark, signed zeros, the wrap at 2π, NaN.
TEST(SimpleFormation, SmallestAngleAsPythonsMinOfEveryAngle) {
  const int n = 5;
  Env env(simple_formation({.agents = n}));
  const auto& scenario = static_cast<const FormationScenario&>(env.scenario());
  core::Rng rng(3);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::vector<double> special = {0.0, -0.0, 1e-300, -1e-300, 0.25, -0.25, nan};
  for (int trial = 0; trial < 20000; ++trial) {
    std::vector<Vec2> pos, vel(n, Vec2{0, 0}), landmark{{0.0, 0.0}};
    for (int i = 0; i < n; ++i) {
      Vec2 p{rng.uniform(-1.0, 1.0), rng.uniform(-1.0, 1.0)};
      if (trial % 2 == 1) {
        p.x = special[static_cast<std::size_t>(rng.uniform_int(0, 6))];
        p.y = special[static_cast<std::size_t>(rng.uniform_int(0, 6))];
      }
      if (i > 0 && trial % 5 == 0) p = {pos[0].x * 2, pos[0].y * 2};
      pos.push_back(p);
    }
    StartState s;
    s.agent_pos = pos;
    s.agent_vel = vel;
    s.other_pos = landmark;
    env.set_state(s);
    double want = 0;
    for (int i = 0; i < n; ++i) {
      double angle = std::atan2(pos[i].y, pos[i].x);
      if (angle < 0) angle += 2 * 3.141592653589793;
      if (i == 0 || angle < want) want = angle;
    }
    const double got = scenario.theta_min(env.world(), 0);
    ASSERT_TRUE(std::memcmp(&got, &want, sizeof got) == 0 || (std::isnan(got) && std::isnan(want)))
        << "trial " << trial << ": " << got << " against " << want;
  }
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
