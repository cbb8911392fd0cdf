#pragma once
/// \file
/// Value-based learning for discrete actions on any rl::MultiAgentBatch (written once against
/// the interface: every MPE scenario, the fleet arena, the coverage world):
///  - IQL: each agent learns its own Q on its own reward (Tan 1993, "Multi-Agent Reinforcement
///    Learning: Independent vs. Cooperative Agents"; deep, as in Tampuu et al. 2017);
///  - VDN: the team's Q_tot = Σ_i Q_i(o_i, a_i) learned on the team reward (Sunehag et al. 2018,
///    "Value-Decomposition Networks for Cooperative Multi-Agent Learning", §3);
///  - QMIX: Q_tot = mixer(Q_1 … Q_n; s), a network on the agents' Q whose weights come from
///    hypernetworks on the global state s, made non-negative by an absolute value so that
///    ∂Q_tot/∂Q_i ≥ 0 and the greedy joint action is every agent's greedy action (Rashid et al.
///    2018, "QMIX: Monotonic Value Function Factorisation for Deep Multi-Agent Reinforcement
///    Learning", §4.2, Fig. 2: w1 = |hyper(s)| (n × embed), b1 = hyper(s), ELU, w2 = |hyper(s)|,
///    and a state value V(s) through one hidden ReLU layer for the last bias).
///
/// Agents: one Q network per group of the batch (parameter sharing within a group: an MLP on the
/// agent's own observation, one output per action of the group's), so a group of N agents trains
/// one network for any N. VDN and QMIX decompose each team's value (rl::AgentGroup::team: one
/// team in the cooperative scenarios, the adversaries and the others in the mixed and competitive
/// ones), on the team's reward, the mean of its agents' rewards in the step (the per-agent scale
/// of the reported returns); QMIX has one mixer per team, each on the global state.
///
/// Targets: y = r + γ·(1 − terminated)·Q′(o′, a′), double Q (van Hasselt et al. 2016): the online
/// networks choose a′ among the allowed actions, the target networks value it; the step cap ends
/// the return like a termination unless `bootstrap_truncation` (then the final observation
/// bootstraps it: Pardo et al. 2018, "Time Limits in Reinforcement Learning"); the target networks
/// are copies refreshed every `target_interval` updates. Loss: the mean squared TD error; Adam; the
/// gradient's norm over every network together clipped to `max_grad_norm`.
///
/// Exploration: ε-greedy over each agent's allowed actions (the batch's masks), ε linear from
/// `epsilon_start` to `epsilon_end` over `epsilon_steps` environment steps. Replay: the last
/// `buffer` transitions (one per environment and batch step), minibatches drawn uniformly.
///
/// Defaults: PyMARL's QMIX settings where they carry over (Samvelyan et al. 2019, SMAC's
/// configuration; EPyMARL's MPE benchmark, Papoudakis et al. 2021): γ 0.99, learning rate 5e-4,
/// ε 1 → 0.05 over 50 000 steps, target networks every 200 updates, mixing embedding 32,
/// hypernetwork embedding 64, gradient norm 10, double Q. Departures, named: MLP agents of
/// 2 × 64 ReLU units where PyMARL's are recurrent (GRU), Adam where PyMARL uses RMSprop,
/// minibatches of 256 transitions where PyMARL's are 32 whole episodes, one update per batch step
/// of 16 environments where PyMARL updates once per episode.
///
/// Reproducible: one stream for exploration and one for the minibatches, the learner on one
/// thread; the batch's numbers do not depend on its threads (rl/batch_conformance.h), so the same
/// seed gives the same networks whatever the thread count.

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "core/json.h"
#include "policy/shared_actor_file.h"
#include "rl/multi_agent_batch.h"

namespace coral::algos::marl {

enum class ValueMixer { kIndependent, kSum, kQmix };
/// "iql", "vdn" or "qmix"; throws core::Error naming the alternatives.
ValueMixer value_mixer_from_name(const std::string& name);
std::string value_mixer_name(ValueMixer mixer);

struct ValueDecompositionConfig {
  ValueMixer mixer = ValueMixer::kQmix;
  long long env_steps = 500'000;  ///< environment steps in all (each steps every agent)
  int envs = 16;                  ///< environments stepped together (the batch's)
  int buffer = 100'000;           ///< transitions kept
  int batch = 256;                ///< transitions per minibatch
  int warmup = 2'000;             ///< transitions collected before the first update
  float lr = 5e-4f;
  float gamma = 0.99f;
  float max_grad_norm = 10.0f;
  float epsilon_start = 1.0f;
  float epsilon_end = 0.05f;
  long long epsilon_steps = 50'000;
  int target_interval = 200;  ///< updates between copies into the target networks
  int hidden = 64;
  int layers = 2;
  int mixing_embed = 32;  ///< QMIX's mixing layer
  int hyper_embed = 64;   ///< QMIX's hypernetworks' hidden layer
  bool double_q = true;
  /// The updates read every reward standardized by the running mean and standard deviation of
  /// the rewards collected so far (EPyMARL's standardise_rewards, Papoudakis et al. 2021).
  bool standardize_rewards = true;
  /// An episode cut by the step cap bootstraps from its final observation (Pardo et al. 2018);
  /// off by default: the cap ends the return, as coral's MAPPO treats MPE's 25-step end.
  bool bootstrap_truncation = false;
  long long report_every = 10'000;  ///< environment steps between reports
  std::uint64_t seed = 0;
  /// Throws core::Error naming the field that is wrong.
  void validate() const;
  core::Json to_json() const;
};

/// What the runs reports every report_every environment steps.
struct ValueReport {
  long long env_steps = 0;
  long long updates = 0;
  int episodes = 0;        ///< episodes that ended since the last report
  double mean_return = 0;  ///< per agent per episode, of those (ε-greedy behaviour)
  double epsilon = 0;
  double loss = 0;            ///< mean TD loss of the updates since the last report
  double seconds = 0;         ///< wall time so far
  double update_seconds = 0;  ///< of which in updates
};

struct ValueDecompositionResult {
  /// One greedy actor per group of the batch (the group's Q network: argmax over its outputs).
  std::vector<policy::SharedActorPolicy> actors;
  std::vector<ValueReport> reports;
};

/// Trains on `batch` (its spec().envs must be config.envs; discrete actions). `on_report` (may be
/// empty) sees every report as it is made. Throws core::Error for a continuous batch or a config
/// that does not fit it.
ValueDecompositionResult train_value_decomposition(
    rl::MultiAgentBatch& batch, const ValueDecompositionConfig& config,
    const std::function<void(const ValueReport&)>& on_report = {});

}  // namespace coral::algos::marl
