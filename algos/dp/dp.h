#pragma once
/// \file
/// Dynamic programming on a finite MDP (thesis §2.3.1; Sutton & Barto §4.1–4.4): iterative
/// policy evaluation, policy iteration and value iteration, each with in-place (Gauss–Seidel,
/// states in index order: for the gridworld i outer, j inner) or synchronous (Jacobi) sweeps.
/// A sweep ends the iteration when the largest change of a value in it is below `theta`; the
/// count of sweeps includes that last one.

#include <vector>

#include "rl/tabular_model.h"

namespace coral::algos::dp {

enum class Sweep {
  kInPlace,     ///< each new value is used at once (the thesis' sweeps)
  kSynchronous  ///< a sweep reads only the previous sweep's values
};

/// A stochastic policy: `num_actions` probabilities per state, row by row.
struct StochasticPolicy {
  int num_actions = 0;
  std::vector<double> probabilities;
  double operator()(int state, int action) const {
    return probabilities[static_cast<std::size_t>(state) * num_actions + action];
  }
  /// The uniform random policy.
  static StochasticPolicy uniform(int num_states, int num_actions);
  /// The same action distribution in every state.
  static StochasticPolicy constant(int num_states, const std::vector<double>& distribution);
  /// The first most probable action of `state` (ties go to the first action).
  int argmax(int state) const;
};

struct EvaluationConfig {
  double gamma = 1.0;  ///< thesis: the random policy is evaluated undiscounted
  double theta = 1e-6;
  Sweep sweep = Sweep::kInPlace;
  int max_sweeps = 10'000'000;
};

struct PolicyIterationConfig {
  double gamma = 0.9;
  double theta = 1e-4;  ///< per evaluation
  Sweep sweep = Sweep::kInPlace;
  /// Reproduce the thesis' policy iteration (SPEC §2.1): a state leaves the initial stochastic
  /// policy only when its greedy action differs from that policy's argmax, so states whose best
  /// action is the argmax (−j) keep the stochastic policy for ever. Off = correct policy iteration.
  bool thesis_quirk = false;
  /// The policy every state starts on (thesis: 0.1, 0.2, 0.3, 0.4 over the action order).
  std::vector<double> initial_distribution = {0.1, 0.2, 0.3, 0.4};
  int max_improvements = 10'000;
};

struct ValueIterationConfig {
  double gamma = 0.9;
  double theta = 1e-4;
  Sweep sweep = Sweep::kInPlace;
  int max_sweeps = 10'000'000;
};

/// What a DP run produced.
struct DpResult {
  std::vector<double> values;       ///< v(s); 0 for terminal states
  std::vector<int> greedy_actions;  ///< greedy action per state w.r.t. `values` (−1 if terminal)
  StochasticPolicy policy;          ///< the policy whose values these are (PI) or the greedy one
  int sweeps = 0;                   ///< total sweeps (for PI: all evaluation sweeps)
  int improvements = 0;             ///< PI: number of policy-improvement steps
  bool converged = false;
};

/// q(s, a) = Σ p(s', r | s, a) [r + γ v(s')], with v(terminal) = 0.
double action_value(const rl::TabularModel& model, const std::vector<double>& values, int state,
                    int action, double gamma);

/// The greedy action per state (ties go to the first action); −1 for terminal states.
std::vector<int> greedy_actions(const rl::TabularModel& model, const std::vector<double>& values,
                                double gamma);

/// Iterative policy evaluation of `policy`, starting from `initial` (zeros if empty).
DpResult evaluate_policy(const rl::TabularModel& model, const StochasticPolicy& policy,
                         const EvaluationConfig& config = {}, std::vector<double> initial = {});

/// Policy iteration (evaluation warm-started from the previous values).
DpResult policy_iteration(const rl::TabularModel& model, const PolicyIterationConfig& config = {});

/// Value iteration.
DpResult value_iteration(const rl::TabularModel& model, const ValueIterationConfig& config = {});

}  // namespace coral::algos::dp
