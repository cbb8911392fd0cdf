#pragma once
/// \file
/// What the learners' tests (value_decomposition_test, actor_critic_test, ppo_learner_test) share:
/// an MPE scenario by name, the mean return of a team of trained actors (or random actions), and
/// the message a bad configuration throws.

#include <gtest/gtest.h>

#include <memory>
#include <span>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/json.h"
#include "core/rng.h"
#include "envs/mpe/batch.h"
#include "envs/mpe/registry.h"
#include "policy/shared_actor_file.h"

namespace coral::algos::marl::testing {

inline std::shared_ptr<const envs::mpe::Scenario> mpe_scenario(const std::string& name, int n = 0,
                                                               bool continuous = false) {
  core::Json options = core::Json::object();
  if (n > 0) options["N"] = n;
  options["continuous_actions"] = continuous;
  return envs::mpe::make_scenario(name, options);
}

/// What `config.validate()` throws ("" when it accepts the configuration).
template <class Config>
std::string config_error(const Config& config) {
  try {
    config.validate();
  } catch (const core::Error& e) {
    return e.what();
  }
  return "";
}

/// Mean per-agent return of `episodes` episodes (environments of one batch, seed 99) with every
/// agent on its group's actor — greedy, or deterministic for continuous actions — or, without
/// actors, uniformly random actions (core::Rng(4), agent after agent).
inline double play_return(const std::shared_ptr<const envs::mpe::Scenario>& s,
                          std::vector<policy::SharedActorPolicy>* actors, int episodes) {
  envs::mpe::Batch batch(s, episodes, 99);
  const rl::BatchSpec& spec = batch.spec();
  rl::BatchBuffers buffers(spec, false);
  batch.reset(buffers.observations);
  core::Rng rng(4);
  const auto n = static_cast<std::size_t>(spec.agents);
  const auto width = static_cast<std::size_t>(spec.action_total());
  std::vector<int> actions(static_cast<std::size_t>(spec.envs) * n);
  std::vector<float> numbers(static_cast<std::size_t>(spec.envs) * width);
  double total = 0;
  for (int t = 0; t < spec.max_steps; ++t) {
    for (std::size_t e = 0; e < static_cast<std::size_t>(spec.envs); ++e) {
      std::size_t at = e * width;  // agent i's continuous numbers
      for (std::size_t i = 0; i < n; ++i) {
        std::size_t g = 0;
        while (std::find(spec.groups[g].agents.begin(), spec.groups[g].agents.end(),
                         static_cast<int>(i)) == spec.groups[g].agents.end())
          ++g;
        const auto& group = spec.groups[g];
        const auto obs = std::span<const float>(buffers.observations)
                             .subspan(e * static_cast<std::size_t>(spec.observation_total()) +
                                          static_cast<std::size_t>(spec.observation_offset[i]),
                                      static_cast<std::size_t>(group.observation_size));
        if (spec.continuous) {
          const auto action =
              std::span<float>(numbers).subspan(at, static_cast<std::size_t>(group.action_width));
          at += action.size();
          if (actors == nullptr) {
            for (float& a : action) a = static_cast<float>(rng.uniform());
          } else {
            (*actors)[g].act_continuous(obs, action);
          }
        } else {
          actions[e * n + i] = actors == nullptr ? rng.uniform_int(0, group.actions - 1)
                                                 : (*actors)[g].act(obs, rng);
        }
      }
    }
    if (spec.continuous) {
      batch.step_continuous(numbers, buffers.output());
    } else {
      batch.step(actions, buffers.output());
    }
    for (const double r : buffers.rewards) total += r;
  }
  return total / (spec.envs * spec.agents);
}

}  // namespace coral::algos::marl::testing
