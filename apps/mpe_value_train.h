#pragma once
/// \file
/// `coral mpe train --algo iql|vdn|qmix`: value-based learning (algos/marl/value_decomposition.h)
/// on any MPE scenario with discrete actions, through the learners' interface (mpe::Batch). Writes
/// the run folder: config.json, metrics.csv (one row per report: env_steps, updates, episodes,
/// mean_return, epsilon, loss), summary.json, and one greedy shared-actor policy per group of
/// agents: policy.json where every agent is of one group, else policy_GROUP.json for each.

#include <cstdint>
#include <optional>
#include <string>

#include "apps/mpe_scenes.h"

namespace coral::apps {

struct ValueTrainArgs {
  std::string algo = "qmix";
  ScenarioArgs scenario;
  std::optional<int> agents;
  std::optional<long long> steps;
  std::optional<int> envs, hidden, batch;
  std::optional<float> lr;
  int threads = 1;
  std::uint64_t seed = 0;
  std::string out;
  bool json = false;
};

void run_value_train(const ValueTrainArgs& args);

}  // namespace coral::apps
