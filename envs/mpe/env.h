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

/// An episode's start as a reference file gives it (MPE2's state after reset_world).
struct StartState {
  std::span<const Vec2> agent_pos, agent_vel;
  std::span<const Vec2> other_pos;  ///< the other entities' (their velocities are 0)
  std::span<const double> agent_c;  ///< dim_c per agent; empty for zeros
  std::span<const int> ints;        ///< the scenario's memory; empty for zeros
  std::span<const double> reals;
};

class Env {
 public:
  explicit Env(std::shared_ptr<const Scenario> scenario);

  const Scenario& scenario() const { return *scenario_; }
  int num_agents() const { return scenario_->agents(); }
  /// Numbers per observation, the same for every agent (throws core::Error where they differ).
  int observation_size() const { return scenario_->observation_size(); }
  int observation_size(int agent) const { return scenario_->observation_size(agent); }
  /// Numbers in every agent's observation.
  int observation_total() const { return static_cast<int>(scratch_.size()); }

  /// New episode placed by the scenario from core::Rng(seed); the scenario's draws during the
  /// episode continue that stream.
  void reset(std::uint64_t seed);
  /// New episode from a given state; throws core::Error for a count that does not fit.
  void set_state(const StartState& state);
  void set_state(std::span<const Vec2> agent_pos, std::span<const Vec2> agent_vel,
                 std::span<const Vec2> other_pos) {
    StartState state;
    state.agent_pos = agent_pos;
    state.agent_vel = agent_vel;
    state.other_pos = other_pos;
    set_state(state);
  }
  /// The scenario's draws come from `draws` (a recording) instead of the episode's stream until
  /// the next reset; null for the stream. Not owned.
  void set_draws(Draws* draws) { draws_ = draws; }
  /// The curriculum stage (MPE2's set_curriculum_stage: clamped to the scenario's stages).
  void set_curriculum_stage(int stage);
  int curriculum_stage() const { return worlds_.stage(); }

  /// One step with discrete actions, one per agent (world.h: movement + 5 × word); throws
  /// core::Error naming the agent for a number outside its choices.
  void step(std::span<const int> actions);
  /// One step with continuous actions, world().action_width() numbers (each agent's movement 5,
  /// then its word's dim_c; clipped to [0, 1]).
  void step_continuous(std::span<const float> actions);

  /// Agent i's observation into `out` (observation_size(i) numbers). The scenario computes every
  /// agent's to give one: for all of them, call observe_all once.
  void observe(int agent, std::span<float> out) const;
  /// Every agent's observation, agent after agent (observation_total() numbers).
  void observe_all(std::span<float> out) const;
  /// The rewards of the last step, one per agent.
  const std::vector<double>& rewards() const { return rewards_; }
  /// Agent i's collisions after the last step (Scenario::collisions).
  int collisions(int agent) const { return scenario_->collisions(worlds_, 0, agent); }
  /// Steps since the reset; the episode is truncated when it reaches max_cycles.
  int steps() const { return steps_; }
  bool truncated() const { return steps_ >= scenario_->max_cycles(); }
  /// The scenario ended the episode at the last step (before max_cycles).
  bool terminated() const { return terminated_; }
  /// The episode has ended, either way.
  bool done() const { return terminated_ || truncated(); }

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
  core::Rng rng_{0};
  Draws* draws_ = nullptr;
  int steps_ = 0;
  bool terminated_ = false;
};

}  // namespace coral::envs::mpe
