#pragma once
/// \file
/// MPE's cooperative navigation, `simple_spread_v3`, number for number with the maintained Python
/// package MPE2 (mpe2 1.1.0, `simple_spread/simple_spread.py`; MPE.md in data/mpe): N agents in
/// an unbounded 2-D world must cover N landmarks without colliding. Agents have size 0.15, mass 1,
/// collide and move; landmarks do neither. Reset: agents then landmarks uniform in [−1, 1)² (x
/// then y; coral's RNG). Observation of agent i (6N float32, computed in float64): own velocity
/// and position, the landmarks relative to it, the other agents relative to it, their (always
/// zero) communication. Reward: global·(1 − λ) + local_i·λ with global = −Σ_j min_i |p_i − l_j|
/// and local_i = −#{k ≠ i : |p_k − p_i| < 0.3}. 25 steps, then truncation.
///
/// MPE2's options: `curriculum` (stage 0 without the collision term, stage 1 with it),
/// `terminate_on_success` (the episode ends when every landmark has an agent within 0.1), and
/// partial observability: `num_landmark_neighbors` / `num_agent_neighbors` keep only the nearest
/// landmarks / other agents (nearest first, ties by index; zeros where there are fewer), the
/// communication slots following the agents'.

#include <memory>

#include "envs/mpe/env.h"
#include "envs/mpe/scenario.h"

namespace coral::envs::mpe {

/// Options of the scenario (MPE2's defaults).
struct SpreadConfig {
  int agents = 3;
  double local_ratio = 0.5;
  int max_cycles = 25;
  bool continuous_actions = false;
  bool curriculum = false;
  bool terminate_on_success = false;
  int agent_neighbors = 0;     ///< 0: every other agent
  int landmark_neighbors = 0;  ///< 0: every landmark
};

class SpreadScenario final : public Scenario {
 public:
  /// Throws core::Error for fewer than 1 agent, a local ratio outside [0, 1] or max_cycles < 1.
  explicit SpreadScenario(SpreadConfig config);

  const SpreadConfig& config() const { return config_; }
  std::string name() const override { return "simple_spread_v3"; }
  const WorldSpec& world() const override { return world_; }
  int observation_size(int) const override;
  using Scenario::observation_size;
  int max_cycles() const override { return config_.max_cycles; }
  bool continuous_actions() const override { return config_.continuous_actions; }
  void reset(Worlds& worlds, int e, core::Rng& rng) const override;
  void observe(const Worlds& worlds, int e, float* out) const override;
  void reward(const Worlds& worlds, int e, double* out) const override;
  bool terminal(const Worlds& worlds, int e) const override;
  int stages() const override { return config_.curriculum ? 2 : 1; }
  /// The other agents closer than 0.3.
  int collisions(const Worlds& worlds, int e, int agent) const override;

 private:
  void observe_partial(const Worlds& worlds, int e, int i, float* o) const;
  int seen_agents() const {
    return config_.agent_neighbors ? config_.agent_neighbors : config_.agents - 1;
  }
  int seen_landmarks() const {
    return config_.landmark_neighbors ? config_.landmark_neighbors : config_.agents;
  }

  SpreadConfig config_;
  WorldSpec world_;
  double collision_square_ = 0;  // sqrt(s) < 0.3 exactly when s < this
};

/// The scenario, shared by the environments that play it.
std::shared_ptr<const SpreadScenario> simple_spread(SpreadConfig config = {});

class Options;
/// From MPE2's options (N, local_ratio, curriculum, …; registry.h).
std::shared_ptr<const Scenario> make_simple_spread(Options& options);

}  // namespace coral::envs::mpe
