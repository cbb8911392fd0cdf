#include "algos/mc/mc.h"

#include <gtest/gtest.h>

#include "algos/grid_evaluation.h"

namespace coral::algos::mc {
namespace {

TEST(MonteCarlo, GreedyPoliciesFromTheStartReachTheGoal) {
  for (auto method :
       {MonteCarloMethod::kOnPolicyFirstVisit, MonteCarloMethod::kOffPolicyWeighted}) {
    envs::GridWorld world;  // thesis: MC episodes start at (5,5)
    auto config = method == MonteCarloMethod::kOnPolicyFirstVisit ? MonteCarloConfig::on_policy()
                                                                  : MonteCarloConfig::off_policy();
    config.episodes = 30000;
    config.seed = 1;
    const auto result = train_monte_carlo(world, method, config);
    envs::GridWorld eval_world;
    const auto eval = evaluate_on_grid(eval_world, 200, 99,
                                       [&](int s, core::Rng&) { return result.values.greedy(s); });
    EXPECT_GE(eval.success_rate, 0.95);
  }
}

TEST(MonteCarlo, OffPolicyLearnsMainlyTheStatesOnTheWayFromTheStart) {
  // Thesis §2.3.2 (Fig 2.7b): weighted importance sampling updates only the tails of episodes
  // that follow the greedy target policy, so from (5,5) the values it learns concentrate on the
  // way to the goal. Counted: state-action pairs ever updated, in a 5x5 block on the diagonal
  // path versus a 5x5 block in a far corner.
  envs::GridWorld world;
  auto config = MonteCarloConfig::off_policy();
  config.episodes = 20000;
  const auto result = train_monte_carlo(world, MonteCarloMethod::kOffPolicyWeighted, config);
  auto updated = [&](int i, int j) {
    const double* q = result.values.row(world.state_of({i, j}));
    return (q[0] != 0) + (q[1] != 0) + (q[2] != 0) + (q[3] != 0);
  };
  int near_path = 0, far_corner = 0;
  for (int k = 0; k < 5; ++k) {
    for (int m = 0; m < 5; ++m) {
      near_path += updated(19 + k, 19 + m);
      far_corner += updated(26 + k, 1 + m);
    }
  }
  std::printf("updated pairs: near the path %d/100, far corner %d/100\n", near_path, far_corner);
  EXPECT_GT(near_path, 2 * far_corner);
}

TEST(MonteCarlo, SameSeedSameValuesBitForBit) {
  envs::GridWorld a_world, b_world;
  auto config = MonteCarloConfig::off_policy();
  config.episodes = 500;
  config.seed = 3;
  const auto a = train_monte_carlo(a_world, MonteCarloMethod::kOffPolicyWeighted, config);
  const auto b = train_monte_carlo(b_world, MonteCarloMethod::kOffPolicyWeighted, config);
  EXPECT_EQ(a.values.q, b.values.q);
}

}  // namespace
}  // namespace coral::algos::mc
