#pragma once
/// \file
/// Monte Carlo control (thesis §2.3.2): on-policy first-visit MC with an ε-soft policy
/// (Sutton & Barto §5.4) and off-policy MC with weighted importance sampling, an ε-soft behaviour
/// policy and a greedy target policy (Sutton & Barto §5.7). ε falls linearly over the episodes.
/// Action values are updated at the end of each episode; an episode cut by the cap is used as
/// it is (its return is what was collected).

#include <cstdint>
#include <vector>

#include "algos/tabular.h"
#include "rl/env.h"

namespace coral::algos::mc {

/// Defaults: SPEC §2.2 (γ 0.9; on-policy ε 0.8 → 0.1; off-policy ε 0.8 → 0.3; 100 000 episodes).
struct MonteCarloConfig {
  double gamma = 0.9;
  LinearEpsilon epsilon{0.8, 0.1};
  int episodes = 100'000;
  std::uint64_t seed = 0;
  static MonteCarloConfig on_policy() { return {}; }
  static MonteCarloConfig off_policy() {
    MonteCarloConfig c;
    c.epsilon = {0.8, 0.3};
    return c;
  }
};

enum class MonteCarloMethod { kOnPolicyFirstVisit, kOffPolicyWeighted };

template <rl::Env E>
TabularResult train_monte_carlo(E& env, MonteCarloMethod method, const MonteCarloConfig& config,
                                const EpisodeCallback& on_episode = {}) {
  check_common(config.episodes, config.gamma);
  const int num_states = env.observation_space().n;
  const int num_actions = env.action_space().n;
  TabularResult result;
  result.values = ActionValueTable(num_states, num_actions);
  result.episodes.reserve(config.episodes);
  ActionValueTable& table = result.values;
  // On-policy: visit counts for the running mean of returns. Off-policy: cumulative weights C.
  std::vector<double> weight(table.q.size(), 0.0);
  // First visits: the episode in which (s, a) was last stamped, and when.
  std::vector<int> stamp(table.q.size(), -1);
  std::vector<int> first_time(table.q.size(), 0);
  struct Visit {
    int state, action;
    double reward, behaviour_probability;
  };
  std::vector<Visit> trajectory;
  trajectory.reserve(static_cast<std::size_t>(env.max_steps()));

  const bool on_policy = method == MonteCarloMethod::kOnPolicyFirstVisit;
  core::Rng rng = core::Rng::stream(config.seed, on_policy ? "mc-on" : "mc-off");
  const std::uint64_t env_seed = core::Rng::stream(config.seed, "env").next();
  EpsilonGreedy policy;
  for (int episode = 0; episode < config.episodes; ++episode) {
    policy.set_epsilon(config.epsilon.at(episode, config.episodes));
    int state = episode == 0 ? env.reset(env_seed) : env.reset();
    trajectory.clear();
    EpisodeRecord record{episode + 1, 0, 0.0, false};
    for (;;) {
      const int action = policy.choose(table, state, rng);
      const auto step = env.step(action);
      trajectory.push_back(
          {state, action, step.reward, on_policy ? 1.0 : policy.probability(table, state, action)});
      record.ret += step.reward;
      if (step.done()) {
        record.terminated = step.terminated;
        break;
      }
      state = step.observation;
    }
    const int length = static_cast<int>(trajectory.size());
    double g = 0.0;
    if (on_policy) {
      for (int t = 0; t < length; ++t) {
        const std::size_t index =
            static_cast<std::size_t>(trajectory[t].state) * num_actions + trajectory[t].action;
        if (stamp[index] != episode) {
          stamp[index] = episode;
          first_time[index] = t;
        }
      }
      for (int t = length - 1; t >= 0; --t) {
        const Visit& v = trajectory[t];
        g = config.gamma * g + v.reward;
        const std::size_t index = static_cast<std::size_t>(v.state) * num_actions + v.action;
        if (first_time[index] != t) continue;
        weight[index] += 1.0;
        table.q[index] += (g - table.q[index]) / weight[index];
      }
    } else {
      double w = 1.0;
      for (int t = length - 1; t >= 0; --t) {
        const Visit& v = trajectory[t];
        g = config.gamma * g + v.reward;
        const std::size_t index = static_cast<std::size_t>(v.state) * num_actions + v.action;
        weight[index] += w;
        table.q[index] += (w / weight[index]) * (g - table.q[index]);
        if (v.action != table.greedy(v.state)) break;
        w /= v.behaviour_probability;
      }
    }
    finish_episode(result, record, env.steps(), on_episode);
  }
  return result;
}

}  // namespace coral::algos::mc
