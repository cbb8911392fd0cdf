#pragma once
/// \file
/// MAPPO and IPPO on MPE's simple_spread (Yu et al. 2022, "The Surprising Effectiveness of PPO
/// in Cooperative Multi-Agent Games"): one actor shared by every agent (parameter sharing; an MLP
/// on the agent's own observation, categorical over the 5 actions), trained with PPO's clipped
/// surrogate and an entropy bonus on rollouts of a batch of environments (envs/mpe/batch.h).
/// The critic: MAPPO's is centralized, on the global state (every agent's observation,
/// concatenated, as MAPPO's MPE "share_obs"); IPPO's sees the agent's own observation. Values are
/// learned on normalized targets (ValueNorm) with the clipped Huber loss; GAE(λ); advantages
/// normalized over the batch; Adam; gradient norms clipped.
///
/// Defaults are the MAPPO paper's for MPE (its Table of MPE hyperparameters and the authors'
/// train_mpe scripts): 128 rollout environments × 25 steps, 10 epochs of 1 minibatch, learning
/// rates 7e-4 (actor and critic), clip 0.2, entropy 0.01, γ 0.99, λ 0.95, Huber δ 10, gradient
/// norm 10, 64 ReLU units in 2 hidden layers, Adam ε 1e-5, orthogonal initialization (gain √2,
/// 0.01 for the logits). Departures, named: an MLP where the paper's MPE runs use a recurrent
/// policy, no LayerNorm of the inputs, and no bootstrap at the 25-step end of an episode (MAPPO's
/// default too: the time limit is treated as an end).
///
/// Named options beyond the paper's settings (bench/RESULTS.md measures them): `time_feature`
/// (the critic reads t/25), `critic = kPooled` (an order- and count-independent critic), and
/// fewer environments per update (`envs`), which trades rollout width for more updates per step,
/// and `assigned_landmark` (the actor reads the landmark the optimal assignment gives its agent).
///
/// Reproducible: actions are drawn from a stream per environment and minibatches from one
/// stream, so the same seed gives the same run whatever `threads`.

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "algos/marl/dense_net.h"
#include "algos/marl/ppo.h"
#include "core/json.h"
#include "envs/mpe/simple_spread.h"
#include "policy/shared_actor_file.h"

namespace coral::algos::marl {

enum class PpoVariant { kMappo, kIppo };
/// MAPPO's centralized critic: kConcat reads the global state as every agent's observation
/// concatenated (the MAPPO paper's MPE share_obs; one value per environment, tied to N and to
/// the agents' order); kPooled is algos/marl/pooled_critic.h on the entities each agent sees
/// plus the other agents' velocities (one value per agent, the same critic for any N and order).
enum class CriticKind { kConcat, kPooled };
/// "concat" or "pooled"; throws core::Error naming the alternatives.
CriticKind critic_kind_from_name(const std::string& name);
std::string critic_kind_name(CriticKind kind);
/// "mappo" or "ippo"; throws core::Error naming the alternatives.
PpoVariant ppo_variant_from_name(const std::string& name);
std::string ppo_variant_name(PpoVariant variant);

struct MappoConfig : PpoSettings {
  PpoVariant variant = PpoVariant::kMappo;
  CriticKind critic = CriticKind::kConcat;  ///< MAPPO's; IPPO's critic is on the own observation
  envs::mpe::SpreadConfig env;
  long long env_steps = 2'000'000;  ///< environment steps in all (each steps every agent)
  int envs = 128;                   ///< rollout environments
  int epochs = 10;
  int minibatches = 1;
  bool value_norm = true;
  /// The critic also reads the episode's elapsed fraction t/25 (Pardo et al. 2018, "Time Limits
  /// in Reinforcement Learning"): the 25-step end is in the returns but not in the observations,
  /// so without it the value cannot tell how many rewards are left. Off by default (the paper's).
  bool time_feature = false;
  /// The actor also reads the landmark its agent takes under the optimal assignment, computed
  /// from the agent's own observation (policy/spread_assignment.h; the policy file's
  /// "assigned-landmark" input), before the observation: the assignment baseline's allocation
  /// made decentralized, the moves learned. Off by default (the paper's actor).
  bool assigned_landmark = false;
  std::uint64_t seed = 0;
  int threads = 1;
  core::Json to_json() const;
};

/// One update's numbers (one rollout of every environment's episode, then the epochs).
struct MappoUpdate {
  int update = 0;                                  ///< 1-based
  long long env_steps = 0;                         ///< so far
  double mean_return = 0;                          ///< per agent, over the rollout's episodes
  double occupied = 0;                             ///< landmarks occupied at the episodes' ends
  double entropy = 0;                              ///< mean policy entropy in the rollout
  double seconds = 0;                              ///< wall time so far
  double rollout_seconds = 0, update_seconds = 0;  ///< where the time went so far
};

struct MappoResult {
  policy::SharedActorPolicy actor;
  std::vector<MappoUpdate> updates;
};

/// Trains; `on_update` (may be empty) sees every update as it ends.
MappoResult train_mappo(const MappoConfig& config,
                        const std::function<void(const MappoUpdate&)>& on_update = {});

}  // namespace coral::algos::marl
