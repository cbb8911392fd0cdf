#include <gtest/gtest.h>

#include "algos/grid_evaluation.h"
#include "algos/linear/actor_critic.h"
#include "algos/linear/linear_sarsa.h"

namespace coral::algos::linear {
namespace {

// CI-sized training runs (the thesis trains 100 000 episodes).
constexpr int kTrainingEpisodes = 3000;

envs::GridWorld training_world() {
  envs::GridWorldConfig c;
  c.random_start = true;
  return envs::GridWorld(c);
}

GridEvaluation evaluate_sarsa(const policy::LinearActionValues& q,
                              const envs::GridWorldConfig& config, double epsilon,
                              std::uint64_t seed) {
  envs::GridWorld world(config);
  const policy::BearingFeatures features(geometry_of(config));
  const std::uint64_t threshold = policy::epsilon_threshold(epsilon);
  return evaluate_on_grid(world, 200, seed, [&](int s, core::Rng& rng) {
    return q.epsilon_greedy(features.of(s), threshold, rng);
  });
}

GridEvaluation evaluate_actor(const policy::SoftmaxLinearPolicy& actor,
                              const envs::GridWorldConfig& config, std::uint64_t seed) {
  envs::GridWorld world(config);
  const policy::BearingFeatures features(geometry_of(config));
  return evaluate_on_grid(world, 200, seed, [&](int s, core::Rng& rng) {
    double p[4];
    actor.probabilities(features.of(s), p);
    return actor.sample(p, rng);
  });
}

TEST(ThesisEpsilon, FallsAsAPowerOfTheLogarithm) {
  const ThesisEpsilon e;
  EXPECT_EQ(e.at(1), 1.0);
  EXPECT_NEAR(e.at(100), std::pow(0.8, std::log(100.0)), 1e-15);
  EXPECT_EQ(e.at(221), 0.3);
  EXPECT_EQ(e.at(100000), 0.3);
}

TEST(LinearSarsa, ReachesTheGoalFromTheStartAndTransfersTo300x300) {
  auto world = training_world();
  LinearSarsaConfig config;
  config.episodes = kTrainingEpisodes;
  config.seed = 1;
  const auto result = train_linear_sarsa(world, config);
  ASSERT_EQ(result.episodes.size(), static_cast<std::size_t>(kTrainingEpisodes));
  const envs::GridWorldConfig test;  // start (5,5)
  const auto eval = evaluate_sarsa(result.values, test, config.test_epsilon, 7);
  std::printf("linear sarsa: 30x30 success %.3f, mean steps to goal %.1f\n", eval.success_rate,
              eval.mean_steps_to_goal);
  EXPECT_GE(eval.success_rate, 0.95);
  // The thesis' transfer claim: the same weights on the ×10 grid (cap ×10 as well).
  const auto big = evaluate_sarsa(result.values, test.scaled(10), config.test_epsilon, 7);
  std::printf("linear sarsa: 300x300 success %.3f, mean steps to goal %.1f\n", big.success_rate,
              big.mean_steps_to_goal);
  EXPECT_GE(big.success_rate, 0.90);
}

TEST(LinearSarsa, SameSeedSameWeights) {
  auto a_world = training_world(), b_world = training_world(), c_world = training_world();
  LinearSarsaConfig config;
  config.episodes = 300;
  config.seed = 5;
  const auto a = train_linear_sarsa(a_world, config);
  const auto b = train_linear_sarsa(b_world, config);
  config.seed = 6;
  const auto c = train_linear_sarsa(c_world, config);
  EXPECT_EQ(a.values.weights(), b.values.weights());
  EXPECT_EQ(a.total_steps, b.total_steps);
  EXPECT_NE(a.values.weights(), c.values.weights());
}

TEST(ActorCritic, ReachesTheGoalFromTheStartAndTransfersTo300x300) {
  auto world = training_world();
  ActorCriticConfig config;
  config.episodes = kTrainingEpisodes;
  config.seed = 1;
  const auto result = train_actor_critic(world, config);
  const envs::GridWorldConfig test;
  const auto eval = evaluate_actor(result.actor, test, 7);
  std::printf("actor-critic: 30x30 success %.3f, mean steps to goal %.1f\n", eval.success_rate,
              eval.mean_steps_to_goal);
  EXPECT_GE(eval.success_rate, 0.95);
  const auto big = evaluate_actor(result.actor, test.scaled(10), 7);
  std::printf("actor-critic: 300x300 success %.3f, mean steps to goal %.1f\n", big.success_rate,
              big.mean_steps_to_goal);
  EXPECT_GE(big.success_rate, 0.90);
  // The critic values states nearer the goal more.
  const policy::DistanceFeatures psi(geometry_of(test));
  auto v = [&](int i, int j) {
    const double* f = psi.of(test.cols * (i - 1) + j - 1);
    return result.critic[0] * f[0] + result.critic[1] * f[1] + result.critic[2] * f[2];
  };
  EXPECT_GT(v(24, 24), v(5, 5));
}

TEST(LinearLearners, BadConfigurationsAreErrors) {
  auto world = training_world();
  LinearSarsaConfig sarsa;
  sarsa.alpha = 0;
  EXPECT_THROW(train_linear_sarsa(world, sarsa), core::Error);
  ActorCriticConfig ac;
  ac.episodes = 0;
  EXPECT_THROW(train_actor_critic(world, ac), core::Error);
}

}  // namespace
}  // namespace coral::algos::linear
