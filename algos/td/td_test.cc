#include "algos/td/td.h"

#include <gtest/gtest.h>

#include "algos/grid_evaluation.h"

namespace coral::algos::td {
namespace {

TabularResult train(TdMethod method, int episodes, std::uint64_t seed) {
  envs::GridWorldConfig c;
  c.random_start = true;
  envs::GridWorld world(c);
  TdConfig config;
  config.episodes = episodes;
  config.seed = seed;
  return train_td(world, method, config);
}

GridEvaluation evaluate_greedy(const ActionValueTable& table) {
  envs::GridWorld world;
  return evaluate_on_grid(world, 200, 99, [&](int s, core::Rng&) { return table.greedy(s); });
}

TEST(TemporalDifference, GreedyPoliciesReachTheGoal) {
  for (auto method : {TdMethod::kSarsa, TdMethod::kQLearning}) {
    const auto result = train(method, 20000, 1);
    const auto eval = evaluate_greedy(result.values);
    EXPECT_GE(eval.success_rate, 0.95) << (method == TdMethod::kSarsa ? "sarsa" : "q-learning");
    EXPECT_EQ(result.episodes.size(), 20000u);
    EXPECT_EQ(result.episodes.back().episode, 20000);
  }
}

TEST(TemporalDifference, SarsaKeepsFartherFromTheObstacleThanQLearning) {
  // Thesis §2.3.3: on-policy Sarsa detours around the obstacle, Q-learning passes next to it.
  // Measured over three seeds: mean over 200 greedy episodes from (5,5) of the closest distance.
  double sarsa = 0, q_learning = 0;
  for (std::uint64_t seed : {1, 2, 3}) {
    sarsa +=
        evaluate_greedy(train(TdMethod::kSarsa, 20000, seed).values).mean_closest_obstacle_distance;
    q_learning += evaluate_greedy(train(TdMethod::kQLearning, 20000, seed).values)
                      .mean_closest_obstacle_distance;
  }
  RecordProperty("sarsa_closest_distance", std::to_string(sarsa / 3));
  RecordProperty("q_learning_closest_distance", std::to_string(q_learning / 3));
  std::printf("closest distance to the obstacle: sarsa %.2f, q-learning %.2f\n", sarsa / 3,
              q_learning / 3);
  EXPECT_GT(sarsa, q_learning + 3.0);
}

TEST(TemporalDifference, SameSeedSameValuesBitForBit) {
  const auto a = train(TdMethod::kQLearning, 2000, 5);
  const auto b = train(TdMethod::kQLearning, 2000, 5);
  const auto c = train(TdMethod::kQLearning, 2000, 6);
  EXPECT_EQ(a.values.q, b.values.q);
  EXPECT_NE(a.values.q, c.values.q);
}

TEST(TemporalDifference, EpisodesEndAtTheCapAndReturnsAreSums) {
  envs::GridWorldConfig c;
  c.max_steps = 5;
  envs::GridWorld world(c);
  TdConfig config;
  config.episodes = 50;
  const auto result = train_td(world, TdMethod::kSarsa, config);
  for (const auto& r : result.episodes) {
    EXPECT_LE(r.steps, 5);
    EXPECT_EQ(r.ret, 0.0);  // from (5,5) nothing terminal is reachable in 5 steps
    EXPECT_FALSE(r.terminated);
  }
}

TEST(TemporalDifference, RejectsBadConfig) {
  envs::GridWorld world;
  TdConfig config;
  config.alpha = 0;
  EXPECT_THROW(train_td(world, TdMethod::kSarsa, config), core::Error);
  config.alpha = 0.1;
  config.episodes = 0;
  EXPECT_THROW(train_td(world, TdMethod::kSarsa, config), core::Error);
}

}  // namespace
}  // namespace coral::algos::td
