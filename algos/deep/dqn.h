#pragma once
/// \file
/// Deep Q-network on the gridworld (thesis §2.3.5, SPEC §2.3; Mnih et al. 2015, Sutton & Barto
/// §16.5): an MLP over three one-hot planes (agent, goal, obstacle) gives one action value per
/// output; transitions go to a FIFO replay buffer and Q-learning targets r + γ max_a' q(s', a')
/// (r at a terminal step) are fitted by gradient steps on sampled transitions.
///
/// Two presets, both selectable: `thesis()` is the faithful one (2700-40-40-4 sigmoid, plain SGD
/// with rate 0.1, squared error, no target network, after each episode 3000 single-sample
/// updates once the 30 000-transition buffer is full, 20 000 episodes); `modern()` uses ReLU,
/// Adam, minibatches, the Huber loss, a target network and one update per step.

#include <cstdint>
#include <string>
#include <vector>

#include "algos/linear/grid_features.h"
#include "algos/tabular.h"
#include "policy/mlp.h"

namespace coral::algos::deep {

enum class DqnOptimizer { kSgd, kAdam };
enum class DqnLoss { kSquared, kHuber };

/// Defaults = `thesis()`. Where the thesis is silent (coral's choices): biases start at 0; the
/// squared error is ½(q − y)² on the taken action only; a step cut by the cap is not terminal
/// (it bootstraps); the learned policy is tested ε-greedily with ε = 0.3 as linear Sarsa.
struct DqnConfig {
  std::vector<int> hidden = {40, 40};
  policy::Activation activation = policy::Activation::kSigmoid;
  DqnOptimizer optimizer = DqnOptimizer::kSgd;
  double learning_rate = 0.1;
  DqnLoss loss = DqnLoss::kSquared;
  double huber_delta = 1.0;
  double gamma = 0.9;
  std::size_t replay_capacity = 30'000;
  /// Thesis schedule: after each episode, once the buffer is full, this many updates.
  int updates_per_episode = 3000;
  /// Modern schedule instead: one update every `steps_per_update` steps once `warmup`
  /// transitions are stored.
  bool update_every_step = false;
  int steps_per_update = 1;
  std::size_t warmup = 1000;
  /// Transitions per update; their gradients are averaged.
  int batch_size = 1;
  /// Copy the online network into the target network every this many updates; 0 = no target
  /// network (targets from the online network, as the thesis).
  int target_sync_interval = 0;
  ThesisEpsilon epsilon{0.8, 0.3};
  int episodes = 20'000;
  double test_epsilon = 0.3;
  std::uint64_t seed = 0;

  /// The faithful thesis preset (SPEC §2.3).
  static DqnConfig thesis() { return {}; }
  /// The modern preset (coral's choices): 64-64 ReLU, Adam 1e-3 (lazy in the one-hot first
  /// layer, as SparseAdam), batch 32, Huber loss (δ 1), target network synced every 250
  /// updates, an update after every step once 1000 transitions are stored, 600 episodes.
  static DqnConfig modern();
  /// "thesis" or "modern"; throws `core::Error` for another name.
  static DqnConfig preset(const std::string& name);
  /// Throws `core::Error` naming the field that is out of range.
  void validate() const;
};

/// What DQN returns.
struct DqnResult {
  policy::Mlp network{{1, 1}, policy::Activation::kIdentity};
  std::vector<EpisodeRecord> episodes;
  std::uint64_t total_steps = 0;
  std::uint64_t updates = 0;  ///< gradient steps
};

/// Trains on `world` (whose start rule is the world's; the thesis uses random starts).
DqnResult train_dqn(envs::GridWorld& world, const DqnConfig& config,
                    const EpisodeCallback& on_episode = {});

}  // namespace coral::algos::deep
