#pragma once
/// \file
/// One-step actor–critic with linear function approximation (thesis §2.3.6, SPEC §2.3;
/// Sutton & Barto §13.5): a softmax actor over θᵀx(s, a) with the bearing features, a linear
/// critic v(s) = wᵀ[1, d(s, goal), d(s, obstacle)]/d_max, δ = r + γ v(s') − v(s) (δ = r − v(s)
/// at a terminal step), w ← w + α_w δ ∇v(s), θ ← θ + α_θ δ ∇ln π(a | s) (thesis eq. 2.42).

#include <cstdint>
#include <vector>

#include "algos/linear/grid_features.h"
#include "algos/tabular.h"
#include "policy/linear.h"

namespace coral::algos::linear {

/// Defaults: SPEC §2.3 (α = 0.1 for both, γ = 0.9, 100 000 episodes). Where the thesis is
/// silent: θ and w start at 0 (a uniform policy); the actor's step is not discounted by γᵗ
/// (the thesis' eq. 2.42, unlike Sutton & Barto's I factor); the critic is updated with the same
/// δ as the actor, both computed before either update.
struct ActorCriticConfig {
  double actor_alpha = 0.1;
  double critic_alpha = 0.1;
  double gamma = 0.9;
  int episodes = 100'000;
  std::uint64_t seed = 0;
};

/// What actor–critic returns.
struct ActorCriticResult {
  policy::SoftmaxLinearPolicy actor{policy::BearingFeatures::kSize, envs::kNumActions};
  std::vector<double> critic = std::vector<double>(policy::DistanceFeatures::kSize, 0.0);
  std::vector<EpisodeRecord> episodes;
  std::uint64_t total_steps = 0;
};

/// Trains on `world` (whose start rule is the world's; the thesis uses random starts).
ActorCriticResult train_actor_critic(envs::GridWorld& world, const ActorCriticConfig& config,
                                     const EpisodeCallback& on_episode = {});

}  // namespace coral::algos::linear
