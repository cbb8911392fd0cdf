// MAPPO and IPPO on simple_spread: the same seed gives the same run whatever the thread count;
// a CI-sized run learns (N = 2: the greedy shared actor beats random actions by a clear margin).

#include "algos/marl/mappo.h"

#include <gtest/gtest.h>

#include <cmath>
#include <span>
#include <vector>

#include "core/assignment.h"
#include "core/rng.h"
#include "envs/mpe/play.h"
#include "envs/mpe/simple_spread.h"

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
    bool time, assign;
  };
  for (auto [variant, critic, time, assign] :
       {Case{PpoVariant::kMappo, CriticKind::kConcat, false, false},
        Case{PpoVariant::kMappo, CriticKind::kPooled, true, false},
        Case{PpoVariant::kIppo, CriticKind::kConcat, true, false},
        Case{PpoVariant::kMappo, CriticKind::kConcat, true, true},
        Case{PpoVariant::kIppo, CriticKind::kConcat, false, true}}) {
    auto config = small(variant, 2000, 1);
    config.critic = critic;
    config.time_feature = time;
    config.assigned_landmark = assign;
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

// Every agent solves the assignment on its own observation; in simple_spread's episodes the
// agents' answers form the one optimal assignment of the global state (they agree).
TEST(Mappo, TheAgentsAssignedLandmarksAreTheGlobalOptimum) {
  for (int n : {3, 5, 8}) {
    envs::mpe::SpreadConfig spread;
    spread.agents = n;
    envs::mpe::Env env(envs::mpe::simple_spread(spread));
    const auto size = static_cast<std::size_t>(6 * n);
    std::vector<float> obs(size * static_cast<std::size_t>(n));
    std::vector<double> costs(static_cast<std::size_t>(n * n));
    policy::SpreadAssignment assignment;
    core::Rng rng(3);
    for (int episode = 0; episode < 50; ++episode) {
      env.reset(static_cast<std::uint64_t>(episode));
      std::vector<int> actions(static_cast<std::size_t>(n));
      for (int t = 0; t < 10; ++t) {
        for (int& a : actions) a = rng.uniform_int(0, 4);
        env.step(actions);
      }
      env.observe_all(obs);
      for (int i = 0; i < n; ++i)
        for (int l = 0; l < n; ++l) {
          const auto a = env.position(i), b = env.position(n + l);
          costs[static_cast<std::size_t>(i * n + l)] = std::hypot(a.x - b.x, a.y - b.y);
        }
      const auto global = core::solve_assignment(costs, n, n);
      for (int i = 0; i < n; ++i)
        EXPECT_EQ(assignment.landmark(std::span<const float>(obs).subspan(i * size, size)),
                  global.column_of_row[static_cast<std::size_t>(i)])
            << "N " << n << ", episode " << episode << ", agent " << i;
    }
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

// The assigned landmark carries the learning: at N = 3, 150 000 steps already pass the issue's
// target (−11.6; random actions score ≈ −26.4, MPE.md) with the greedy actor.
TEST(Mappo, TheAssignedLandmarkLearnsThreeAgentSpreadQuickly) {
  MappoConfig config;
  config.env.agents = 3;
  config.env_steps = 150000;
  config.envs = 32;
  config.epochs = 5;
  config.time_feature = true;
  config.assigned_landmark = true;
  config.threads = 2;
  config.seed = 1;
  const auto result = train_mappo(config);
  EXPECT_EQ(result.actor.input(), policy::SharedActorPolicy::Input::kAssignedLandmark);
  const double learned = greedy_return(result.actor, 3);
  EXPECT_GT(learned, -11.6) << "learned " << learned;
}

}  // namespace
}  // namespace coral::algos::marl
