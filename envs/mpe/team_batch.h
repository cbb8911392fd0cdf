#pragma once
/// \file
/// Some roles of an MPE scenario learning while the others are played by a fixed opponent: the
/// learners' interface (rl::MultiAgentBatch) over the learning agents only, E environments. The
/// opponent is the scenario's scripted baseline (scripted.h), a frozen team policy from a policy
/// file, or any other per-environment policy: at every step it chooses every agent's action from
/// the environment's state, and the learners' actions replace their own agents'.
///
/// - Agents: the learning ones, renumbered 0…L−1 in their order in the scenario, grouped by role
///   as mpe::Batch groups them (batch_spec); observations, rewards and flags are theirs.
/// - Global state: every agent's observation (opponents' included: the state a centralized critic
///   may see in training).
/// - Actions: discrete [env][learning agent]; continuous [env][the learning agents' action
///   numbers], the opponent's choices then made continuous by its own rule (a discrete opponent's
///   as one-hot actions, play.h's one_hot_policy).
/// - Auto-reset in the same step, seeds per environment (core::Rng::stream(seed, "mpe.team", e)),
///   one thread (the opponents' policies keep state per environment).

#include <cstdint>
#include <functional>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "core/rng.h"
#include "envs/mpe/env.h"
#include "envs/mpe/play.h"
#include "rl/multi_agent_batch.h"

namespace coral::envs::mpe {

/// Makes one environment's opponent (called once per environment: each keeps its own state).
/// For a discrete scenario `discrete`, for a continuous one `continuous` (or, without it,
/// `discrete` played as one-hot continuous actions).
struct Opponent {
  std::function<DiscretePolicy()> discrete;
  std::function<ContinuousPolicy()> continuous;
};

class TeamBatch final : public rl::MultiAgentBatch {
 public:
  /// `learning`: the roles that learn (the others are the opponent's). Throws core::Error naming
  /// a role the scenario does not have, or when every role or none learns.
  TeamBatch(std::shared_ptr<const Scenario> scenario, const std::set<std::string>& learning,
            const Opponent& opponent, int envs, std::uint64_t seed);

  const rl::BatchSpec& spec() const override { return spec_; }
  /// The learning agents' indices in the scenario, ascending.
  const std::vector<int>& learners() const { return learners_; }
  void reset(std::span<float> observations) override;
  void step(std::span<const int> actions, const rl::BatchStep& out) override;
  void step_continuous(std::span<const float> actions, const rl::BatchStep& out) override;
  void state(std::span<float> out) const override;

 private:
  void observe(int e, float* out) const;  // the learners' observations of environment e
  void learners_part(float* out) const;   // the learners' observations out of all_
  void finish(int e, const rl::BatchStep& out);
  void check_output(const rl::BatchStep& out) const;  // throws for a buffer of the wrong size

  std::shared_ptr<const Scenario> scenario_;
  std::vector<int> learners_;  // before spec_: the spec's construction fills it
  rl::BatchSpec spec_;
  std::vector<int> full_offset_;  // each agent's observation offset in the scenario's
  ActionLayout layout_;
  std::vector<Env> envs_;
  std::vector<DiscretePolicy> discrete_;
  std::vector<ContinuousPolicy> continuous_;
  std::vector<core::Rng> seeds_;
  std::vector<int> actions_;
  std::vector<float> numbers_;
  mutable std::vector<float> all_;
};

}  // namespace coral::envs::mpe
