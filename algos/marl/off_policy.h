#pragma once
/// \file
/// What every off-policy learner on an rl::MultiAgentBatch shares (value decomposition,
/// algos/marl/value_decomposition.h; the actor–critics, algos/marl/actor_critic.h): the replay of
/// the last transitions, and the loop that steps the batch, stores each environment's step,
/// updates once per batch step and reports.
///
/// Replay (MultiAgentReplay): arrays allocated once; slot k holds one environment's step: the
/// observations before and after it (the final observation where the episode ended), the global
/// states likewise, the actions (discrete [agent] or continuous [action_total]), every agent's
/// reward, whether each agent's return ends there (a termination, or the step cap unless the
/// truncation bootstraps: Pardo et al. 2018, "Time Limits in Reinforcement Learning"), and the
/// action masks after it. Rewards can be read standardized by the running mean and deviation of
/// every reward stored so far (EPyMARL's standardise_rewards, Papoudakis et al. 2021).
///
/// Loop (run_off_policy): per batch step, the learner acts on every environment's observations,
/// the batch steps (auto-reset), the step is stored, episodes that ended add their mean-over-agents
/// return to the report; once the replay holds a minibatch and the warm-up, one update; a report
/// every `report_every` environment steps and at the end. Allocates nothing per step.

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/error.h"
#include "core/json.h"
#include "rl/multi_agent_batch.h"

namespace coral::algos::marl {

struct MultiAgentReplay {
  MultiAgentReplay(const rl::BatchSpec& spec, int capacity, bool standardize);
  /// The slot the next transition goes to (the oldest once full).
  std::size_t push();
  /// Reward k ([slot][agent]) as the updates read it.
  double reward(std::size_t k) const;
  /// Adds a reward to the running moments (Welford).
  void saw(double x);

  int capacity, size = 0, next = 0;
  /// Numbers per slot: observations, state, agents, masks, continuous actions.
  std::size_t obs, state, agents, masks, width;
  bool standardize;
  double seen = 0, mean = 0, squares = 0;
  std::vector<float> o, o2, s, s2, r, continuous;
  std::vector<int> a;
  std::vector<std::uint8_t> terminated, m2;
};

/// How long, and when to update and report.
struct OffPolicySchedule {
  long long env_steps = 0;
  int batch = 0;   ///< transitions per minibatch: no update before the replay holds one
  int warmup = 0;  ///< transitions before the first update
  long long report_every = 0;
  bool bootstrap_truncation = false;
};

/// What the loop measured since its last report.
struct OffPolicyProgress {
  long long env_steps = 0;
  int episodes = 0;           ///< episodes that ended since the last report
  double mean_return = 0;     ///< per agent per episode, of those (the behaviour's)
  double seconds = 0;         ///< wall time so far
  double update_seconds = 0;  ///< of which in the learner's updates
};

/// A learner the loop drives.
class OffPolicyLearner {
 public:
  virtual ~OffPolicyLearner() = default;
  /// Actions for every environment ([env][agent] for a discrete batch into `discrete`, [env]
  /// [action_total] for a continuous one into `continuous`) from the observations, states and
  /// masks now; `env_steps` so far (for schedules).
  virtual void act(long long env_steps, std::span<const float> observations,
                   std::span<const float> states, std::span<const std::uint8_t> masks,
                   std::span<int> discrete, std::span<float> continuous) = 0;
  /// One update from the replay.
  virtual void update(const MultiAgentReplay& replay) = 0;
  /// The loop's measurements at a report.
  virtual void report(const OffPolicyProgress& progress) = 0;
};

/// The observations of `group`'s agents in `rows` rows into columns (row r, the group's j-th
/// agent at column r·m + j); row r's observations (observation_total() numbers) start at
/// base + index·observation_total(), index picks[r], or r where `picks` is empty.
void gather_observations(const rl::BatchSpec& spec, const rl::AgentGroup& group, const float* base,
                         std::span<const std::size_t> picks, std::size_t rows,
                         Eigen::MatrixXf& out);
/// The rows picks[k] of a [slot][width] array as the columns of `out`, in pick order.
void picked_columns(const std::vector<float>& source, std::size_t width,
                    std::span<const std::size_t> picks, Eigen::MatrixXf& out);

/// Throws core::Error naming `learner` unless the batch's actions are of its kind (`continuous`)
/// and the batch has the configuration's `envs` environments (every learner on the interface).
void require_fitting_batch(const rl::BatchSpec& spec, const std::string& learner, bool continuous,
                           int envs);

/// What every off-policy configuration (ValueDecompositionConfig, ActorCriticConfig) shares:
/// its schedule, and the checks and JSON entries of its common fields (env_steps, envs, buffer,
/// batch, warmup, gamma, max_grad_norm, hidden, layers, standardize_rewards,
/// bootstrap_truncation, report_every, seed).
template <class Config>
OffPolicySchedule schedule_of(const Config& c) {
  return {c.env_steps, c.batch, c.warmup, c.report_every, c.bootstrap_truncation};
}
template <class Config>
void check_shared_fields(const Config& c, const core::FieldCheck& need) {
  need(c.env_steps >= 1, "env_steps", "must be at least 1");
  need(c.envs >= 1, "envs", "must be at least 1");
  need(c.batch >= 1, "batch", "must be at least 1");
  need(c.buffer >= c.batch, "buffer", "must hold at least one minibatch (batch)");
  need(c.warmup >= 0, "warmup", "must not be negative");
  need(c.gamma >= 0 && c.gamma <= 1, "gamma", "must be in [0, 1]");
  need(c.hidden >= 1 && c.layers >= 1, "hidden and layers", "must be at least 1");
  need(c.report_every >= 1, "report_every", "must be at least 1");
}
template <class Config>
void add_shared_fields(const Config& c, core::Json& out) {
  out.update({{"env_steps", c.env_steps},
              {"envs", c.envs},
              {"buffer", c.buffer},
              {"batch", c.batch},
              {"warmup", c.warmup},
              {"gamma", c.gamma},
              {"max_grad_norm", c.max_grad_norm},
              {"hidden", c.hidden},
              {"layers", c.layers},
              {"activation", "relu"},
              {"standardize_rewards", c.standardize_rewards},
              {"bootstrap_truncation", c.bootstrap_truncation},
              {"seed", c.seed}});
}

/// Runs the schedule on `batch`, storing into `replay` (built for the batch's spec).
void run_off_policy(rl::MultiAgentBatch& batch, const OffPolicySchedule& schedule,
                    OffPolicyLearner& learner, MultiAgentReplay& replay);

}  // namespace coral::algos::marl
