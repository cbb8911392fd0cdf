#pragma once
/// \file
/// MPE's predator–prey with a speaking leader, food and forests, `simple_world_comm_v3`, number
/// for number with the maintained Python package MPE2 (mpe2 1.1.0,
/// `simple_world_comm/simple_world_comm.py`; MPE.md in data/mpe).
///
/// Agents: `num_adversaries` predators — the first, leadadversary_0, is the leader and the only
/// one that speaks (dim_c 4; its discrete action is movement + 5 × word, Discrete(20)), then
/// adversary_0, … (size 0.075, accel 3, max speed 1) — then `num_good` prey agent_0, … (size
/// 0.045, accel 4, max speed 1.3); all collide and move. (With no predators agent 0 is still the
/// speaking leader, named leadadversary_0, with a prey's body, reward and visibility as below.)
/// Landmarks, in MPE2's world.landmarks order: `num_obstacles` obstacles (size 0.2, collide),
/// `num_food` food (0.03) and `num_forests` forests (0.3), neither of which collides; none moves.
/// Reset: agents uniform in [−1, 1)², every landmark in [−0.9, 0.9)² (coral's RNG).
///
/// Forests hide: agent a is in forest f when |p_a − p_f| < size_a + 0.3. Observer i sees other
/// agent k when they share a forest, or when neither is in any forest, or always when i is the
/// leader; an unseen agent's relative position (and, for a prey, its velocity) is (0, 0).
/// Observation of agent i (float32 of float64 numbers): own velocity, own position, every
/// landmark relative to it, the other agents relative to it (agent order), then for a predator
/// or the leader: the other prey's velocities, i's own forest flags (+1 in, −1 out, per forest),
/// the leader's communication (4 numbers); for a prey: its forest flags, then the other prey's
/// velocities.
///
/// Reward (a touch is |p_a − p_b| < size_a + size_b): a prey gets −5 per predator touching it,
/// −2·bound(|x|) − 2·bound(|y|) (simple_tag's bound), +2 per food it touches, −0.05 × the
/// distance to the nearest food; a predator gets −0.1 × the distance to the nearest prey, then
/// +5 for every (prey, predator) pair that touches. 25 steps, then truncation. collisions(i):
/// for a predator the prey it touches (MPE2's benchmark_data), 0 for a prey.

#include <memory>

#include "envs/mpe/scenario.h"

namespace coral::envs::mpe {

/// Options of the scenario (MPE2's defaults).
struct WorldCommConfig {
  int good = 2;
  int adversaries = 4;
  int obstacles = 1;
  int food = 2;
  int forests = 2;
  int max_cycles = 25;
  bool continuous_actions = false;
};

class WorldCommScenario final : public Scenario {
 public:
  /// Throws core::Error for no prey or no food (MPE2's rewards take a minimum over them), a
  /// negative count or max_cycles < 1.
  explicit WorldCommScenario(WorldCommConfig config);

  const WorldCommConfig& config() const { return config_; }
  std::string name() const override { return "simple_world_comm_v3"; }
  const WorldSpec& world() const override { return world_; }
  int max_cycles() const override { return config_.max_cycles; }
  bool continuous_actions() const override { return config_.continuous_actions; }
  std::string agent_name(int i) const override;
  int observation_size(int i) const override;
  using Scenario::observation_size;
  void reset(Worlds& worlds, int e, core::Rng& rng) const override;
  void observe(const Worlds& worlds, int e, float* out) const override;
  void reward(const Worlds& worlds, int e, double* out) const override;
  int collisions(const Worlds& worlds, int e, int agent) const override;
  /// MPE2's: predators (0.95, 0.45, 0.45), prey (0.45, 0.95, 0.45), the leader 0.3 darker in
  /// each channel (in float64, 0.95 − 0.3 …; a prey-bodied leader's green too), obstacles (0.25,
  /// 0.25, 0.25), food (0.15, 0.15, 0.65), forests (0.6, 0.9, 0.6).
  Colour colour(const Worlds& worlds, int e, int m) const override;

  bool adversary(int i) const { return i < config_.adversaries; }
  /// The leader (agent 0) and the predators observe the predators' way (with the leader's words).
  bool predator_view(int i) const { return i == 0 || adversary(i); }
  /// Entity indices of the first obstacle, food and forest.
  int first_obstacle() const { return agents_; }
  int first_food() const { return agents_ + config_.obstacles; }
  int first_forest() const { return agents_ + config_.obstacles + config_.food; }

 private:
  void observe_agent(const Worlds& worlds, int e, int i, const unsigned char* inside,
                     float* o) const;
  bool touch(const Worlds& worlds, int e, int a, int b) const;
  double distance(const Worlds& worlds, int e, int a, int b) const;

  WorldCommConfig config_;
  WorldSpec world_;
  int agents_ = 0;
};

/// The scenario, shared by the environments that play it.
std::shared_ptr<const WorldCommScenario> simple_world_comm(WorldCommConfig config = {});

class Options;
/// From MPE2's options (num_good, num_adversaries, num_obstacles, num_food, num_forests, …;
/// registry.h).
std::shared_ptr<const Scenario> make_simple_world_comm(Options& options);

}  // namespace coral::envs::mpe
