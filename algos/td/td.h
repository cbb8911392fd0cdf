#pragma once
/// \file
/// One-step temporal-difference control (thesis §2.3.3): Sarsa, on-policy (Sutton & Barto §6.4),
/// and Q-learning, off-policy (Sutton & Barto §6.5), with an ε-greedy behaviour policy whose ε
/// falls linearly over the episodes. A terminal step uses the target r; a step cut by the cap
/// bootstraps as usual.

#include <cstdint>

#include "algos/tabular.h"
#include "rl/env.h"

namespace coral::algos::td {

/// Defaults: SPEC §2.2 (γ 0.9, ε 0.8 → 0.3). The thesis does not print α; 0.1 is coral's choice.
struct TdConfig {
  double alpha = 0.1;
  double gamma = 0.9;
  LinearEpsilon epsilon{0.8, 0.3};
  int episodes = 100'000;
  std::uint64_t seed = 0;
};

enum class TdMethod { kSarsa, kQLearning };

/// Trains on `env` (whose start rule — fixed or random — is the environment's) and returns the
/// action values and one record per episode. `on_episode` (optional) sees each record.
template <rl::Env E>
TabularResult train_td(E& env, TdMethod method, const TdConfig& config,
                       const EpisodeCallback& on_episode = {}) {
  check_common(config.episodes, config.gamma);
  if (!(config.alpha > 0.0 && config.alpha <= 1.0)) throw core::Error("alpha must lie in (0, 1]");
  TabularResult result;
  result.values = ActionValueTable(env.observation_space().n, env.action_space().n);
  result.episodes.reserve(config.episodes);
  ActionValueTable& table = result.values;
  core::Rng rng =
      core::Rng::stream(config.seed, method == TdMethod::kSarsa ? "sarsa" : "q-learning");
  EpsilonGreedy policy;
  const double alpha = config.alpha, gamma = config.gamma;
  const std::uint64_t env_seed = core::Rng::stream(config.seed, "env").next();
  for (int episode = 0; episode < config.episodes; ++episode) {
    policy.set_epsilon(config.epsilon.at(episode, config.episodes));
    int state = episode == 0 ? env.reset(env_seed) : env.reset();
    int action = policy.choose(table, state, rng);
    EpisodeRecord record{episode + 1, 0, 0.0, false};
    for (;;) {
      const auto step = env.step(action);
      record.ret += step.reward;
      double* q = table.row(state);
      if (step.terminated) {
        q[action] += alpha * (step.reward - q[action]);
        record.terminated = true;
        break;
      }
      const int next = step.observation;
      int next_action;
      double target;
      if (method == TdMethod::kSarsa) {
        next_action = policy.choose(table, next, rng);
        target = step.reward + gamma * table.row(next)[next_action];
      } else {
        target = step.reward + gamma * table.max_value(next);
        next_action = -1;
      }
      q[action] += alpha * (target - q[action]);
      if (step.truncated) break;
      state = next;
      action = method == TdMethod::kSarsa ? next_action : policy.choose(table, state, rng);
    }
    finish_episode(result, record, env.steps(), on_episode);
  }
  return result;
}

}  // namespace coral::algos::td
