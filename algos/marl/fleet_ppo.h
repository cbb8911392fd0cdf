#pragma once
/// \file
/// MAPPO and IPPO on the arena at fleet scale (envs/fleet/fleet.h, issue 15): one actor shared by
/// every robot (an MLP on the robot's goal-conditioned local observation, categorical over the 5
/// actions), so the network is the same for any team size, and a curriculum over the team size.
///
/// The PPO pieces are algos/marl/ppo.h's, put together as in MAPPO (Yu et al. 2022): rollouts of
/// `rollout` steps in E environments at once (episodes run across rollouts; the value after the
/// rollout's last step bootstraps it, GAE(λ) stops at every episode's end, a timeout included),
/// clipped surrogate, entropy bonus, value normalization with the clipped Huber loss, advantages
/// normalized over the batch, Adam, gradient norms clipped, minibatch epochs.
///
/// The critics do not depend on the robots' order or count: IPPO's reads the robot's own
/// observation; MAPPO's reads it and the team's state summarized in FleetBatch::team_features
/// (elapsed time, fraction of goals held, mean goal distance, closest pair, crowding) — a pooled
/// global state, so a critic trained at N = 2 still reads N = 64.
///
/// Curriculum over N (Long et al. 2020, "Evolutionary Population Curriculum"; GPG's 3 → 100
/// robots): the stages' team sizes run in order, each for an equal share of the robot-steps,
/// with E = robots_per_step / N environments so every rollout has the same number of samples.
///
/// Defaults: the MAPPO paper's MPE settings where they carry over (learning rates 7e-4, clip 0.2,
/// entropy 0.01, γ 0.99, λ 0.95, Huber δ 10, gradient norm 10, 2 × 64 ReLU units, Adam ε 1e-5,
/// orthogonal initialization); departures, for episodes of tens of steps rather than 25: 5 epochs
/// of 4 minibatches over a rollout of 64 steps × 256 robots.
///
/// Reproducible: actions are drawn from one stream per environment (seed, stage, environment)
/// and minibatches from one stream, and the minibatch gradient is summed over fixed shards in
/// order, so the same seed gives the same policy whatever `threads`.

#include <cstdint>
#include <functional>
#include <vector>

#include "algos/marl/mappo.h"
#include "core/json.h"
#include "envs/fleet/fleet.h"
#include "policy/shared_actor_file.h"

namespace coral::algos::marl {

struct FleetPpoConfig : PpoSettings {
  PpoVariant variant = PpoVariant::kMappo;
  envs::fleet::FleetConfig env;  ///< env.robots is the last stage's team size
  /// Team sizes trained before env.robots, in order (empty: no curriculum).
  std::vector<int> curriculum;
  long long robot_steps = 4'000'000;  ///< robot-steps in all, over the stages
  int robots_per_step = 256;          ///< robots stepped per rollout step (E = this / N)
  int rollout = 64;                   ///< steps per rollout
  int epochs = 5;
  int minibatches = 4;
  std::uint64_t seed = 0;
  int threads = 1;
  /// Throws core::Error naming the field that is wrong.
  void validate() const;
  core::Json to_json() const;
};

/// One update's numbers: the rollout's finished episodes, then the epochs.
struct FleetPpoUpdate {
  int update = 0;             ///< 1-based, over the stages
  int robots = 0;             ///< this stage's team size
  long long env_steps = 0;    ///< team steps so far (each steps every robot of a team)
  long long robot_steps = 0;  ///< so far
  int episodes = 0;           ///< episodes that ended in this rollout
  double success_rate = 0;    ///< of those
  double collision_rate = 0;  ///< of those
  double mean_steps = 0;      ///< of those
  double mean_return = 0;     ///< per robot, of those
  double entropy = 0;         ///< mean policy entropy in the rollout
  double seconds = 0;         ///< wall time so far
  double rollout_seconds = 0, update_seconds = 0;
};

struct FleetPpoResult {
  policy::SharedActorPolicy actor;
  std::vector<FleetPpoUpdate> updates;
};

/// Trains; `on_update` (may be empty) sees every update as it ends.
FleetPpoResult train_fleet_ppo(const FleetPpoConfig& config,
                               const std::function<void(const FleetPpoUpdate&)>& on_update = {});

/// How a policy does on `episodes` episodes of `env` (random goals and starts from `seed`; each
/// environment of the batch plays exactly one episode, so short episodes are not favoured).
/// Actions are drawn from softmax(logits), as the policy was trained and as `coral arena eval`
/// runs the thesis' policies; `greedy` takes the most probable action instead.
struct FleetEvaluation {
  int episodes = 0;
  double success_rate = 0, collision_rate = 0, timeout_rate = 0;
  double mean_steps = 0;          ///< over every episode, whatever its end
  double mean_success_steps = 0;  ///< over the successes (0 without one)
  core::Json to_json() const;
};
/// The platform's recovery for robots the shield holds (robots/agents/fleet_robot_agent.h), as
/// an evaluation option of the assigned task (the robot's goal) and of the any task with free
/// goals (the first goal the robot sees: the nearest no other robot claims): a robot off that
/// goal that has not moved for
/// `escape_after` steps follows a detour planned breadth-first around the robots as they stand
/// (policy::fleet_detour, within `detour_radius` moves), each move taken while the shield's rule
/// allows it; with no detour nearer its goal, `escape_moves` moves in a random allowed direction.
/// escape_after = 0 (the default) is the policy alone.
struct FleetRecovery {
  int escape_after = 0;
  int detour_radius = 15;
  int escape_moves = 5;
};
FleetEvaluation evaluate_fleet(policy::SharedActorPolicy policy,
                               const envs::fleet::FleetConfig& env, int episodes,
                               std::uint64_t seed, bool greedy = false,
                               const FleetRecovery& recovery = {});

}  // namespace coral::algos::marl
