#pragma once
/// \file
/// MPE's physical deception, `simple_adversary_v3`, number for number with the maintained Python
/// package MPE2 (mpe2 1.1.0, `simple_adversary/simple_adversary.py`): one adversary
/// (`adversary_0`, agent 0) and N good agents (`agent_0` … `agent_{N−1}`), all of size 0.15,
/// mass 1, accel 5 (MPE2's default sensitivity), no max speed, moving, not colliding and silent
/// (dim_c 2: their communication stays zero); N landmarks (size 0.08) that neither move nor
/// collide. Nothing collides, so there are no contact forces. One landmark is every agent's goal
/// (the memory's "goal", its index); the adversary does not observe which.
///
/// Reset: the goal uniform among the landmarks, then the agents and the landmarks uniform in
/// [−1, 1)² (coral's RNG).
///
/// Observation (float64 arithmetic, then float32), MPE2's order, with |d| = sqrt(d_x·d_x +
/// d_y·d_y) and positions relative to the observer (p − p_own):
/// - adversary (4N): the landmarks, then the other agents (the good ones, in order);
/// - good agent (4N + 2): the goal, then the landmarks, then the other agents (the adversary
///   first).
/// Partial observability (MPE2's `num_landmark_neighbors` / `num_agent_neighbors`, each a
/// positive integer or null for all): only the k nearest landmarks / other agents, nearest first
/// (ties in index order), then zero pairs up to k slots (also when k exceeds what there is); the
/// goal of a good agent is always observed. Sizes: 2·L + 2·A (+ 2 for a good agent), L and A the
/// slots.
///
/// Reward (no local ratio; MPE2's shaped rewards): adversary −|p_adv − g|; every good agent
/// −min_i |p_i − g| + Σ_adversaries |p_adv − g| (Python's min of the good agents' distances, then
/// the sum over the one adversary, which starts from the integer 0: the distance itself). 25
/// steps, then truncation; never terminal.

#include <memory>

#include "envs/mpe/scenario.h"

namespace coral::envs::mpe {

/// Options of the scenario (MPE2's defaults; dynamic_rescaling and benchmark_data change no
/// number).
struct AdversaryConfig {
  int good = 2;  ///< MPE2's N: good agents and landmarks
  int max_cycles = 25;
  bool continuous_actions = false;
  int agent_neighbors = 0;     ///< 0: every other agent (MPE2's None)
  int landmark_neighbors = 0;  ///< 0: every landmark (MPE2's None)
};

class AdversaryScenario final : public Scenario {
 public:
  /// Throws core::Error for fewer than 1 good agent, max_cycles < 1 or a negative neighbour count.
  explicit AdversaryScenario(AdversaryConfig config);

  const AdversaryConfig& config() const { return config_; }
  std::string name() const override { return "simple_adversary_v3"; }
  const WorldSpec& world() const override { return world_; }
  int max_cycles() const override { return config_.max_cycles; }
  bool continuous_actions() const override { return config_.continuous_actions; }
  std::string agent_name(int i) const override;
  int observation_size(int i) const override;
  using Scenario::observation_size;
  void reset(Worlds& worlds, int e, core::Rng& rng) const override;
  /// Throws core::Error for a goal (a given start's memory) that is not a landmark's index.
  void prepare(Worlds& worlds, int e) const override;
  void observe(const Worlds& worlds, int e, float* out) const override;
  void reward(const Worlds& worlds, int e, double* out) const override;
  /// "goal": the goal landmark's index.
  std::vector<MemoryField> memory() const override;
  /// MPE2's: the adversary (0.85, 0.35, 0.35), the good agents (0.35, 0.35, 0.85), the landmarks
  /// (0.15, 0.15, 0.15) but the goal (0.15, 0.65, 0.15).
  Colour colour(const Worlds& worlds, int e, int m) const override;

 private:
  int landmark_slots() const;
  int agent_slots() const;

  AdversaryConfig config_;
  WorldSpec world_;
};

std::shared_ptr<const AdversaryScenario> simple_adversary(AdversaryConfig config = {});

class Options;
/// From MPE2's options (N, max_cycles, continuous_actions, dynamic_rescaling, benchmark_data,
/// num_agent_neighbors, num_landmark_neighbors; registry.h).
std::shared_ptr<const Scenario> make_simple_adversary(Options& options);

}  // namespace coral::envs::mpe
