#include "algos/dp/dp.h"

#include <cmath>
#include <sstream>

#include <gtest/gtest.h>

#include "algos/dp/grid_value_iteration.h"
#include "envs/gridworld/gridworld.h"

namespace coral::algos::dp {
namespace {

using envs::Cell;
using envs::GridWorld;
using envs::GridWorldModel;

/// Checks a 5x5 window printed in SPEC §2.1 (rows i0.., columns j0..) against `values`, with
/// `decimals` as printed; "T" marks the terminal cell (printed +1 / −1).
void expect_window(const GridWorld& world, const std::vector<double>& values, int i0, int j0,
                   int decimals, const std::string& printed) {
  std::istringstream in(printed);
  const double scale = std::pow(10.0, decimals);
  for (int i = i0; i < i0 + 5; ++i) {
    for (int j = j0; j < j0 + 5; ++j) {
      std::string field;
      in >> field;
      if (field == "T") {
        EXPECT_TRUE(world.is_terminal(world.state_of({i, j})));
        continue;
      }
      const double expected = std::stod(field);
      const double v = values[world.state_of({i, j})];
      EXPECT_EQ(std::lround(v * scale), std::lround(expected * scale))
          << "(" << i << "," << j << ") = " << v << ", printed " << field;
    }
  }
}

class ThesisGrid : public ::testing::Test {
 protected:
  GridWorld world;
  GridWorldModel model{world};
};

TEST_F(ThesisGrid, RandomPolicyEvaluationMatchesFigs23And24) {
  const auto result = evaluate_policy(model, StochasticPolicy::uniform(900, 4));
  EXPECT_TRUE(result.converged);
  EXPECT_EQ(result.sweeps, 4001);
  expect_window(world, result.values, 23, 23, 1,
                "0.3 0.4 0.5 0.5 0.5  0.4 0.5 0.6 0.6 0.5  0.5 0.6 T 0.7 0.6 "
                "0.5 0.6 0.7 0.6 0.6  0.5 0.5 0.6 0.6 0.6");
  expect_window(world, result.values, 13, 13, 1,
                "-0.5 -0.6 -0.6 -0.5 -0.5  -0.6 -0.6 -0.7 -0.6 -0.5  -0.6 -0.7 T -0.7 -0.5 "
                "-0.5 -0.6 -0.7 -0.6 -0.4  -0.5 -0.5 -0.5 -0.4 -0.4");
}

TEST_F(ThesisGrid, QuirkyPolicyIterationMatchesFig25) {
  PolicyIterationConfig config;
  config.thesis_quirk = true;
  const auto result = policy_iteration(model, config);
  EXPECT_TRUE(result.converged);
  EXPECT_EQ(result.improvements, 11);
  EXPECT_EQ(result.sweeps, 167);
  expect_window(world, result.values, 23, 23, 2,
                "0.64 0.73 0.81 0.72 0.63  0.73 0.84 0.95 0.82 0.70  0.82 0.95 T 0.79 0.61 "
                "0.73 0.84 0.95 0.82 0.59  0.64 0.73 0.81 0.72 0.62");
  expect_window(world, result.values, 13, 13, 2,
                "0.05 0.05 0.06 0.07 0.08  0.04 0.05 0.06 0.08 0.09  0.01 -0.17 T 0.09 0.11 "
                "0.07 0.08 0.09 0.11 0.12  0.08 0.09 0.11 0.12 0.14");
  // The 11 states whose best action is −j keep the stochastic start policy.
  int stochastic = 0;
  for (int s = 0; s < 900; ++s) stochastic += !world.is_terminal(s) && result.policy(s, 3) == 0.4;
  EXPECT_EQ(stochastic, 11);
}

TEST_F(ThesisGrid, ValueIterationTakes57Sweeps) {
  const auto result = value_iteration(model);
  EXPECT_TRUE(result.converged);
  EXPECT_NEAR(result.sweeps, 57, 1);
  EXPECT_NEAR(result.values[world.state_of({25, 26})], 0.95, 0.005);
}

TEST_F(ThesisGrid, CorrectPolicyIterationReachesTheOptimum) {
  const auto vi = value_iteration(model);
  const auto pi = policy_iteration(model);
  EXPECT_TRUE(pi.converged);
  for (int s = 0; s < 900; ++s) ASSERT_NEAR(pi.values[s], vi.values[s], 1e-4) << s;
  EXPECT_NEAR(pi.values[world.state_of({25, 26})], 0.95, 0.005);
  for (int s = 0; s < 900; ++s)
    EXPECT_DOUBLE_EQ(pi.policy.probabilities[s * 4 + pi.policy.argmax(s)],
                     world.is_terminal(s) ? 0.4 : 1.0);
}

TEST_F(ThesisGrid, SynchronousSweepsReachTheSameOptimum) {
  ValueIterationConfig config;
  config.sweep = Sweep::kSynchronous;
  config.theta = 1e-8;
  const auto sync = value_iteration(model, config);
  config.sweep = Sweep::kInPlace;
  const auto inplace = value_iteration(model, config);
  EXPECT_GT(sync.sweeps, inplace.sweeps) << "Gauss–Seidel should converge in fewer sweeps";
  for (int s = 0; s < 900; ++s) ASSERT_NEAR(sync.values[s], inplace.values[s], 1e-6);
  EvaluationConfig eval;
  eval.sweep = Sweep::kSynchronous;
  const auto random = evaluate_policy(model, StochasticPolicy::uniform(900, 4), eval);
  EXPECT_TRUE(random.converged);
}

TEST(GridValueIteration, AgreesWithTheGenericModel) {
  for (auto sweep : {Sweep::kInPlace, Sweep::kSynchronous}) {
    for (double slip : {0.2, 0.0}) {
      envs::GridWorldConfig c;
      c.rows = 17;
      c.cols = 23;
      c.goal = {12, 20};
      c.obstacle = {6, 7};
      c.start = {1, 1};
      c.slip = slip;
      GridWorld world(c);
      GridWorldModel model(world);
      ValueIterationConfig config;
      config.sweep = sweep;
      const auto generic = value_iteration(model, config);
      const auto fast = grid_value_iteration(world, config);
      EXPECT_EQ(generic.sweeps, fast.sweeps);
      for (std::size_t s = 0; s < generic.values.size(); ++s) {
        ASSERT_NEAR(generic.values[s], fast.values[s], 1e-12) << s;
      }
    }
  }
}

TEST(GridValueIteration, ThesisGridTakes57SweepsAndIsSeedFree) {
  GridWorld world;
  const auto a = grid_value_iteration(world);
  const auto b = grid_value_iteration(world);
  EXPECT_NEAR(a.sweeps, 57, 1);
  EXPECT_EQ(a.values, b.values);
  ValueIterationConfig sync;
  sync.sweep = Sweep::kSynchronous;
  const auto s = grid_value_iteration(world, sync);
  GridWorldModel model(world);
  EXPECT_EQ(s.sweeps, value_iteration(model, sync).sweeps);
}

TEST(Dp, RejectsBadConfig) {
  GridWorld world;
  GridWorldModel model(world);
  ValueIterationConfig config;
  config.gamma = 1.5;
  EXPECT_THROW(value_iteration(model, config), core::Error);
  config.gamma = 0.9;
  config.theta = 0;
  EXPECT_THROW(grid_value_iteration(world, config), core::Error);
  EXPECT_THROW(evaluate_policy(model, StochasticPolicy::uniform(10, 4)), core::Error);
}

}  // namespace
}  // namespace coral::algos::dp
