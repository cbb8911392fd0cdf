#pragma once
/// \file
/// The conformance checks every environment must pass (as OpenSpiel's RandomSimTest): an
/// environment's test calls `check_env_conformance(factory)` with a function that makes a fresh
/// instance. Failures are reported as GoogleTest failures naming the broken rule.

#include <cstdint>
#include <vector>

#include <gtest/gtest.h>

#include "core/rng.h"
#include "rl/env.h"

namespace coral::rl {

/// Runs `episodes` random-action episodes and records (observation, reward, flags) per step.
template <Env E>
std::vector<double> random_rollout_trace(E& env, std::uint64_t seed, int episodes) {
  std::vector<double> trace;
  core::Rng actions = core::Rng::stream(seed, "conformance-actions");
  auto obs = env.reset(seed);
  for (int episode = 0; episode < episodes; ++episode) {
    if (episode > 0) obs = env.reset();
    trace.push_back(static_cast<double>(obs));
    for (;;) {
      const auto action = static_cast<typename E::Action>(env.action_space().sample(actions));
      const auto step = env.step(action);
      trace.push_back(static_cast<double>(step.observation));
      trace.push_back(step.reward);
      trace.push_back(step.terminated + 2.0 * step.truncated);
      if (step.done()) break;
    }
  }
  return trace;
}

/// Checks: determinism per seed; different seeds differ; observations and actions stay in their
/// spaces; `steps()` counts from 0 after reset; an episode ends exactly at `max_steps()` with
/// truncated=true and terminated=false unless a terminal state was reached at that step; never
/// both flags at once. Returns whether some episode was truncated by the cap (a test that sets
/// a small cap asserts it).
template <class Factory>
bool check_env_conformance(Factory make_env, int episodes = 20) {
  auto env_a = make_env();
  auto env_b = make_env();
  using E = decltype(env_a);
  static_assert(Env<E>, "the environment must satisfy rl::Env");

  const auto trace_a = random_rollout_trace(env_a, 123, episodes);
  const auto trace_b = random_rollout_trace(env_b, 123, episodes);
  EXPECT_EQ(trace_a, trace_b) << "the same seed must give the same trajectory";
  const auto trace_c = random_rollout_trace(env_b, 124, episodes);
  EXPECT_NE(trace_a, trace_c) << "different seeds should give different trajectories";

  // Reset/step contract, truncation at the cap.
  E env = make_env();
  core::Rng actions(99);
  bool saw_truncation = false;
  for (int episode = 0; episode < episodes; ++episode) {
    const auto obs = episode == 0 ? env.reset(7) : env.reset();
    EXPECT_TRUE(env.observation_space().contains(obs)) << "reset observation out of its space";
    EXPECT_EQ(env.steps(), 0) << "steps() must be 0 after reset";
    for (int t = 1;; ++t) {
      const auto step =
          env.step(static_cast<typename E::Action>(env.action_space().sample(actions)));
      EXPECT_TRUE(env.observation_space().contains(step.observation));
      EXPECT_EQ(env.steps(), t);
      EXPECT_FALSE(step.terminated && step.truncated) << "terminated and truncated at once";
      EXPECT_LE(t, env.max_steps()) << "episode ran past the step cap";
      if (t == env.max_steps() && !step.terminated) {
        EXPECT_TRUE(step.truncated) << "the cap must truncate the episode";
      }
      if (step.truncated) {
        EXPECT_EQ(t, env.max_steps()) << "truncated before the cap";
        saw_truncation = true;
      }
      if (::testing::Test::HasFailure()) return saw_truncation;
      if (step.done()) break;
    }
  }
  return saw_truncation;
}

}  // namespace coral::rl
