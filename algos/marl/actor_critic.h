#pragma once
/// \file
/// Off-policy actor–critics for continuous actions on any rl::MultiAgentBatch (written once
/// against the interface):
///  - MADDPG: a deterministic actor per agent, μ(o_i), trained through a centralized critic
///    Q_i(s, a_1 … a_N) that sees every agent's action (Lowe et al. 2017, "Multi-Agent
///    Actor-Critic for Mixed Cooperative-Competitive Environments", §4.2, Algorithm 1: critic on
///    y = r_i + γ·Q′_i(s′, μ′(o′)), actor on ∇_{a_i} Q_i at a_i = μ(o_i), soft target updates);
///  - MATD3: MADDPG with TD3's twin critics (the smaller target), clipped noise on the target
///    action and the actor and targets updated every `policy_delay` critic updates (Ackermann et
///    al. 2019, "Reducing Overestimation Bias in Multi-Agent Domains Using Double Centralized
///    Critics", §4; Fujimoto et al. 2018, §4–5);
///  - MASAC: a squashed-Gaussian actor with entropy regularization and twin critics, the
///    temperature α tuned toward a target entropy (Haarnoja et al. 2018, "Soft Actor-Critic
///    Algorithms and Applications", §4–5, Eq. 26 for the tanh correction), the critic
///    centralized as MADDPG's (BenchMARL's MASAC, Bettini et al. 2024).
/// With `centralized` false each critic sees only its agent's observation and action: IDDPG,
/// ITD3 and ISAC.
///
/// Agents: one actor and one critic (two for the twins) per group of the batch, shared by the
/// group's agents (parameter sharing); a centralized critic's input is the global state, the joint
/// action and the agent's one-hot index in its group (for a group of more than one), its output
/// Q_i for that agent's own reward. An actor's outputs u map to the action by
/// a = low + (high − low)·(tanh(u) + 1)/2 (the group's bounds); MASAC's actor has a mean and a
/// log standard deviation (clamped to [−20, 2]) per number, and draws a = squash(μ + σ·ε).
/// The actor's loss of a group is −Q_i with the group's actions from its current actor and every
/// other group's from the replay.
///
/// Exploration: uniform random actions for the first `warmup` transitions (TD3's start steps),
/// then MADDPG's and MATD3's actions with Gaussian noise of σ = exploration_noise·(high − low),
/// clipped; MASAC samples its policy.
///
/// Defaults, measured on simple_spread (bench/RESULTS.md): γ 0.95, τ 0.01, 2 × 64 ReLU units,
/// gradient norm 0.5 (Lowe et al. 2017's settings); learning rates 1e-3 where Lowe et al. use
/// 1e-2 with one update per 100 samples (coral updates once per batch step of 16 environments);
/// minibatches of 256 transitions; standardized rewards, the step cap bootstrapped (MPE's
/// 25-step end is a time limit, and MADDPG's own code bootstraps through it).
///
/// Reproducible: streams for exploration, minibatches and the update's noise; the learner on one
/// thread, so the same seed gives the same networks whatever the batch's threads.

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "core/json.h"
#include "policy/shared_actor_file.h"
#include "rl/multi_agent_batch.h"

namespace coral::algos::marl {

enum class ActorCriticKind { kMaddpg, kMatd3, kMasac };

/// "maddpg", "matd3", "masac" (centralized critics), "iddpg", "itd3", "isac" (independent);
/// throws core::Error naming the alternatives.
struct ActorCriticName {
  ActorCriticKind kind;
  bool centralized;
};
ActorCriticName actor_critic_from_name(const std::string& name);
std::string actor_critic_name(ActorCriticKind kind, bool centralized);

struct ActorCriticConfig {
  ActorCriticKind kind = ActorCriticKind::kMaddpg;
  bool centralized = true;
  long long env_steps = 500'000;
  int envs = 16;
  int buffer = 200'000;
  int batch = 256;
  int warmup = 10'000;  ///< transitions with uniform random actions, before the first update
  float actor_lr = 1e-3f;
  float critic_lr = 1e-3f;
  float gamma = 0.95f;
  float tau = 0.01f;  ///< Polyak rate of the target networks
  float max_grad_norm = 0.5f;
  float exploration_noise = 0.1f;  ///< MADDPG/MATD3: σ of the acting noise, share of the range
  int policy_delay = 2;            ///< MATD3: critic updates per actor and target update
  float target_noise = 0.2f;       ///< MATD3: σ of the target action's noise, share of the range
  float target_noise_clip = 0.5f;  ///< MATD3: that noise clipped to ±this share of the range
  float alpha = 0.2f;              ///< MASAC: the temperature's start
  bool tune_alpha = true;          ///< MASAC: α tuned toward the target entropy
  float alpha_lr = 3e-4f;
  /// MASAC: the target entropy per action number (Haarnoja et al.'s −1 per dimension).
  float target_entropy = -1.0f;
  int hidden = 64;
  int layers = 2;
  bool standardize_rewards = true;
  bool bootstrap_truncation = true;
  long long report_every = 10'000;
  std::uint64_t seed = 0;
  void validate() const;  ///< throws core::Error naming the field
  core::Json to_json() const;
};

struct ActorCriticReport {
  long long env_steps = 0;
  long long updates = 0;
  int episodes = 0;
  double mean_return = 0;  ///< per agent per episode, of the episodes that ended (behaviour's)
  double critic_loss = 0;  ///< mean TD loss of the updates since the last report
  double actor_loss = 0;   ///< mean of the actors' losses since the last report
  double alpha = 0;        ///< MASAC: the first group's temperature now
  double seconds = 0;
  double update_seconds = 0;  ///< of which in updates
};

struct ActorCriticResult {
  /// One deterministic actor per group (MASAC's: the squashed mean).
  std::vector<policy::SharedActorPolicy> actors;
  std::vector<ActorCriticReport> reports;
};

/// One number of an actor's action: x = mean + e^{log_std}·eps (eps 0: MADDPG's and MATD3's
/// deterministic action), a = low + (high − low)·(tanh x + 1)/2, and for MASAC its term of
/// log π: log N(eps; 0, 1) − log_std − log(∂a/∂x + 1e-6) (Haarnoja et al. 2018, Eq. 26, with the
/// bounds' scale), with the derivatives the actor's gradient needs.
struct SquashedNumber {
  float action = 0;
  double log_prob = 0;
  double action_by_mean = 0, action_by_log_std = 0;
  double log_prob_by_mean = 0, log_prob_by_log_std = 0;
};
SquashedNumber squashed_number(float mean, float log_std, float eps, float low, float high);

/// Trains on `batch` (continuous actions; its spec().envs must be config.envs). Throws
/// core::Error for a discrete batch or a config that does not fit it.
ActorCriticResult train_actor_critic(
    rl::MultiAgentBatch& batch, const ActorCriticConfig& config,
    const std::function<void(const ActorCriticReport&)>& on_report = {});

}  // namespace coral::algos::marl
