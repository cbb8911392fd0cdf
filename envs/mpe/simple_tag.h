#pragma once
/// \file
/// MPE's predator–prey, `simple_tag_v3`, number for number with the maintained Python package
/// MPE2 (mpe2 1.1.0, `simple_tag/simple_tag.py`; MPE.md in data/mpe). Agents: `num_adversaries`
/// predators (adversary_0, …: size 0.075, accel 3, max speed 1) then `num_good` prey (agent_0, …:
/// size 0.05, accel 4, max speed 1.3), all colliding, moving, silent (dim_c 2, always zero);
/// then `num_obstacles` landmarks (size 0.2, collide, do not move). Reset: agents uniform in
/// [−1, 1)², obstacles in [−0.9, 0.9)² (x then y; coral's RNG).
///
/// Observation of agent i (float32 of float64 numbers): own velocity, own position, the
/// obstacles relative to it, the other agents relative to it (agent order), then the velocities
/// of the other agents that are prey (so a predator sees 2·num_good of them, a prey
/// 2·(num_good − 1)). Partial observability (`num_landmark_neighbors` k_l, `num_agent_neighbors`
/// k_a; MPE2's partial_observability.py): only the k_l nearest obstacles and the k_a nearest
/// other agents, nearest first, zero-padded to k_l / k_a slots; the velocity slots follow the
/// k_a agents' order, a prey's velocity or zeros for a predator and for padding.
///
/// Reward (a "catch" is |p_a − p_b| < size_a + size_b): a predator gets +10 for every (prey,
/// predator) pair that touches — every predator the same; a prey gets −10 for every predator
/// touching it, then − bound(|x|) − bound(|y|), bound(x) = 0 below 0.9, (x − 0.9)·10 below 1,
/// else min(exp(2x − 2), 10). 25 steps, then truncation.
///
/// `curriculum`: three stages over the prey's speed, factor f = 0.5, 0.75, 1 (max speed 1.3·f,
/// accel 4·f), applied at every episode's start (prepare: after a reset or a replayed start).
/// `terminate_on_success`: the episode ends once every prey is touched by a predator.
/// collisions(i): for a predator, the prey it touches (MPE2's benchmark_data); 0 for a prey.

#include <memory>

#include "envs/mpe/scenario.h"

namespace coral::envs::mpe {

/// Options of the scenario (MPE2's defaults).
struct TagConfig {
  int good = 1;
  int adversaries = 3;
  int obstacles = 2;
  int max_cycles = 25;
  bool continuous_actions = false;
  bool curriculum = false;
  bool terminate_on_success = false;
  int agent_neighbors = 0;     ///< 0: every other agent
  int landmark_neighbors = 0;  ///< 0: every obstacle
};

class TagScenario final : public Scenario {
 public:
  /// MPE2's CURRICULUM_STAGES: the prey's speed factor per stage.
  static constexpr double kStageFactor[3] = {0.5, 0.75, 1.0};

  /// Throws core::Error for a negative count, no agent at all, max_cycles < 1 or a negative
  /// neighbour count.
  explicit TagScenario(TagConfig config);

  const TagConfig& config() const { return config_; }
  std::string name() const override { return "simple_tag_v3"; }
  const WorldSpec& world() const override { return world_; }
  int max_cycles() const override { return config_.max_cycles; }
  bool continuous_actions() const override { return config_.continuous_actions; }
  std::string agent_name(int i) const override;
  int observation_size(int i) const override;
  using Scenario::observation_size;
  void reset(Worlds& worlds, int e, core::Rng& rng) const override;
  /// The prey's speed for the curriculum stage (nothing without curriculum).
  void prepare(Worlds& worlds, int e) const override;
  void observe(const Worlds& worlds, int e, float* out) const override;
  void reward(const Worlds& worlds, int e, double* out) const override;
  bool terminal(const Worlds& worlds, int e) const override;
  int stages() const override { return config_.curriculum ? 3 : 1; }
  int collisions(const Worlds& worlds, int e, int agent) const override;
  /// MPE2's: predators (0.85, 0.35, 0.35), prey (0.35, 0.85, 0.35), obstacles (0.25, 0.25, 0.25).
  Colour colour(const Worlds& worlds, int e, int m) const override;

  bool adversary(int i) const { return i < config_.adversaries; }

 private:
  void observe_agent(const Worlds& worlds, int e, int i, float* o) const;
  bool touch(const Worlds& worlds, int e, int a, int b) const;

  TagConfig config_;
  WorldSpec world_;
  int agents_ = 0;
};

/// The scenario, shared by the environments that play it.
std::shared_ptr<const TagScenario> simple_tag(TagConfig config = {});

class Options;
/// From MPE2's options (num_good, num_adversaries, num_obstacles, curriculum, …; registry.h).
std::shared_ptr<const Scenario> make_simple_tag(Options& options);

/// MPE2's out-of-area penalty of one coordinate's |x|: 0 below 0.9, (x − 0.9)·10 below 1, else
/// min(exp(2x − 2), 10).
double tag_bound(double x);

}  // namespace coral::envs::mpe
