#pragma once
/// \file
/// One environment of an MPE scenario (scenario.h), stepped as MPE2's parallel API steps it: all
/// agents act at once, every agent is rewarded, and the max_cycles-th step truncates the episode
/// (MPE2 never terminates one). Batch (batch.h) is the same for E environments at once; both run
/// the same world and scenario code, so a batch's environment e equals an Env given the same
/// episode seeds and actions (batch_test).

#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "envs/mpe/scenario.h"

namespace coral::envs::mpe {

class Env {
 public:
  explicit Env(std::shared_ptr<const Scenario> scenario);

  const Scenario& scenario() const { return *scenario_; }
  int num_agents() const { return scenario_->agents(); }
  /// Numbers per observation.
  int observation_size() const { return scenario_->observation_size(); }

  /// New episode placed by the scenario from core::Rng(seed).
  void reset(std::uint64_t seed);
  /// New episode from a given state (a reference file's initial_state): the agents' positions
  /// and velocities, then the other entities' positions (their velocities 0).
  void set_state(std::span<const Vec2> agent_pos, std::span<const Vec2> agent_vel,
                 std::span<const Vec2> other_pos);

  /// One step with discrete actions (0 none, 1 −x, 2 +x, 3 −y, 4 +y), one per agent; throws
  /// core::Error naming the agent for another number.
  void step(std::span<const int> actions);
  /// One step with continuous actions, 5 per agent (a[0] ignored; clipped to [0, 1]).
  void step_continuous(std::span<const float> actions);

  /// Agent i's observation into `out` (observation_size() numbers). The scenario computes every
  /// agent's to give one: for all of them, call observe_all once.
  void observe(int agent, std::span<float> out) const;
  /// Every agent's observation, agent after agent (num_agents() × observation_size()).
  void observe_all(std::span<float> out) const;
  /// The rewards of the last step, one per agent.
  const std::vector<double>& rewards() const { return rewards_; }
  /// Agent i's collisions after the last step (Scenario::collisions).
  int collisions(int agent) const { return scenario_->collisions(worlds_, 0, agent); }
  /// Steps since the reset; the episode is truncated when it reaches max_cycles.
  int steps() const { return steps_; }
  bool truncated() const { return steps_ >= scenario_->max_cycles(); }

  /// The world (one of them).
  const Worlds& world() const { return worlds_; }
  Vec2 position(int entity) const { return worlds_.position(0, entity); }
  Vec2 velocity(int entity) const { return worlds_.velocity(0, entity); }
  /// The force of agent i's last action (u × sensitivity).
  Vec2 action_force(int agent) const { return worlds_.action_force(0, agent); }

 private:
  void finish_step();

  std::shared_ptr<const Scenario> scenario_;
  Worlds worlds_;
  std::vector<double> rewards_;
  mutable std::vector<float> scratch_;  // observe's, one agent's out of all
  int steps_ = 0;
};

}  // namespace coral::envs::mpe
