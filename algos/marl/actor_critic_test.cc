// MADDPG, MATD3, MASAC and their independent forms (actor_critic.h): a bad config names its
// field; a discrete or mismatched batch is refused; the squashed action and its log-density
// against hand computations and finite differences; Polyak averaging by hand; the same seed
// gives the same networks whatever the batch's threads; short runs learn beyond chance; two
// groups of their own sizes get an actor each.

#include "algos/marl/actor_critic.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "algos/marl/dense_net.h"
#include "algos/marl/learner_test_support.h"
#include "core/error.h"
#include "core/json.h"
#include "envs/arena/arena.h"
#include "envs/coverage/coverage_batch.h"
#include "envs/mpe/batch.h"
#include "envs/mpe/registry.h"

namespace coral::algos::marl {
namespace {

using testing::config_error;
using testing::mpe_scenario;
using testing::play_return;

ActorCriticConfig small(const std::string& algo, long long steps) {
  const ActorCriticName name = actor_critic_from_name(algo);
  ActorCriticConfig c;
  c.kind = name.kind;
  c.centralized = name.centralized;
  c.env_steps = steps;
  c.envs = 8;
  c.buffer = 20'000;
  c.warmup = 1'000;
  c.report_every = steps;
  c.seed = 3;
  return c;
}

TEST(ActorCritic, ABadConfigNamesItsField) {
  ActorCriticConfig c;
  EXPECT_EQ(config_error(c), "");
  c.buffer = 10;
  EXPECT_NE(config_error(c).find("buffer"), std::string::npos);
  c = {};
  c.tau = 0;
  EXPECT_NE(config_error(c).find("tau"), std::string::npos);
  c = {};
  c.policy_delay = 0;
  EXPECT_NE(config_error(c).find("policy_delay"), std::string::npos);
  c = {};
  c.critic_lr = -1;
  EXPECT_NE(config_error(c).find("critic_lr"), std::string::npos);
  EXPECT_THROW(actor_critic_from_name("ppo"), core::Error);
  for (const std::string name : {"maddpg", "matd3", "masac", "iddpg", "itd3", "isac"}) {
    const auto parsed = actor_critic_from_name(name);
    EXPECT_EQ(actor_critic_name(parsed.kind, parsed.centralized), name);
  }

  envs::mpe::Batch discrete(mpe_scenario("simple_spread_v3", 2), 8, 0);
  try {
    train_actor_critic(discrete, small("maddpg", 100));
    ADD_FAILURE() << "a discrete batch was accepted";
  } catch (const core::Error& e) {
    EXPECT_NE(std::string(e.what()).find("continuous_actions=true"), std::string::npos) << e.what();
  }
  envs::mpe::Batch other(mpe_scenario("simple_spread_v3", 2, true), 4, 0);
  EXPECT_THROW(train_actor_critic(other, small("maddpg", 100)), core::Error);
  auto grid = envs::thesis_arena(envs::ArenaTask::kLandmarks);
  envs::CoverageBatch coverage(grid, 8, 0);  // the coverage world's moves are discrete
  EXPECT_THROW(train_actor_critic(coverage, small("masac", 100)), core::Error);
}

TEST(ActorCritic, TheSquashedActionByHand) {
  // At x = 0 the action is the middle of the bounds and its slope half their width.
  const SquashedNumber mid = squashed_number(0.0f, 0.0f, 0.0f, 0.0f, 1.0f);
  EXPECT_FLOAT_EQ(mid.action, 0.5f);
  EXPECT_NEAR(mid.action_by_mean, 0.5, 1e-7);
  EXPECT_NEAR(mid.action_by_log_std, 0.0, 1e-12);
  // log π = log N(0) − log σ − log(0.5 + 1e-6), σ = 1.
  EXPECT_NEAR(mid.log_prob, -0.91893853320467274 - std::log(0.5 + 1e-6), 1e-6);
  EXPECT_NEAR(mid.log_prob_by_log_std, -1.0, 1e-9);
  // Bounds [−2, 4]: x = mean + σ·eps = 0.3 + e^{−0.5}·0.7.
  const double x = 0.3 + std::exp(-0.5) * 0.7, t = std::tanh(x);
  const SquashedNumber s = squashed_number(0.3f, -0.5f, 0.7f, -2.0f, 4.0f);
  EXPECT_NEAR(s.action, -2.0 + 3.0 * (t + 1.0), 1e-5);
  EXPECT_NEAR(s.action_by_mean, 3.0 * (1 - t * t), 1e-5);
}

TEST(ActorCritic, TheSquashedActionsDerivativesAreItsFiniteDifferences) {
  struct Case {
    float mean, log_std, eps, low, high;
  };
  for (const Case c :
       {Case{0.2f, -0.3f, 0.5f, 0.0f, 1.0f}, Case{-1.1f, 0.4f, -0.8f, 0.0f, 1.0f},
        Case{0.6f, -1.5f, 1.9f, -1.0f, 1.0f}, Case{2.0f, -2.0f, -0.2f, -3.0f, 5.0f}}) {
    const SquashedNumber at = squashed_number(c.mean, c.log_std, c.eps, c.low, c.high);
    const float h = 1e-2f;
    const auto up_m = squashed_number(c.mean + h, c.log_std, c.eps, c.low, c.high);
    const auto down_m = squashed_number(c.mean - h, c.log_std, c.eps, c.low, c.high);
    const auto up_s = squashed_number(c.mean, c.log_std + h, c.eps, c.low, c.high);
    const auto down_s = squashed_number(c.mean, c.log_std - h, c.eps, c.low, c.high);
    const double scale = c.high - c.low;
    EXPECT_NEAR(at.action_by_mean, (up_m.action - down_m.action) / (2 * h), 2e-3 * scale);
    EXPECT_NEAR(at.action_by_log_std, (up_s.action - down_s.action) / (2 * h), 2e-3 * scale);
    EXPECT_NEAR(at.log_prob_by_mean, (up_m.log_prob - down_m.log_prob) / (2 * h), 3e-3);
    EXPECT_NEAR(at.log_prob_by_log_std, (up_s.log_prob - down_s.log_prob) / (2 * h), 3e-3);
  }
}

TEST(ActorCritic, PolyakAveragingByHand) {
  core::Rng rng(1);
  DenseNet online({3, 4, 2}, policy::Activation::kRelu),
      target({3, 4, 2}, policy::Activation::kRelu);
  online.initialize(rng, 1.0f, 1.0f);
  target.initialize(rng, 1.0f, 1.0f);
  const Eigen::MatrixXf before = target.weight(1);
  const Eigen::VectorXf bias_before = target.bias(0);
  online.bias(0).setConstant(2.0f);
  target.soft_update_from(online, 0.25f);
  for (Eigen::Index k = 0; k < before.size(); ++k)
    EXPECT_FLOAT_EQ(target.weight(1)(k), 0.25f * online.weight(1)(k) + 0.75f * before(k));
  for (Eigen::Index k = 0; k < bias_before.size(); ++k)
    EXPECT_FLOAT_EQ(target.bias(0)(k), 0.5f + 0.75f * bias_before(k));
}

std::string fingerprint(const ActorCriticResult& r) {
  std::string out;
  for (const auto& actor : r.actors) out += actor.to_json().dump();
  for (const auto& report : r.reports)
    out += std::to_string(report.mean_return) + std::to_string(report.critic_loss) +
           std::to_string(report.actor_loss) + std::to_string(report.alpha);
  return out;
}

TEST(ActorCritic, TheSameSeedGivesTheSameNetworksWhateverTheThreads) {
  for (const std::string algo : {"maddpg", "matd3", "masac", "isac"}) {
    auto c = small(algo, 3'000);
    c.warmup = 500;
    envs::mpe::Batch one(mpe_scenario("simple_spread_v3", 2, true), c.envs, 5, 1);
    envs::mpe::Batch two(mpe_scenario("simple_spread_v3", 2, true), c.envs, 5, 2);
    const auto a = train_actor_critic(one, c);
    const auto b = train_actor_critic(two, c);
    EXPECT_EQ(fingerprint(a), fingerprint(b)) << algo;
    EXPECT_GT(a.reports.back().updates, 0) << algo;
  }
}

TEST(ActorCritic, EachShortRunLearnsBeyondChance) {
  const auto simple = mpe_scenario("simple_v3", 0, true);
  const double random = play_return(simple, nullptr, 200);
  for (const std::string algo : {"maddpg", "matd3", "masac"}) {
    envs::mpe::Batch batch(simple, 8, 1);
    auto result = train_actor_critic(batch, small(algo, 30'000));
    const double learned = play_return(simple, &result.actors, 200);
    EXPECT_GT(learned, random + 15) << algo << ", random " << random;
  }
  const auto spread = mpe_scenario("simple_spread_v3", 2, true);
  const double random_spread = play_return(spread, nullptr, 200);
  envs::mpe::Batch batch(spread, 8, 1);
  auto result = train_actor_critic(batch, small("maddpg", 40'000));
  const double learned = play_return(spread, &result.actors, 200);
  EXPECT_GT(learned, random_spread + 3) << "random " << random_spread;
}

TEST(ActorCritic, TwoGroupsOfTheirOwnSizesGetAnActorEach) {
  envs::mpe::Batch listener(mpe_scenario("simple_speaker_listener_v4", 0, true), 8, 0);
  for (const std::string algo : {"maddpg", "isac"}) {
    auto c = small(algo, 2'000);
    c.warmup = 500;
    const auto sl = train_actor_critic(listener, c);
    ASSERT_EQ(sl.actors.size(), 2u);
    EXPECT_TRUE(sl.actors[0].is_continuous());
    EXPECT_EQ(sl.actors[0].num_actions(), 3);  // the speaker's word, no movement
    EXPECT_EQ(sl.actors[0].observation_size(), 3);
    EXPECT_EQ(sl.actors[1].num_actions(), 5);  // the listener moves, silent
    EXPECT_EQ(sl.actors[1].observation_size(), 11);
    EXPECT_GT(sl.reports.back().updates, 0);
    EXPECT_GT(sl.reports.back().episodes, 0);
  }
}

}  // namespace
}  // namespace coral::algos::marl
