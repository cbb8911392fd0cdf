#include "algos/deep/dqn.h"

#include <gtest/gtest.h>

#include "algos/grid_evaluation.h"
#include "policy/features.h"

namespace coral::algos::deep {
namespace {

GridEvaluation evaluate(policy::Mlp& network, double epsilon, std::uint64_t seed) {
  envs::GridWorld world;
  const policy::OneHotPlanes planes(geometry_of(world.config()));
  const std::uint64_t threshold = static_cast<std::uint64_t>(epsilon * 4294967296.0);
  return evaluate_on_grid(world, 200, seed, [&](int s, core::Rng& rng) {
    const std::uint64_t u = rng.next();
    if ((u >> 32) < threshold) return static_cast<int>((u & 0xFFFFFFFFu) % 4);
    const auto& q = network.forward_sparse(planes.active(s));
    int best = 0;
    for (int a = 1; a < 4; ++a) best = q[a] > q[best] ? a : best;
    return best;
  });
}

envs::GridWorld training_world() {
  envs::GridWorldConfig c;
  c.random_start = true;
  return envs::GridWorld(c);
}

TEST(Dqn, ThesisPresetIsTheSpec) {
  const auto c = DqnConfig::thesis();
  EXPECT_EQ(c.hidden, (std::vector<int>{40, 40}));
  EXPECT_EQ(c.activation, policy::Activation::kSigmoid);
  EXPECT_EQ(c.optimizer, DqnOptimizer::kSgd);
  EXPECT_EQ(c.learning_rate, 0.1);
  EXPECT_EQ(c.gamma, 0.9);
  EXPECT_EQ(c.replay_capacity, 30000u);
  EXPECT_EQ(c.updates_per_episode, 3000);
  EXPECT_EQ(c.batch_size, 1);
  EXPECT_EQ(c.target_sync_interval, 0);
  EXPECT_EQ(c.episodes, 20000);
  EXPECT_THROW(DqnConfig::preset("rainbow"), core::Error);
}

TEST(Dqn, ThesisScheduleStartsUpdatingWhenTheBufferIsFull) {
  auto world = training_world();
  auto c = DqnConfig::thesis();
  c.episodes = 30;
  c.replay_capacity = 2000;
  c.updates_per_episode = 100;
  c.seed = 3;
  const auto result = train_dqn(world, c);
  // Updates happen only after episodes that end with a full buffer.
  std::uint64_t steps = 0;
  int full_episodes = 0;
  for (const auto& e : result.episodes) {
    steps += e.steps;
    full_episodes += steps >= 2000;
  }
  EXPECT_EQ(result.updates, static_cast<std::uint64_t>(full_episodes) * 100);
  EXPECT_GT(full_episodes, 0);
  // Same seed, same network.
  auto world2 = training_world();
  auto again = train_dqn(world2, c);
  EXPECT_TRUE(again.network.weight(0) == result.network.weight(0));
  EXPECT_TRUE(again.network.weight(2) == result.network.weight(2));
}

TEST(Dqn, ModernPresetLearnsTheGrid) {
  auto world = training_world();
  auto c = DqnConfig::modern();
  c.episodes = 300;
  c.seed = 1;
  auto result = train_dqn(world, c);
  const auto eval = evaluate(result.network, 0.0, 5);
  std::printf("modern dqn: %llu steps, %llu updates, greedy success %.3f, mean steps %.1f\n",
              static_cast<unsigned long long>(result.total_steps),
              static_cast<unsigned long long>(result.updates), eval.success_rate, eval.mean_steps);
  EXPECT_GE(eval.success_rate, 0.9);
}

}  // namespace
}  // namespace coral::algos::deep
