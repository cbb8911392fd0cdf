#pragma once
/// \file
/// What `coral mpe train` was told (TrainArgs, for every --algo), and the learners that run on
/// any MPE scenario through the learners' interface (mpe::Batch, or TeamBatch with opponents):
///  - `--algo mappo|ippo` beyond simple_spread (algos/marl/ppo_learner.h);
///  - `--algo iql|vdn|qmix` (algos/marl/value_decomposition.h), discrete actions; metrics.csv has
///    env_steps, updates, episodes, mean_return, epsilon, loss;
///  - `--algo maddpg|matd3|masac|iddpg|itd3|isac` (algos/marl/actor_critic.h), continuous actions
///    (continuous_actions=true is implied); metrics.csv has env_steps, updates, episodes,
///    mean_return, critic_loss, actor_loss, alpha.
/// Both write the run folder: config.json, metrics.csv (one row per report), summary.json, and one
/// shared-actor policy per learning group of agents (greedy, or deterministic for continuous
/// actions): policy.json where every agent is of one group, else policy_GROUP.json for each.
/// With --opponent ROLE=SOURCE… those roles are played by SOURCE and only the others learn; in
/// the mixed and competitive scenarios without it every team learns at once, each on its own
/// rewards (VDN's and QMIX's team reward is the mean of the team's agents').

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "apps/mpe_scenes.h"

namespace coral::apps {

/// The preset, and every setting given on the command line (unset: the preset's,
/// algos/marl/presets.h, or the value-based learners' defaults).
struct TrainArgs {
  ScenarioArgs scenario;
  std::string preset = "coral";
  std::string algo = "mappo";
  std::string critic = "concat";
  std::optional<int> agents;
  std::optional<long long> steps;
  std::optional<int> envs, epochs, minibatches, hidden, batch, warmup;
  std::optional<float> lr, entropy;
  std::optional<bool> time_feature, assigned_landmark;
  /// --opponent ROLE=SOURCE entries: those roles played by SOURCE (a policy file, scripted or
  /// random) while the others learn (envs/mpe/team_batch.h).
  std::vector<std::string> opponents;
  int threads = 1;
  std::uint64_t seed = 0;
  std::string out;
  bool json = false;
};

/// --algo iql, vdn or qmix; throws CLI::ValidationError naming an option that is PPO's.
void run_value_train(const TrainArgs& args);
/// --algo maddpg, matd3, masac, iddpg, itd3 or isac; likewise.
void run_actor_critic_train(const TrainArgs& args);
/// --algo mappo or ippo on any scenario but simple_spread's recipe (or with --opponent): the PPO
/// learner on the interface (algos/marl/ppo_learner.h); metrics.csv has update, env_steps,
/// episodes, mean_return, entropy.
void run_ppo_train(const TrainArgs& args);

}  // namespace coral::apps
