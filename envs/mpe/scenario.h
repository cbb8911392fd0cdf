#pragma once
/// \file
/// An MPE scenario: what its worlds are made of, how an episode starts, what each agent observes
/// and what it is rewarded (MPE2's `BaseScenario`: make_world, reset_world, observation, reward,
/// post_step, is_terminal). The physics is the world's (world.h); a scenario only reads and
/// places entities and keeps its memory (goals, keys, treasures) in the world's, so a new MPE
/// scenario is a new subclass, not a copy of the environment. Env (env.h) plays one world of a
/// scenario, Batch (batch.h) E of them at once; registry.h makes one by MPE2's name.
///
/// Agents may differ (MPE2's heterogeneous scenarios): each has its own name, observation size
/// and action space (world.h). Observations are written agent after agent, agent i's at
/// observation_offset(i); a scenario whose agents all observe as many numbers has
/// observation_size().
///
/// A scenario is immutable once made and shared by every environment that plays it; its methods
/// are called for one world at a time and may run for different worlds on different threads.

#include <memory>
#include <string>
#include <vector>

#include "core/rng.h"
#include "envs/mpe/world.h"

namespace coral::envs::mpe {

/// The numbers a scenario draws during an episode (collect_treasure's respawns): from the
/// environment's random stream when it plays, from a recording when it replays MPE2's episode.
class Draws {
 public:
  virtual ~Draws() = default;
  /// Uniform in [lo, hi).
  virtual double uniform(double lo, double hi) = 0;
  /// Uniform integer in [0, n).
  virtual int integer(int n) = 0;
};

/// Draws from a core::Rng.
class RngDraws final : public Draws {
 public:
  explicit RngDraws(core::Rng& rng) : rng_(rng) {}
  double uniform(double lo, double hi) override { return rng_.uniform(lo, hi); }
  int integer(int n) override { return static_cast<int>(rng_.uniform() * n); }

 private:
  core::Rng& rng_;
};

/// An entity's colour as MPE2 draws it (each channel 0..1; MPE2's `color`).
struct Colour {
  double r = 0.25, g = 0.25, b = 0.25;
};

/// A named part of the scenario's memory (world.h), as an episode file gives it.
struct MemoryField {
  std::string name;
  bool integer = true;  ///< in the world's ints, else its reals
  int offset = 0, count = 1;
};

class Scenario {
 public:
  virtual ~Scenario() = default;

  /// MPE2's name, e.g. "simple_spread_v3".
  virtual std::string name() const = 0;
  /// The entities, agents first.
  virtual const WorldSpec& world() const = 0;
  int agents() const { return world().agents; }
  /// Parallel steps in an episode; the last one is truncated.
  virtual int max_cycles() const = 0;
  /// Box(0, 1) actions instead of Discrete.
  virtual bool continuous_actions() const = 0;

  /// Agent i's name (MPE2's: agent_0, adversary_0, speaker_0, …).
  virtual std::string agent_name(int i) const { return "agent_" + std::to_string(i); }
  /// Numbers in agent i's observation.
  virtual int observation_size(int i) const = 0;
  /// Where agent i's observation starts in a world's (the sizes of the agents before it).
  int observation_offset(int i) const;
  /// Numbers in every agent's observation of a world.
  int observation_total() const { return observation_offset(agents()); }
  /// The size every agent observes; throws core::Error if the agents' differ.
  int observation_size() const;

  /// Places world e's entities for a new episode (velocities and communication are already 0)
  /// and sets its memory.
  virtual void reset(Worlds& worlds, int e, core::Rng& rng) const = 0;
  /// What every episode's start sets beyond the reset's draws, after reset() or a given state
  /// (simple_tag: the prey's speed for the curriculum stage).
  virtual void prepare(Worlds& /*worlds*/, int /*e*/) const {}
  /// What the scenario does after the physics and before the rewards (MPE2's post_step).
  virtual void post_step(Worlds& /*worlds*/, int /*e*/, Draws& /*draws*/) const {}
  /// Every agent's observation of world e, agent after agent (observation_total() numbers).
  virtual void observe(const Worlds& worlds, int e, float* out) const = 0;
  /// Every agent's reward after world e's step (agents numbers).
  virtual void reward(const Worlds& worlds, int e, double* out) const = 0;
  /// Whether world e's episode ends now (MPE2's is_terminal, after the rewards); checked only
  /// when the step does not truncate it.
  virtual bool terminal(const Worlds& /*worlds*/, int /*e*/) const { return false; }
  /// The parts of the memory an episode's start gives (MPE2's reset draws beyond positions).
  virtual std::vector<MemoryField> memory() const { return {}; }
  /// Curriculum stages (MPE2's CURRICULUM_STAGES; 1 for a scenario without curriculum).
  virtual int stages() const { return 1; }
  /// Entity m's colour in world e (MPE2's colours; they may depend on the reset's draws). By
  /// default MPE's blue for agents and dark grey for landmarks.
  virtual Colour colour(const Worlds& /*worlds*/, int /*e*/, int m) const {
    return m < agents() ? Colour{0.35, 0.35, 0.85} : Colour{0.25, 0.25, 0.25};
  }
  /// Whether entity m of world e is shown (collect_treasure hides a treasure that was taken).
  virtual bool visible(const Worlds& /*worlds*/, int /*e*/, int /*m*/) const { return true; }
  /// What MPE2's benchmark_data counts for agent i, where the scenario has it (simple_spread:
  /// the other agents it collides with); 0 otherwise.
  virtual int collisions(const Worlds& /*worlds*/, int /*e*/, int /*agent*/) const { return 0; }
};

/// An agent's role: its name without the trailing index ("adversary_0" → "adversary").
std::string role(const std::string& agent_name);
/// Whether a role is MPE2's adversary (agent.adversary: adversary, leadadversary, and
/// simple_crypto's eve): the team that plays against the others in the mixed and competitive
/// scenarios.
bool adversary_role(const std::string& role);

}  // namespace coral::envs::mpe
