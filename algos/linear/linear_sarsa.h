#pragma once
/// \file
/// Episodic semi-gradient Sarsa with linear function approximation (thesis §2.3.4, SPEC §2.3;
/// Sutton & Barto §10.1): q(s, a) = wᵀx(s, a) over the bearing features of the goal and the
/// obstacle, w ← w + α [r + γ q(s', a') − q(s, a)] x(s, a), target r at a terminal step; a step
/// cut by the cap bootstraps as usual.

#include <cstdint>
#include <vector>

#include "algos/linear/grid_features.h"
#include "algos/tabular.h"
#include "policy/linear.h"

namespace coral::algos::linear {

/// Defaults: SPEC §2.3. Where the thesis is silent: `test_epsilon` is the ε the learned policy
/// is evaluated with (SPEC: 0.3); the initial weights are U(initial_low, initial_high) (SPEC:
/// U(0,1)).
struct LinearSarsaConfig {
  double alpha = 0.1;
  double gamma = 0.9;
  ThesisEpsilon epsilon{0.8, 0.3};
  int episodes = 100'000;
  double initial_low = 0.0;
  double initial_high = 1.0;
  double test_epsilon = 0.3;
  std::uint64_t seed = 0;
};

/// What linear Sarsa returns.
struct LinearSarsaResult {
  policy::LinearActionValues values{policy::BearingFeatures::kSize, envs::kNumActions};
  std::vector<EpisodeRecord> episodes;
  std::uint64_t total_steps = 0;
};

/// Trains on `world` (whose start rule is the world's; the thesis uses random starts).
LinearSarsaResult train_linear_sarsa(envs::GridWorld& world, const LinearSarsaConfig& config,
                                     const EpisodeCallback& on_episode = {});

}  // namespace coral::algos::linear
