#pragma once
/// \file
/// MPE2's `simple_line_v1`, number for number with the maintained Python package MPE2 (mpe2
/// 1.1.0, `simple_line/simple_line.py`): N agents must stand evenly spaced on the segment between
/// two landmarks 1.25 apart.
///
/// Agents `agent_0` … (size 0.03, mass 1, accel 5, no max speed) move, collide with each other
/// and are silent; the two landmarks (size 0.02) neither move nor collide. dim_c 0.
///
/// Memory (reals): `direction`, the unit vector (dx, dy) from landmark 0 to landmark 1 that the
/// reset chose (MPE2 keeps the targets it derives from it; the recorded episodes give it).
/// The targets: t_k = l_0 + (k·sep)·direction, sep = 1.25 / (N − 1) (0 for N = 1), in that
/// order of operations (MPE2's `l0 + i * ideal_sep * direction`).
///
/// Reset (coral's RNG): agents uniform in [−1, 1)², landmark 0 in [−0.25, 0.25)², θ uniform in
/// [0, 2π), direction (cos θ, sin θ), then while l_0 + 1.25·direction is not inside the open
/// square (−1, 1)², θ += np.radians(5) and the direction again; landmark 1 is that point.
///
/// Observation of each agent (8 float32): its velocity, its position, l_0 − p, l_1 − p.
///
/// Reward, shared (local_ratio 0, as simple_formation.h): the distances |p_i − t_k| assigned as
/// scipy's linear_sum_assignment does, g = −mean(clip(d, 0, 2)) (+ 0.0). terminate_on_success:
/// the episode ends when every matched distance is < 0.05. 25 steps, then truncation.

#include <memory>

#include "envs/mpe/targets.h"

namespace coral::envs::mpe {

/// Options of the scenario (MPE2's defaults).
using LineConfig = TargetsConfig;

class LineScenario final : public TargetScenario {
 public:
  /// Throws core::Error for fewer than 1 agent or max_cycles < 1.
  explicit LineScenario(LineConfig config);

  std::string name() const override { return "simple_line_v1"; }
  const WorldSpec& world() const override { return world_; }
  void reset(Worlds& worlds, int e, core::Rng& rng) const override;
  void targets(const Worlds& worlds, int e, Vec2* out) const override;
  std::vector<MemoryField> memory() const override;

  /// Target k of world e (from landmark 0 and the memory's direction).
  Vec2 target(const Worlds& worlds, int e, int k) const;

 private:
  WorldSpec world_;
  double ideal_sep_ = 0;
};

/// The scenario, shared by the environments that play it.
std::shared_ptr<const LineScenario> simple_line(LineConfig config = {});

class Options;
/// From MPE2's options (N, terminate_on_success, …; registry.h).
std::shared_ptr<const Scenario> make_simple_line(Options& options);

}  // namespace coral::envs::mpe
