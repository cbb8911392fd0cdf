#pragma once
/// \file
/// MAPPO and IPPO for discrete actions on any rl::MultiAgentBatch (Yu et al. 2022, "The
/// Surprising Effectiveness of PPO in Cooperative Multi-Agent Games"), written once against the
/// interface, from PPO's pieces (algos/marl/ppo.h): rollouts of `rollout` steps of every
/// environment, GAE(λ) per agent, advantages normalized over the rollout, the clipped surrogate
/// with an entropy bonus, values on normalized targets (ValueNorm) with the clipped Huber loss,
/// Adam, gradient norms clipped.
///
/// Agents: one actor per group of the batch (parameter sharing within the group: an MLP on the
/// agent's own observation, categorical over the group's actions, masked where the batch has
/// masks), and one critic per group: MAPPO's on the global state and the agent's one-hot index
/// in its group (for a group of more than one; the agent-specific global state of Yu et al. §4),
/// IPPO's on the agent's own observation; each agent's value and advantages on its own reward,
/// so the teams of mixed and competitive scenarios each learn their own side.
///
/// Defaults: the MAPPO paper's MPE settings where they carry over (mappo.h names them: learning
/// rates 7e-4, clip 0.2, value clip 0.2, entropy 0.01, γ 0.99, λ 0.95, Huber δ 10, gradient norm
/// 10, 2 × 64 ReLU units, orthogonal initialization, 10 epochs) with coral's recipe's 32
/// environments (algos/marl/presets.h) and 4 minibatches per epoch, measured (bench/RESULTS.md):
/// on simple_speaker_listener 3 M steps gave −15.7 per agent with 5 epochs of one minibatch (the
/// simple_spread recipe's), −16.8 with the paper's 128 environments and 10 epochs, −7.7 with
/// these (simple_reference: −18.3 and −18.9, one seed each). A rollout is one episode (the
/// batch's step cap), and an episode's end, cap or termination, ends its returns.
///
/// Reproducible: actions drawn from a stream per environment, minibatches from one stream, the
/// learner on one thread: the same seed gives the same networks whatever the batch's threads.

#include <cstdint>
#include <functional>
#include <vector>

#include "algos/marl/mappo.h"
#include "core/json.h"
#include "policy/shared_actor_file.h"
#include "rl/multi_agent_batch.h"

namespace coral::algos::marl {

struct PpoLearnerConfig : PpoSettings {
  PpoVariant variant = PpoVariant::kMappo;
  long long env_steps = 3'000'000;
  int envs = 32;    ///< the batch's environments
  int rollout = 0;  ///< steps per rollout; 0: the batch's step cap (one episode)
  int epochs = 10;
  int minibatches = 4;
  std::uint64_t seed = 0;
  void validate() const;  ///< throws core::Error naming the field
  core::Json to_json() const;
};

/// One update's numbers.
struct PpoLearnerReport {
  int update = 0;
  long long env_steps = 0;
  int episodes = 0;        ///< episodes that ended in the rollout
  double mean_return = 0;  ///< per agent per episode, of those
  double entropy = 0;      ///< mean policy entropy in the rollout
  double seconds = 0, update_seconds = 0;
};

struct PpoLearnerResult {
  std::vector<policy::SharedActorPolicy> actors;  ///< one greedy actor per group
  std::vector<PpoLearnerReport> reports;
};

/// Trains on `batch` (discrete actions; its spec().envs must be config.envs). Throws core::Error
/// for a continuous batch or a config that does not fit it.
PpoLearnerResult train_ppo_learner(
    rl::MultiAgentBatch& batch, const PpoLearnerConfig& config,
    const std::function<void(const PpoLearnerReport&)>& on_report = {});

}  // namespace coral::algos::marl
