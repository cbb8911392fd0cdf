#pragma once
/// \file
/// MPE's cooperative navigation, `simple_spread_v3`, number for number with the maintained Python
/// package MPE2 (mpe2 1.1.0; the rules as data/mpe/README and docs state them): N agents in an
/// unbounded 2-D world must cover N landmarks without colliding. World: dt 0.1, damping 0.25,
/// contact force 100 with margin 1e-3 between agents (size 0.15), pairs a < b in order;
/// integration p += v_old·dt, v *= 0.75, v += F·dt. Observation of agent i (6N float32, computed in
/// float64): own velocity and position, landmarks relative to it, the other agents relative to it,
/// their (always zero) communication. Reward: global·(1 − λ) + local_i·λ with global = −Σ_j
/// min_i |p_i − l_j| and local_i = −#{k ≠ i : |p_k − p_i| < 0.3}. 25 steps, then truncation.
///
/// Bit for bit: float64 state, float32 observations, and no fused multiply-add: this unit is
/// compiled with -ffp-contract=off whatever the flags elsewhere (envs/CMakeLists.txt).

#include <cstdint>
#include <span>
#include <vector>

#include "core/rng.h"

namespace coral::envs::mpe {

/// Options of the scenario (MPE2's defaults).
struct SpreadConfig {
  int agents = 3;
  double local_ratio = 0.5;
  int max_cycles = 25;
  bool continuous_actions = false;
};

/// A point or vector of the world.
struct Vec2 {
  double x = 0, y = 0;
};

/// One environment.
class SimpleSpread {
 public:
  /// Throws core::Error for fewer than 1 agent, a local ratio outside [0, 1] or max_cycles < 1.
  explicit SimpleSpread(SpreadConfig config = {});

  int num_agents() const { return config_.agents; }
  /// Numbers per observation (6N).
  int observation_size() const { return 6 * config_.agents; }
  const SpreadConfig& config() const { return config_; }

  /// New episode: agents then landmarks uniform in [−1, 1)², velocities 0 (coral's RNG).
  void reset(std::uint64_t seed);
  /// New episode from a given state (a reference file's initial_state).
  void set_state(std::span<const Vec2> agent_pos, std::span<const Vec2> agent_vel,
                 std::span<const Vec2> landmark_pos);

  /// One step with discrete actions (0 none, 1 −x, 2 +x, 3 −y, 4 +y), one per agent.
  void step(std::span<const int> actions);
  /// One step with continuous actions, 5 per agent (a[0] ignored; clipped to [0, 1]).
  void step_continuous(std::span<const float> actions);

  /// Agent i's observation into `out` (observation_size() numbers).
  void observe(int agent, std::span<float> out) const;
  /// The rewards of the last step, one per agent.
  const std::vector<double>& rewards() const { return rewards_; }
  /// The other agents each agent collides with (distance < 0.3) after the last step.
  const std::vector<int>& collisions() const { return collisions_; }
  /// Steps since the reset; the episode is truncated when it reaches max_cycles.
  int steps() const { return steps_; }
  bool truncated() const { return steps_ >= config_.max_cycles; }

  /// The world.
  const std::vector<Vec2>& agent_pos() const { return pos_; }
  const std::vector<Vec2>& agent_vel() const { return vel_; }
  const std::vector<Vec2>& landmark_pos() const { return landmarks_; }
  /// The force of each agent's last action (u × sensitivity 5).
  const std::vector<Vec2>& last_u() const { return u_; }

 private:
  void physics();
  void score();

  SpreadConfig config_;
  std::vector<Vec2> pos_, vel_, landmarks_, u_, force_;
  std::vector<double> rewards_;
  std::vector<int> collisions_;
  int steps_ = 0;
};

}  // namespace coral::envs::mpe
