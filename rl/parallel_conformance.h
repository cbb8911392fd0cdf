#pragma once
/// \file
/// The conformance checks every parallel (multi-agent) environment must pass — the counterpart
/// of rl/conformance.h: determinism per seed, different seeds differ (when starts are random),
/// observations stay valid, steps() counts from 0, one reward and flag pair per agent, the cap
/// truncates and never terminates, never both flags for one agent.

#include <cstdint>
#include <vector>

#include <gtest/gtest.h>

#include "core/rng.h"
#include "rl/parallel_env.h"

namespace coral::rl {

template <ParallelEnv E, class Encode>
std::vector<double> random_parallel_trace(E& env, std::uint64_t seed, int episodes, Encode encode) {
  std::vector<double> trace;
  core::Rng rng = core::Rng::stream(seed, "conformance-actions");
  std::vector<int> actions(env.num_agents());
  for (int episode = 0; episode < episodes; ++episode) {
    encode(episode == 0 ? env.reset(seed) : env.reset(), trace);
    for (;;) {
      for (int i = 0; i < env.num_agents(); ++i) actions[i] = env.action_space(i).sample(rng);
      const auto& step = env.step(actions);
      encode(step.observation, trace);
      for (int i = 0; i < env.num_agents(); ++i) {
        trace.push_back(step.rewards[i]);
        trace.push_back(step.terminated[i] + 2.0 * step.truncated[i]);
      }
      if (step.done()) break;
    }
  }
  return trace;
}

/// `encode(observation, trace)` appends the observation's numbers to `trace`. Returns whether
/// some episode was truncated by the cap.
template <class Factory, class Encode>
bool check_parallel_env_conformance(Factory make_env, Encode encode, int episodes = 10,
                                    bool random_starts = true) {
  auto env_a = make_env();
  auto env_b = make_env();
  using E = decltype(env_a);
  static_assert(ParallelEnv<E>, "the environment must satisfy rl::ParallelEnv");
  const auto trace_a = random_parallel_trace(env_a, 11, episodes, encode);
  EXPECT_EQ(trace_a, random_parallel_trace(env_b, 11, episodes, encode))
      << "the same seed must give the same trajectories";
  if (random_starts) {
    EXPECT_NE(trace_a, random_parallel_trace(env_b, 12, episodes, encode))
        << "different seeds should give different trajectories";
  }
  E env = make_env();
  core::Rng rng(5);
  std::vector<int> actions(env.num_agents());
  bool saw_truncation = false;
  for (int episode = 0; episode < episodes; ++episode) {
    EXPECT_TRUE(env.contains(episode == 0 ? env.reset(3) : env.reset()));
    EXPECT_EQ(env.steps(), 0);
    for (int t = 1;; ++t) {
      for (int i = 0; i < env.num_agents(); ++i) actions[i] = env.action_space(i).sample(rng);
      const auto& step = env.step(actions);
      EXPECT_TRUE(env.contains(step.observation)) << "observation out of its space";
      EXPECT_EQ(env.steps(), t);
      EXPECT_EQ(static_cast<int>(step.rewards.size()), env.num_agents());
      EXPECT_EQ(static_cast<int>(step.terminated.size()), env.num_agents());
      EXPECT_EQ(static_cast<int>(step.truncated.size()), env.num_agents());
      for (int i = 0; i < env.num_agents(); ++i) {
        EXPECT_FALSE(step.terminated[i] && step.truncated[i]) << "both flags for agent " << i;
        if (t == env.max_steps() && !step.terminated[i]) {
          EXPECT_TRUE(step.truncated[i]);
        }
        if (step.truncated[i]) {
          EXPECT_EQ(t, env.max_steps()) << "truncated before the cap";
          saw_truncation = true;
        }
      }
      EXPECT_LE(t, env.max_steps());
      if (::testing::Test::HasFailure()) return saw_truncation;
      if (step.done()) break;
    }
  }
  return saw_truncation;
}

}  // namespace coral::rl
