// IQL, VDN and QMIX (value_decomposition.h): a bad config names its field; a continuous or
// mismatched batch is refused; the same seed gives the same networks whatever the batch's
// threads; short runs learn beyond chance (IQL on simple_v3; VDN and QMIX on simple_spread with
// two agents); one learner on every implementation of the interface (MPE with two groups, the
// fleet arena, the coverage world).

#include "algos/marl/value_decomposition.h"

#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <vector>

#include "algos/marl/learner_test_support.h"
#include "core/error.h"
#include "core/json.h"
#include "envs/arena/arena.h"
#include "envs/coverage/coverage_batch.h"
#include "envs/fleet/fleet_agents.h"
#include "envs/mpe/batch.h"
#include "envs/mpe/registry.h"

namespace coral::algos::marl {
namespace {

using testing::config_error;
using testing::mpe_scenario;
using testing::play_return;

ValueDecompositionConfig small(ValueMixer mixer, long long steps) {
  ValueDecompositionConfig c;
  c.mixer = mixer;
  c.env_steps = steps;
  c.envs = 8;
  c.buffer = 20'000;
  c.warmup = 500;
  c.epsilon_steps = steps / 2;
  c.report_every = steps;
  c.seed = 3;
  return c;
}

TEST(ValueDecomposition, ABadConfigNamesItsField) {
  ValueDecompositionConfig c;
  EXPECT_EQ(config_error(c), "");
  c.buffer = 10;
  EXPECT_NE(config_error(c).find("buffer"), std::string::npos);
  c = {};
  c.gamma = 1.5f;
  EXPECT_NE(config_error(c).find("gamma"), std::string::npos);
  c = {};
  c.target_interval = 0;
  EXPECT_NE(config_error(c).find("target_interval"), std::string::npos);
  EXPECT_THROW(value_mixer_from_name("qtran"), core::Error);
  EXPECT_EQ(value_mixer_from_name("vdn"), ValueMixer::kSum);

  envs::mpe::Batch continuous(mpe_scenario("simple_spread_v3", 2, true), 8, 0);
  EXPECT_THROW(train_value_decomposition(continuous, small(ValueMixer::kQmix, 100)), core::Error);
  envs::mpe::Batch other(mpe_scenario("simple_spread_v3", 2), 4, 0);
  EXPECT_THROW(train_value_decomposition(other, small(ValueMixer::kQmix, 100)), core::Error);
}

// Every parameter of every actor, in order.
std::vector<double> parameters(const ValueDecompositionResult& r) {
  std::vector<double> out;
  for (const auto& actor : r.actors) {
    const auto json = actor.to_json().dump();
    out.insert(out.end(), json.begin(), json.end());
  }
  for (const auto& report : r.reports) {
    out.push_back(report.mean_return);
    out.push_back(report.loss);
  }
  return out;
}

TEST(ValueDecomposition, TheSameSeedGivesTheSameNetworksWhateverTheThreads) {
  for (const ValueMixer mixer : {ValueMixer::kIndependent, ValueMixer::kSum, ValueMixer::kQmix}) {
    const auto c = small(mixer, 3'000);
    envs::mpe::Batch one(mpe_scenario("simple_spread_v3", 2), c.envs, 5, 1);
    envs::mpe::Batch two(mpe_scenario("simple_spread_v3", 2), c.envs, 5, 2);
    const auto a = train_value_decomposition(one, c);
    const auto b = train_value_decomposition(two, c);
    EXPECT_EQ(parameters(a), parameters(b)) << value_mixer_name(mixer);
    EXPECT_GT(a.reports.back().updates, 0);
  }
}

TEST(ValueDecomposition, EachShortRunLearnsBeyondChance) {
  const auto simple = mpe_scenario("simple_v3");
  auto iql = train_value_decomposition(*std::make_unique<envs::mpe::Batch>(simple, 8, 1),
                                       small(ValueMixer::kIndependent, 30'000));
  const double random_simple = play_return(simple, nullptr, 200);
  const double learned_simple = play_return(simple, &iql.actors, 200);
  EXPECT_GT(learned_simple, random_simple + 15) << "random " << random_simple;

  const auto spread = mpe_scenario("simple_spread_v3", 2);
  const double random_spread = play_return(spread, nullptr, 200);
  for (const ValueMixer mixer : {ValueMixer::kSum, ValueMixer::kQmix}) {
    envs::mpe::Batch batch(spread, 8, 1);
    auto result = train_value_decomposition(batch, small(mixer, 40'000));
    const double learned = play_return(spread, &result.actors, 200);
    EXPECT_GT(learned, random_spread + 3)
        << value_mixer_name(mixer) << ", random " << random_spread;
  }
}

TEST(ValueDecomposition, OneLearnerOnEveryImplementationOfTheInterface) {
  // Two groups of their own sizes and actions: a network each.
  envs::mpe::Batch listener(mpe_scenario("simple_speaker_listener_v4"), 8, 0);
  const auto sl = train_value_decomposition(listener, small(ValueMixer::kQmix, 2'000));
  ASSERT_EQ(sl.actors.size(), 2u);
  EXPECT_EQ(sl.actors[0].num_actions(), 3);
  EXPECT_EQ(sl.actors[0].observation_size(), 3);
  EXPECT_EQ(sl.actors[1].num_actions(), 5);
  EXPECT_EQ(sl.actors[1].observation_size(), 11);

  envs::fleet::FleetConfig arena;
  arena.robots = 3;
  arena.max_steps = 40;
  envs::fleet::FleetAgents robots(arena, 8, 0);
  const auto fleet = train_value_decomposition(robots, small(ValueMixer::kQmix, 2'000));
  ASSERT_EQ(fleet.actors.size(), 1u);
  EXPECT_EQ(fleet.actors[0].observation_size(), arena.observation_size());

  auto grid = envs::thesis_arena(envs::ArenaTask::kLandmarks);
  grid.max_steps = 50;
  envs::CoverageBatch coverage(grid, 8, 0);
  const auto cov = train_value_decomposition(coverage, small(ValueMixer::kSum, 2'000));
  ASSERT_EQ(cov.actors.size(), 1u);
  EXPECT_EQ(cov.actors[0].num_actions(), 4);
  EXPECT_GT(cov.reports.back().episodes + fleet.reports.back().episodes, 0);
}

}  // namespace
}  // namespace coral::algos::marl
