#include "algos/dp/dp.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"

namespace coral::algos::dp {

StochasticPolicy StochasticPolicy::uniform(int num_states, int num_actions) {
  return constant(num_states, std::vector<double>(num_actions, 1.0 / num_actions));
}

StochasticPolicy StochasticPolicy::constant(int num_states,
                                            const std::vector<double>& distribution) {
  StochasticPolicy p;
  p.num_actions = static_cast<int>(distribution.size());
  p.probabilities.reserve(distribution.size() * num_states);
  for (int s = 0; s < num_states; ++s) {
    p.probabilities.insert(p.probabilities.end(), distribution.begin(), distribution.end());
  }
  return p;
}

int StochasticPolicy::argmax(int state) const {
  int best = 0;
  for (int a = 1; a < num_actions; ++a) {
    if ((*this)(state, a) > (*this)(state, best)) best = a;
  }
  return best;
}

double action_value(const rl::TabularModel& model, const std::vector<double>& values, int state,
                    int action, double gamma) {
  double q = 0.0;
  for (const auto& t : model.transitions(state, action)) {
    q += t.probability * (t.reward + gamma * (t.terminal ? 0.0 : values[t.next_state]));
  }
  return q;
}

std::vector<int> greedy_actions(const rl::TabularModel& model, const std::vector<double>& values,
                                double gamma) {
  std::vector<int> actions(model.num_states(), -1);
  for (int s = 0; s < model.num_states(); ++s) {
    if (model.is_terminal(s)) continue;
    int best = 0;
    double best_q = action_value(model, values, s, 0, gamma);
    for (int a = 1; a < model.num_actions(); ++a) {
      const double q = action_value(model, values, s, a, gamma);
      if (q > best_q) {
        best_q = q;
        best = a;
      }
    }
    actions[s] = best;
  }
  return actions;
}

namespace {

void check_config(double gamma, double theta) {
  if (!(gamma >= 0.0 && gamma <= 1.0)) throw core::Error("DP: gamma must lie in [0, 1]");
  if (!(theta > 0.0)) throw core::Error("DP: theta must be positive");
}

/// Runs sweeps of `backup(state, values) -> new value` until the largest change is below theta.
template <class Backup>
int sweep_until_stable(const rl::TabularModel& model, std::vector<double>& values, Sweep sweep,
                       double theta, int max_sweeps, bool& converged, Backup backup) {
  const int n = model.num_states();
  std::vector<double> next = sweep == Sweep::kSynchronous ? values : std::vector<double>{};
  converged = false;
  int sweeps = 0;
  while (sweeps < max_sweeps) {
    ++sweeps;
    double delta = 0.0;
    if (sweep == Sweep::kInPlace) {
      for (int s = 0; s < n; ++s) {
        if (model.is_terminal(s)) continue;
        const double v = backup(s, values);
        delta = std::max(delta, std::abs(v - values[s]));
        values[s] = v;
      }
    } else {
      for (int s = 0; s < n; ++s) {
        if (model.is_terminal(s)) continue;
        next[s] = backup(s, values);
        delta = std::max(delta, std::abs(next[s] - values[s]));
      }
      values.swap(next);
    }
    if (delta < theta) {
      converged = true;
      break;
    }
  }
  return sweeps;
}

}  // namespace

DpResult evaluate_policy(const rl::TabularModel& model, const StochasticPolicy& policy,
                         const EvaluationConfig& config, std::vector<double> initial) {
  check_config(config.gamma, config.theta);
  const int n = model.num_states();
  const int num_actions = model.num_actions();
  if (policy.num_actions != num_actions ||
      policy.probabilities.size() != static_cast<std::size_t>(n) * num_actions) {
    throw core::Error("policy evaluation: the policy does not match the model's size");
  }
  DpResult result;
  result.values = initial.empty() ? std::vector<double>(n, 0.0) : std::move(initial);
  result.sweeps =
      sweep_until_stable(model, result.values, config.sweep, config.theta, config.max_sweeps,
                         result.converged, [&](int s, const std::vector<double>& v) {
                           double value = 0.0;
                           for (int a = 0; a < num_actions; ++a) {
                             const double p = policy(s, a);
                             if (p != 0.0) value += p * action_value(model, v, s, a, config.gamma);
                           }
                           return value;
                         });
  result.greedy_actions = greedy_actions(model, result.values, config.gamma);
  result.policy = policy;
  return result;
}

DpResult policy_iteration(const rl::TabularModel& model, const PolicyIterationConfig& config) {
  check_config(config.gamma, config.theta);
  const int n = model.num_states();
  const int num_actions = model.num_actions();
  if (static_cast<int>(config.initial_distribution.size()) != num_actions) {
    throw core::Error(
        "policy iteration: the initial distribution needs one probability per action");
  }
  StochasticPolicy policy = StochasticPolicy::constant(n, config.initial_distribution);
  std::vector<bool> deterministic(n, false);
  EvaluationConfig evaluation{config.gamma, config.theta, config.sweep};
  std::vector<double> values(n, 0.0);
  DpResult result;
  for (;;) {
    auto evaluated = evaluate_policy(model, policy, evaluation, std::move(values));
    values = std::move(evaluated.values);
    result.sweeps += evaluated.sweeps;
    if (result.improvements >= config.max_improvements) break;
    ++result.improvements;
    bool stable = true;
    for (int s = 0; s < n; ++s) {
      if (model.is_terminal(s)) continue;
      std::vector<double> q(num_actions);
      int best = 0;
      for (int a = 0; a < num_actions; ++a) {
        q[a] = action_value(model, values, s, a, config.gamma);
        if (q[a] > q[best]) best = a;
      }
      const int current = policy.argmax(s);
      bool change;
      if (config.thesis_quirk) {
        change = best != current;
      } else {
        // Correct improvement: every state becomes greedy; an action is replaced only by a
        // strictly better one, so ties between equally good actions cannot cycle.
        change = !deterministic[s] || q[best] > q[current];
      }
      if (!change) continue;
      if (deterministic[s] && best == current) continue;
      stable = false;
      auto row = policy.probabilities.begin() + static_cast<std::ptrdiff_t>(s) * num_actions;
      std::fill(row, row + num_actions, 0.0);
      row[best] = 1.0;
      deterministic[s] = true;
    }
    if (stable) {
      result.converged = true;
      break;
    }
  }
  result.values = std::move(values);
  result.greedy_actions = greedy_actions(model, result.values, config.gamma);
  result.policy = std::move(policy);
  return result;
}

DpResult value_iteration(const rl::TabularModel& model, const ValueIterationConfig& config) {
  check_config(config.gamma, config.theta);
  const int n = model.num_states();
  const int num_actions = model.num_actions();
  DpResult result;
  result.values.assign(n, 0.0);
  result.sweeps =
      sweep_until_stable(model, result.values, config.sweep, config.theta, config.max_sweeps,
                         result.converged, [&](int s, const std::vector<double>& v) {
                           double best = action_value(model, v, s, 0, config.gamma);
                           for (int a = 1; a < num_actions; ++a) {
                             best = std::max(best, action_value(model, v, s, a, config.gamma));
                           }
                           return best;
                         });
  result.greedy_actions = greedy_actions(model, result.values, config.gamma);
  result.policy.num_actions = num_actions;
  result.policy.probabilities.assign(static_cast<std::size_t>(n) * num_actions, 0.0);
  for (int s = 0; s < n; ++s) {
    if (result.greedy_actions[s] >= 0) {
      result.policy
          .probabilities[static_cast<std::size_t>(s) * num_actions + result.greedy_actions[s]] =
          1.0;
    }
  }
  return result;
}

}  // namespace coral::algos::dp
