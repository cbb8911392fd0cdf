// MAPPO and IPPO on simple_spread: the same seed gives the same run whatever the thread count;
// a CI-sized run learns (N = 2: the greedy shared actor beats random actions by a clear margin).

#include "algos/marl/mappo.h"

#include <gtest/gtest.h>

#include <span>
#include <vector>

#include "core/rng.h"
#include "envs/mpe/play.h"

namespace coral::algos::marl {
namespace {

MappoConfig small(PpoVariant variant, long long steps, int threads) {
  MappoConfig config;
  config.variant = variant;
  config.env.agents = 2;
  config.env_steps = steps;
  config.envs = 16;
  config.epochs = 4;
  config.threads = threads;
  config.seed = 5;
  return config;
}

double greedy_return(policy::SharedActorPolicy actor, int agents) {
  envs::mpe::SpreadConfig env;
  env.agents = agents;
  core::Rng rng(1);
  const auto size = static_cast<std::size_t>(6 * agents);
  std::vector<float> obs(size * static_cast<std::size_t>(agents));
  return envs::mpe::play(
             env,
             [&](const envs::mpe::Env& e, std::span<int> actions) {
               e.observe_all(obs);
               for (std::size_t i = 0; i < actions.size(); ++i)
                 actions[i] = actor.act(std::span<const float>(obs).subspan(i * size, size), rng);
             },
             400, 77)
      .mean_return;
}

TEST(Mappo, TheSameSeedGivesTheSameRunWhateverTheThreadCount) {
  struct Case {
    PpoVariant variant;
    CriticKind critic;
    bool time;
  };
  for (auto [variant, critic, time] : {Case{PpoVariant::kMappo, CriticKind::kConcat, false},
                                       Case{PpoVariant::kMappo, CriticKind::kPooled, true},
                                       Case{PpoVariant::kIppo, CriticKind::kConcat, true}}) {
    auto config = small(variant, 2000, 1);
    config.critic = critic;
    config.time_feature = time;
    const auto one = train_mappo(config);
    config.threads = 2;
    const auto two = train_mappo(config);
    ASSERT_EQ(one.updates.size(), two.updates.size());
    for (std::size_t u = 0; u < one.updates.size(); ++u) {
      EXPECT_EQ(one.updates[u].mean_return, two.updates[u].mean_return) << u;
      EXPECT_EQ(one.updates[u].entropy, two.updates[u].entropy) << u;
    }
    EXPECT_EQ(one.actor.network().weight(0), two.actor.network().weight(0));
    EXPECT_EQ(one.actor.network().bias(2), two.actor.network().bias(2));
    auto other = config;
    other.seed = 6;
    EXPECT_NE(train_mappo(other).actor.network().weight(0), one.actor.network().weight(0));
  }
}

TEST(Mappo, ACiSizedRunLearnsTwoAgentSpread) {
  envs::mpe::SpreadConfig env;
  env.agents = 2;
  core::Rng rng(2);
  const double random = envs::mpe::play(
                            env,
                            [&](const envs::mpe::Env&, std::span<int> actions) {
                              for (int& a : actions) a = rng.uniform_int(0, 4);
                            },
                            400, 77)
                            .mean_return;
  auto config = small(PpoVariant::kMappo, 120000, 2);
  config.epochs = 10;
  const auto result = train_mappo(config);
  const double learned = greedy_return(result.actor, 2);
  EXPECT_GT(learned, random + 4.0) << "random " << random << ", learned " << learned;
  EXPECT_GT(result.updates.back().mean_return, result.updates.front().mean_return + 3.0);
}

}  // namespace
}  // namespace coral::algos::marl
