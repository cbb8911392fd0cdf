// The batch (batch.h) against single environments: environment e of a batch equals an Env reset
// with the batch's episode seeds and given the same actions, number for number through
// auto-resets; the numbers do not depend on the thread count; a step allocates nothing; bad
// actions and buffers are named and move nothing.

#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <cstring>
#include <new>
#include <vector>

#include "core/error.h"
#include "core/rng.h"
#include "envs/mpe/batch.h"
#include "envs/mpe/env.h"
#include "envs/mpe/registry.h"
#include "envs/mpe/simple_spread.h"
#include "rl/batch_conformance.h"

// Counts the allocations of this test binary (the no-allocation test reads the difference).
namespace {
std::atomic<long> allocations{0};
}  // namespace
[[gnu::noinline]] void* operator new(std::size_t size) {
  allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
// Not inlined: GCC would otherwise see free() called on what a new-expression returned.
[[gnu::noinline]] void operator delete(void* p) noexcept { std::free(p); }
[[gnu::noinline]] void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace coral::envs::mpe {
namespace {

// Plays `steps` steps of a batch with actions from `seed`'s stream and checks every env against
// a single Env; returns the concatenated outputs (for comparisons across thread counts).
std::vector<double> play_and_check(std::shared_ptr<const Scenario> scenario, int envs, int threads,
                                   int steps, std::uint64_t seed) {
  Batch batch(scenario, envs, seed, threads);
  BatchBuffers b(batch);
  batch.reset(b.observations);
  const int n = scenario->agents();
  const bool continuous = scenario->continuous_actions();
  const auto per_env = static_cast<std::size_t>(scenario->observation_total());
  const auto width = static_cast<std::size_t>(batch.action_width());
  std::vector<Env> singles;
  std::vector<std::vector<std::uint64_t>> seeds;
  for (int e = 0; e < envs; ++e) {
    singles.emplace_back(scenario);
    seeds.push_back(Batch::episode_seeds(seed, e, steps + 2));
    singles.back().reset(seeds.back()[0]);
  }
  std::vector<int> episode(static_cast<std::size_t>(envs), 0);
  std::vector<float> single_obs(per_env);
  auto expect_obs = [&](const float* got, const Env& env, const std::string& what) {
    env.observe_all(single_obs);
    EXPECT_EQ(std::memcmp(got, single_obs.data(), per_env * sizeof(float)), 0) << what;
  };
  for (int e = 0; e < envs; ++e)
    expect_obs(b.observations.data() + per_env * static_cast<std::size_t>(e),
               singles[static_cast<std::size_t>(e)], "reset " + std::to_string(e));
  core::Rng rng = core::Rng::stream(seed, "test.actions");
  std::vector<int> discrete(static_cast<std::size_t>(envs * n));
  std::vector<float> values(static_cast<std::size_t>(envs) * width);
  std::vector<double> trace;
  for (int t = 0; t < steps; ++t) {
    if (continuous) {
      for (float& a : values) a = static_cast<float>(rng.uniform(-0.2, 1.2));
      batch.step_continuous(values, b.output());
    } else {
      for (std::size_t k = 0; k < discrete.size(); ++k)
        discrete[k] = rng.uniform_int(
            0,
            batch.worlds().discrete_actions(static_cast<int>(k % static_cast<std::size_t>(n))) - 1);
      batch.step(discrete, b.output());
    }
    for (int e = 0; e < envs; ++e) {
      const auto k = static_cast<std::size_t>(e);
      Env& env = singles[k];
      const std::string what =
          scenario->name() + " env " + std::to_string(e) + " step " + std::to_string(t);
      if (continuous) {
        env.step_continuous(std::span<const float>(values).subspan(width * k, width));
      } else {
        env.step(std::span<const int>(discrete).subspan(static_cast<std::size_t>(n) * k,
                                                        static_cast<std::size_t>(n)));
      }
      for (int i = 0; i < n; ++i) {
        const auto f = static_cast<std::size_t>(n) * k + static_cast<std::size_t>(i);
        EXPECT_EQ(b.rewards[f], env.rewards()[static_cast<std::size_t>(i)]) << what;
        EXPECT_EQ(b.truncations[f], env.truncated() ? 1 : 0) << what;
        EXPECT_EQ(b.terminations[f], env.terminated() ? 1 : 0) << what;
      }
      if (env.done()) {
        expect_obs(b.final_observations.data() + per_env * k, env, what + " final");
        env.reset(seeds[k][static_cast<std::size_t>(++episode[k])]);
      }
      expect_obs(b.observations.data() + per_env * k, env, what);
      EXPECT_EQ(batch.steps(e), env.steps()) << what;
    }
    trace.insert(trace.end(), b.observations.begin(), b.observations.end());
    trace.insert(trace.end(), b.rewards.begin(), b.rewards.end());
  }
  for (int e = 0; e < envs; ++e)
    EXPECT_EQ(batch.episodes(e),
              static_cast<std::uint64_t>(episode[static_cast<std::size_t>(e)] + 1));
  return trace;
}

std::vector<double> play_and_check(const SpreadConfig& config, int envs, int threads, int steps,
                                   std::uint64_t seed) {
  return play_and_check(simple_spread(config), envs, threads, steps, seed);
}

// Every scenario at its defaults, with discrete and with continuous actions.
std::vector<std::shared_ptr<const Scenario>> every_scenario(int max_cycles) {
  std::vector<std::shared_ptr<const Scenario>> out;
  for (const auto& name : scenario_names()) {
    for (const bool continuous : {false, true}) {
      core::Json options = {{"continuous_actions", continuous}, {"max_cycles", max_cycles}};
      out.push_back(make_scenario(name, options));
    }
  }
  return out;
}

TEST(Batch, EveryScenarioEqualsSingleEnvsWhateverTheThreadCount) {
  for (const auto& scenario : every_scenario(7)) {
    SCOPED_TRACE(scenario->name());
    const auto one = play_and_check(scenario, 5, 1, 16, 11);
    EXPECT_EQ(play_and_check(scenario, 5, 2, 16, 11), one);
  }
}

TEST(Batch, EveryScenarioStepsWithoutAllocating) {
  for (const auto& scenario : every_scenario(5)) {
    Batch batch(scenario, 16, 3, 2);
    BatchBuffers b(batch);
    batch.reset(b.observations);
    std::vector<int> actions(static_cast<std::size_t>(16 * batch.agents()), 0);
    std::vector<float> values(static_cast<std::size_t>(16 * batch.action_width()), 0.7f);
    auto step = [&] {
      if (scenario->continuous_actions()) {
        batch.step_continuous(values, b.output());
      } else {
        batch.step(actions, b.output());
      }
    };
    step();  // warm
    const long before = allocations.load();
    for (int t = 0; t < 12; ++t) step();  // two auto-resets included
    EXPECT_EQ(allocations.load() - before, 0) << scenario->name();
  }
}

TEST(Batch, EachEnvironmentEqualsASingleEnvThroughAutoResetsWhateverTheThreadCount) {
  SpreadConfig config;
  config.agents = 3;
  const auto one = play_and_check(config, 7, 1, 60, 42);
  EXPECT_EQ(play_and_check(config, 7, 2, 60, 42), one);
  EXPECT_EQ(play_and_check(config, 7, 3, 60, 42), one);
  EXPECT_NE(play_and_check(config, 7, 1, 60, 43), one);  // another seed, other episodes
}

TEST(Batch, ContinuousActionsAndOtherSizesEqualSingleEnvsToo) {
  SpreadConfig config;
  config.agents = 5;
  config.continuous_actions = true;
  config.max_cycles = 10;
  config.local_ratio = 0.25;
  EXPECT_EQ(play_and_check(config, 5, 2, 23, 7), play_and_check(config, 5, 1, 23, 7));
  SpreadConfig one_agent;
  one_agent.agents = 1;
  play_and_check(one_agent, 3, 2, 30, 1);
}

TEST(Batch, AStepAllocatesNothing) {
  SpreadConfig config;
  config.agents = 8;
  Batch batch(simple_spread(config), 64, 3, 2);
  BatchBuffers b(batch);
  batch.reset(b.observations);
  std::vector<int> actions(static_cast<std::size_t>(64 * 8), 2);
  batch.step(actions, b.output());  // warm
  const long before = allocations.load();
  for (int t = 0; t < 100; ++t) batch.step(actions, b.output());  // four auto-resets included
  EXPECT_EQ(allocations.load() - before, 0);
}

TEST(Batch, BadActionsAndBuffersAreNamedAndMoveNothing) {
  Batch batch(simple_spread({}), 4, 0, 2);
  BatchBuffers b(batch);
  batch.reset(b.observations);
  std::vector<int> actions(12, 1);
  batch.step(actions, b.output());
  batch.step(actions, b.output());
  const std::vector<float> before = b.observations;
  const Vec2 p = batch.worlds().position(2, 1);
  actions[2 * 3 + 1] = 5;
  try {
    batch.step(actions, b.output());
    FAIL() << "action 5 accepted";
  } catch (const core::Error& error) {
    EXPECT_NE(std::string(error.what()).find("agent 1 in environment 2"), std::string::npos)
        << error.what();
  }
  EXPECT_EQ(batch.worlds().position(2, 1).x, p.x);
  EXPECT_EQ(batch.steps(0), 2);
  EXPECT_EQ(b.observations, before);
  actions[7] = 0;
  EXPECT_THROW(batch.step(std::span<const int>(actions).first(11), b.output()), core::Error);
  std::vector<float> small(10);
  EXPECT_THROW(batch.reset(small), core::Error);
  BatchOutput out = b.output();
  out.rewards = out.rewards.first(3);
  EXPECT_THROW(batch.step(actions, out), core::Error);
  EXPECT_THROW(Batch(simple_spread({}), 4, 0, 0), core::Error);
  EXPECT_THROW(Batch(simple_spread({}), 0, 0, 1), core::Error);
}

}  // namespace
}  // namespace coral::envs::mpe

namespace coral::envs::mpe {
namespace {

// The learners' interface (rl/multi_agent_batch.h) on every scenario, discrete and continuous:
// rl/batch_conformance.h's checks, and the groups MPE2's agent names make.
TEST(Batch, EveryScenarioConformsToTheLearnersInterface) {
  for (const std::string& name : scenario_names()) {
    for (const bool continuous : {false, true}) {
      SCOPED_TRACE(name + (continuous ? " continuous" : " discrete"));
      core::Json options = core::Json::object();
      options["continuous_actions"] = continuous;
      const auto scenario = make_scenario(name, options);
      rl::check_batch_conformance([&](std::uint64_t seed, int envs, int threads) {
        return std::make_unique<Batch>(scenario, envs, seed, threads);
      });
    }
  }
  const rl::BatchSpec tag = batch_spec(*make_scenario("simple_tag_v3", core::Json::object()), 2);
  ASSERT_EQ(tag.groups.size(), 2u);
  EXPECT_EQ(tag.groups[0].name, "adversary");
  EXPECT_EQ(tag.groups[0].agents, (std::vector<int>{0, 1, 2}));
  EXPECT_EQ(tag.groups[1].name, "agent");
  EXPECT_EQ(tag.groups[1].observation_size, 14);
  EXPECT_EQ(tag.state_size, 3 * 16 + 14);
  EXPECT_EQ(tag.groups[0].team, 1);  // the adversaries play against the others
  EXPECT_EQ(tag.groups[1].team, 0);
  EXPECT_EQ(tag.teams(), (std::vector<std::vector<int>>{{3}, {0, 1, 2}}));
  const rl::BatchSpec sl =
      batch_spec(*make_scenario("simple_speaker_listener_v4", core::Json::object()), 1);
  ASSERT_EQ(sl.groups.size(), 2u);
  EXPECT_EQ(sl.groups[0].name, "speaker");
  EXPECT_EQ(sl.groups[0].actions, 3);
  EXPECT_EQ(sl.groups[1].actions, 5);
  EXPECT_EQ(sl.teams(), (std::vector<std::vector<int>>{{0, 1}}));  // one team of two groups
}

}  // namespace
}  // namespace coral::envs::mpe
