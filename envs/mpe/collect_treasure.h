#pragma once
/// \file
/// MPE2's `collect_treasure_v1`, number for number with the maintained Python package MPE2
/// (mpe2 1.1.0, `collect_treasure/collect_treasure.py`): C collectors pick up treasures and carry
/// them to the deposit of the treasure's type (D deposits, one per type, D ≤ 6; T treasures).
///
/// Agents: collectors (`collector_0` …; size 0.05, mass 1) then deposits (`deposit_0` …; size
/// 0.075, mass 2.25), all with accel 1.5 and max speed 1, moving, silent and colliding with
/// nothing (MPE2's "ghost" agents: no contact forces anywhere); treasures are the landmarks (size
/// 0.025). dim_c 2 (unused). Two entities touch when |p_a − p_b| < s_a + s_b (MPE2's
/// _is_collision).
///
/// Memory (the names the recorded episodes use): `holding` per collector the type it carries (−1
/// for none), `type` per treasure, `alive` per treasure 1 or 0.
///
/// post_step (after the physics, before the rewards), in MPE2's order: for each treasure in
/// turn, a live one is picked up by the first collector (in order) that holds nothing and touches
/// it (the collector now holds its type, the treasure dies and moves to (−999, −999)); a dead one
/// (one picked up at an earlier step) respawns: Draws::uniform(0, 1) ≤ 1 (MPE2's respawn_prob,
/// always true but drawn), then x and y = uniform(−0.95, 0.95), then its type = integer(D).
/// Then each collector holding a type that touches the deposit of that type delivers it (holds
/// nothing again).
///
/// Rewards, after post_step: the global term G = Σ over live treasures and collectors holding
/// nothing that touch them of 5.0, plus Σ over deposits and collectors holding its type that touch
/// it of 5.0 (computed once per step, as MPE2's cache). A collector: −5 per other collector it
/// touches, then −0.1·(distance to the nearest live treasure) if it holds nothing (none if no
/// treasure lives), else −0.1·(distance to the deposit of its type); then + G. A deposit: −0.1·(
/// distance to the nearest collector holding its type), or, when none does, −0.1·|centroid −
/// p| (the centroid as np.mean(axis=0): x₀ + x₁ + … in collector order, then / C); then + G.
/// Nearest: the first of equal distances (Python's min).
///
/// Observation of agent i (float64, cast to float32): its position, its velocity, for a collector
/// the one-hot of what it holds (D numbers, zeros for nothing); then every other agent, nearest
/// first (Python's stable sorted: equal distances in agent order): its position relative to i,
/// its velocity and [deposit one-hot (D), holding one-hot (D)] (a collector: zeros, what it holds;
/// a deposit: its type, zeros); then every treasure, live ones nearest first, dead ones after
/// them (MPE2's sort key 1e6) shown as 2 + D zeros: its position relative to i and its type's
/// one-hot. Sizes: collectors 4 + D + (C + D − 1)(4 + 2D) + T(2 + D), deposits D fewer.
/// 25 steps, then truncation; no termination. Observing allocates nothing with up to 64
/// entities (beyond that, buffers of the calling thread that grow once).
///
/// Reset (coral's RNG): agents uniform in [−1, 1)², nobody holding anything; each treasure's type
/// uniform over the D types, its position uniform in [−0.95, 0.95)², alive.

#include <memory>
#include <string>

#include "envs/mpe/scenario.h"

namespace coral::envs::mpe {

/// Options of the scenario (MPE2's defaults).
struct CollectTreasureConfig {
  int collectors = 6;
  int deposits = 2;  ///< also the number of treasure types (MPE2's palette has 6)
  int treasures = 6;
  int max_cycles = 25;
  bool continuous_actions = false;
};

class CollectTreasureScenario final : public Scenario {
 public:
  /// Throws core::Error for fewer than 1 collector, deposit or treasure, more than 6 deposits or
  /// max_cycles < 1.
  explicit CollectTreasureScenario(CollectTreasureConfig config);

  const CollectTreasureConfig& config() const { return config_; }
  std::string name() const override { return "collect_treasure_v1"; }
  const WorldSpec& world() const override { return world_; }
  int max_cycles() const override { return config_.max_cycles; }
  bool continuous_actions() const override { return config_.continuous_actions; }
  std::string agent_name(int i) const override;
  int observation_size(int i) const override;
  using Scenario::observation_size;
  void reset(Worlds& worlds, int e, core::Rng& rng) const override;
  /// Checks the memory of a given start: types 0..D−1, holdings −1..D−1, alive 0 or 1.
  void prepare(Worlds& worlds, int e) const override;
  void post_step(Worlds& worlds, int e, Draws& draws) const override;
  void observe(const Worlds& worlds, int e, float* out) const override;
  void reward(const Worlds& worlds, int e, double* out) const override;
  /// MPE2's colours (drawing only).
  Colour colour(const Worlds& worlds, int e, int m) const override;
  /// A taken treasure is not shown (MPE2 skips it).
  bool visible(const Worlds& worlds, int e, int m) const override;
  std::vector<MemoryField> memory() const override;

  /// The memory's layout in the world's ints.
  int holding_offset() const { return 0; }
  int type_offset() const { return config_.collectors; }
  int alive_offset() const { return config_.collectors + config_.treasures; }
  /// Entity index of deposit d and of treasure t.
  int deposit_entity(int d) const { return config_.collectors + d; }
  int treasure_entity(int t) const { return config_.collectors + config_.deposits + t; }

 private:
  bool touching(const Worlds& worlds, int e, int a, int b) const;
  double distance(const Worlds& worlds, int e, int a, int b) const;
  void observe_agent(const Worlds& worlds, int e, int i, float* o) const;

  CollectTreasureConfig config_;
  WorldSpec world_;
};

/// The scenario, shared by the environments that play it.
std::shared_ptr<const CollectTreasureScenario> collect_treasure(CollectTreasureConfig config = {});

class Options;
/// From MPE2's options (num_collectors, num_deposits, num_treasures, …; registry.h).
std::shared_ptr<const Scenario> make_collect_treasure(Options& options);

}  // namespace coral::envs::mpe
