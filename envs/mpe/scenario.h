#pragma once
/// \file
/// An MPE scenario: what its worlds are made of, how an episode starts, what each agent observes
/// and what it is rewarded (MPE2's `BaseScenario`: make_world, reset_world, observation, reward).
/// The physics is the world's (world.h); a scenario only reads and places entities, so a new MPE
/// scenario (simple_tag, simple_reference, …) is a new subclass, not a copy of the environment.
/// Env (env.h) plays one world of a scenario, Batch (batch.h) E of them at once.
///
/// A scenario is immutable once made and shared by every environment that plays it; its methods
/// are called for one world at a time and may run for different worlds on different threads.

#include <memory>
#include <string>

#include "core/rng.h"
#include "envs/mpe/world.h"

namespace coral::envs::mpe {

class Scenario {
 public:
  virtual ~Scenario() = default;

  /// MPE2's name, e.g. "simple_spread_v3".
  virtual std::string name() const = 0;
  /// The entities, agents first.
  virtual const WorldSpec& world() const = 0;
  int agents() const { return world().agents; }
  /// Numbers in one agent's observation.
  virtual int observation_size() const = 0;
  /// Parallel steps in an episode; the last one is truncated.
  virtual int max_cycles() const = 0;
  /// Box(0, 1, (5,)) actions instead of Discrete(5).
  virtual bool continuous_actions() const = 0;

  /// Places world e's entities for a new episode (velocities are already 0).
  virtual void reset(Worlds& worlds, int e, core::Rng& rng) const = 0;
  /// Every agent's observation of world e, agent after agent (agents × observation_size()).
  virtual void observe(const Worlds& worlds, int e, float* out) const = 0;
  /// Every agent's reward after world e's step (agents numbers).
  virtual void reward(const Worlds& worlds, int e, double* out) const = 0;
  /// What MPE2's benchmark_data counts for agent i, where the scenario has it (simple_spread:
  /// the other agents it collides with); 0 otherwise.
  virtual int collisions(const Worlds& /*worlds*/, int /*e*/, int /*agent*/) const { return 0; }
};

}  // namespace coral::envs::mpe
