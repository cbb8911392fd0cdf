#pragma once
/// \file
/// MPE2's `simple_formation_v1`, number for number with the maintained Python package MPE2
/// (mpe2 1.1.0, `simple_formation/simple_formation.py`): N agents must stand on a circle of
/// radius 0.5 around a landmark, evenly spaced.
///
/// Agents `agent_0` … (size 0.05, mass 1, accel 5, no max speed) move, collide with each other
/// and are silent; the landmark (size 0.03) neither moves nor collides. dim_c 0. Reset (coral's
/// RNG): agents uniform in [−1, 1)², the landmark in [−0.5, 0.5)².
///
/// Observation of each agent (6 float32): its velocity, its position, landmark − position.
///
/// Reward, shared (MPE2's global_reward with local_ratio 0: g·(1 − 0) + 0.0·0, so −0.0 becomes
/// +0.0): the targets are anchored to the smallest angle θ_min of the agents around the landmark
/// (atan2(dy, dx), + 2π when negative; the first of equal angles): target k = l + 0.5·(cos(θ_min
/// + k·2π/N), sin(θ_min + k·2π/N)). The distances |p_i − t_k| (sqrt(dx·dx + dy·dy), as
/// np.linalg.norm) are assigned optimally, agent i to target c_i, exactly as scipy 1.10.1's
/// linear_sum_assignment (assign_like_scipy below); g = −mean_i(clip(|p_i − t_{c_i}|, 0, 2)), the
/// mean as numpy sums (numpy_sum) then / N. terminate_on_success: the episode ends when every
/// matched distance is < 0.05. 25 steps, then truncation. With at most 16 agents a step
/// allocates nothing (TargetMatcher).
///
/// cos, sin and atan2 are glibc's (std::), as numpy 1.24 computes them without AVX-512, the way
/// the reference episodes are recorded (tools/mpe2_episodes.py; numpy's arrays and scalars against
/// glibc on 400 000 arguments, C++'s on 200 000; with AVX-512 numpy's SVML differs in the last
/// bit for about a third to two thirds of them). GCC turns the cos/sin pair into glibc's sincos,
/// which gives the same two numbers (checked on 5 000 000 arguments).

#include <memory>

#include "envs/mpe/targets.h"

namespace coral::envs::mpe {

/// Options of the scenario (MPE2's defaults).
using FormationConfig = TargetsConfig;

class FormationScenario final : public TargetScenario {
 public:
  /// Throws core::Error for fewer than 1 agent or max_cycles < 1.
  explicit FormationScenario(FormationConfig config);

  std::string name() const override { return "simple_formation_v1"; }
  const WorldSpec& world() const override { return world_; }
  void reset(Worlds& worlds, int e, core::Rng& rng) const override;
  void targets(const Worlds& worlds, int e, Vec2* out) const override;

  /// Target k of world e's present state (the circle anchored at θ_min).
  Vec2 target(const Worlds& worlds, int e, int k) const;
  /// θ_min: Python's min of every agent's angle around the landmark, bit for bit, with atan2 for
  /// only the agents near the smallest (a cheaper angle sorts out the rest).
  double theta_min(const Worlds& worlds, int e) const;

 private:
  Vec2 target_at(const Worlds& worlds, int e, double theta_min, int k) const;

  WorldSpec world_;
};

/// The scenario, shared by the environments that play it.
std::shared_ptr<const FormationScenario> simple_formation(FormationConfig config = {});

class Options;
/// From MPE2's options (N, terminate_on_success, …; registry.h).
std::shared_ptr<const Scenario> make_simple_formation(Options& options);

}  // namespace coral::envs::mpe
