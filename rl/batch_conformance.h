#pragma once
/// \file
/// The conformance checks every rl::MultiAgentBatch passes (rl/multi_agent_batch.h), run by
/// each implementation's tests: a well-formed spec; the same seed gives the same run bit for bit
/// whatever the thread count, another seed another; flags are 0/1, never both for one agent;
/// an episode is truncated exactly at the cap and restarts in the same step, its final
/// observation and state written only where one ended; observations, states and rewards finite;
/// masks allow at least one action of each agent's own; a bad action or buffer throws core::Error
/// naming it, and the batch steps on as if it had not been given.

#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/error.h"
#include "core/rng.h"
#include "rl/multi_agent_batch.h"

namespace coral::rl {

/// Builds a batch of `envs` environments from `seed` on `threads` threads.
using BatchFactory =
    std::function<std::unique_ptr<MultiAgentBatch>(std::uint64_t seed, int envs, int threads)>;

inline void expect_well_formed(const BatchSpec& spec) {
  ASSERT_GE(spec.agents, 1);
  ASSERT_GE(spec.max_steps, 1);
  ASSERT_GE(spec.state_size, 1);
  ASSERT_EQ(spec.observation_offset.size(), static_cast<std::size_t>(spec.agents) + 1);
  EXPECT_EQ(spec.observation_offset.front(), 0);
  int next = 0;
  for (const auto& g : spec.groups) {
    EXPECT_FALSE(g.name.empty());
    EXPECT_GE(g.actions, 1) << g.name;
    EXPECT_EQ(g.action_width > 0, spec.continuous) << g.name;
    for (const int a : g.agents) {
      ASSERT_EQ(a, next) << "groups must hold the agents in order, each once";
      ++next;
      EXPECT_EQ(spec.observation_offset[a + 1] - spec.observation_offset[a], g.observation_size)
          << "agent " << a << " of group " << g.name;
    }
  }
  EXPECT_EQ(next, spec.agents);
}

/// One run's numbers, and what the checks saw on the way.
struct BatchTrace {
  std::vector<double> numbers;
  int truncations = 0, terminations = 0;
};

/// `steps` batch steps with actions drawn from `action_seed` among the allowed ones.
inline BatchTrace batch_trace(MultiAgentBatch& batch, std::uint64_t action_seed, int steps) {
  const BatchSpec& spec = batch.spec();
  const auto envs = static_cast<std::size_t>(spec.envs),
             agents = static_cast<std::size_t>(spec.agents);
  const auto per_env = static_cast<std::size_t>(spec.observation_total());
  const auto stride = static_cast<std::size_t>(spec.max_actions());
  BatchBuffers buffers(spec);
  std::vector<float> states(envs * static_cast<std::size_t>(spec.state_size));
  std::vector<std::uint8_t> masks(envs * agents * stride);
  std::vector<int> actions(envs * agents);
  std::vector<float> values(envs * static_cast<std::size_t>(spec.action_total()));
  std::vector<int> lengths(envs, 0);
  core::Rng rng(action_seed);
  BatchTrace trace;
  auto record = [&](std::span<const float> xs) {
    for (const float x : xs) {
      EXPECT_TRUE(std::isfinite(x));
      trace.numbers.push_back(x);
    }
  };
  batch.reset(buffers.observations);
  record(buffers.observations);
  const float unwritten = std::numeric_limits<float>::quiet_NaN();
  for (int t = 0; t < steps; ++t) {
    batch.action_masks(masks);
    for (std::size_t k = 0; k < envs * agents; ++k) {
      const auto& group = spec.group_of(static_cast<int>(k % agents));
      const std::uint8_t* m = masks.data() + k * stride;
      std::vector<int> allowed;
      for (int a = 0; a < group.actions; ++a)
        if (m[a]) allowed.push_back(a);
      for (std::size_t a = static_cast<std::size_t>(group.actions); a < stride; ++a)
        EXPECT_EQ(m[a], 0) << "a mask beyond the group's actions";
      EXPECT_FALSE(allowed.empty()) << "agent " << k % agents << " has no allowed action";
      if (allowed.empty()) allowed.push_back(0);
      actions[k] = allowed[static_cast<std::size_t>(
          rng.uniform_int(0, static_cast<int>(allowed.size()) - 1))];
      trace.numbers.push_back(actions[k]);
    }
    for (float& v : values) v = static_cast<float>(rng.uniform());
    std::fill(buffers.final_observations.begin(), buffers.final_observations.end(), unwritten);
    std::fill(buffers.final_states.begin(), buffers.final_states.end(), unwritten);
    if (spec.continuous) {
      batch.step_continuous(values, buffers.output());
    } else {
      batch.step(actions, buffers.output());
    }
    record(buffers.observations);
    for (std::size_t e = 0; e < envs; ++e) {
      ++lengths[e];
      bool ended = false;
      for (std::size_t i = 0; i < agents; ++i) {
        const std::size_t k = e * agents + i;
        const std::uint8_t term = buffers.terminations[k], trunc = buffers.truncations[k];
        EXPECT_LE(term, 1);
        EXPECT_LE(trunc, 1);
        EXPECT_FALSE(term && trunc) << "both flags for agent " << i;
        EXPECT_TRUE(std::isfinite(buffers.rewards[k]));
        trace.numbers.push_back(buffers.rewards[k]);
        trace.numbers.push_back(term + 2.0 * trunc);
        ended = ended || term || trunc;
        trace.truncations += trunc;
        trace.terminations += term;
        if (trunc) {
          EXPECT_EQ(lengths[e], spec.max_steps) << "truncated before the cap";
        }
      }
      EXPECT_LE(lengths[e], spec.max_steps) << "an episode ran past the cap";
      const auto final =
          std::span<const float>(buffers.final_observations).subspan(e * per_env, per_env);
      for (const float x : final) {
        EXPECT_EQ(std::isnan(x), !ended)
            << "a final observation must be written where, and only where, an episode ended";
        if (ended) trace.numbers.push_back(x);
      }
      const auto size = static_cast<std::size_t>(spec.state_size);
      for (const float x : std::span<const float>(buffers.final_states).subspan(e * size, size)) {
        EXPECT_EQ(std::isnan(x), !ended)
            << "a final state must be written where, and only where, an episode ended";
        if (ended) trace.numbers.push_back(x);
      }
      if (ended) lengths[e] = 0;
    }
    batch.state(states);
    record(states);
  }
  return trace;
}

/// Every check on batches made by `make` (`envs` environments, `steps` steps; by default twice
/// the cap and 3). `seeded`: the seed draws the starts, so another seed must give another run.
inline void check_batch_conformance(const BatchFactory& make, int envs = 5, int steps = -1,
                                    bool seeded = true) {
  auto one = make(7, envs, 1);
  const BatchSpec& spec = one->spec();
  expect_well_formed(spec);
  EXPECT_EQ(spec.envs, envs);
  if (steps < 0) steps = 2 * spec.max_steps + 3;
  const BatchTrace a = batch_trace(*one, 3, steps);
  EXPECT_GT(a.truncations + a.terminations, 0) << "no episode ended in " << steps << " steps";
  auto again = make(7, envs, 1);
  auto threads = make(7, envs, 2);
  auto other = make(8, envs, 1);
  EXPECT_EQ(batch_trace(*again, 3, steps).numbers, a.numbers) << "the same seed, another run";
  EXPECT_EQ(batch_trace(*threads, 3, steps).numbers, a.numbers) << "2 threads against 1";
  if (seeded) {
    EXPECT_NE(batch_trace(*other, 3, steps).numbers, a.numbers) << "another seed, the same run";
  }

  // Bad input is named and changes nothing.
  auto bad = make(7, envs, 1);
  auto good = make(7, envs, 1);
  BatchBuffers bad_buffers(bad->spec()), good_buffers(good->spec());
  bad->reset(bad_buffers.observations);
  good->reset(good_buffers.observations);
  const auto joint = static_cast<std::size_t>(envs) * static_cast<std::size_t>(spec.agents);
  std::vector<int> actions(joint, 0);
  std::vector<float> values(
      static_cast<std::size_t>(envs) * static_cast<std::size_t>(spec.action_total()), 0.5f);
  if (!spec.continuous) {
    std::vector<int> wrong = actions;
    wrong.back() = spec.groups.back().actions;
    EXPECT_THROW(bad->step(wrong, bad_buffers.output()), core::Error);
    EXPECT_THROW(bad->step(std::span<const int>(actions).first(joint - 1), bad_buffers.output()),
                 core::Error);
    bad->step(actions, bad_buffers.output());
    good->step(actions, good_buffers.output());
  } else {
    EXPECT_THROW(bad->step_continuous(std::span<const float>(values).first(values.size() - 1),
                                      bad_buffers.output()),
                 core::Error);
    bad->step_continuous(values, bad_buffers.output());
    good->step_continuous(values, good_buffers.output());
  }
  EXPECT_EQ(bad_buffers.observations, good_buffers.observations);
  EXPECT_EQ(bad_buffers.rewards, good_buffers.rewards);
  std::vector<float> short_state(static_cast<std::size_t>(spec.state_size));
  if (envs > 1) {
    EXPECT_THROW(bad->state(short_state), core::Error);
  }
  BatchStep short_out = bad_buffers.output();
  short_out.rewards = short_out.rewards.first(short_out.rewards.size() - 1);
  if (spec.continuous) {
    EXPECT_THROW(bad->step_continuous(values, short_out), core::Error);
  } else {
    EXPECT_THROW(bad->step(actions, short_out), core::Error);
  }
}

}  // namespace coral::rl
