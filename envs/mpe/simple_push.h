#pragma once
/// \file
/// MPE's keep-away, `simple_push_v3`, number for number with the maintained Python package MPE2
/// (mpe2 1.1.0, `simple_push/simple_push.py`): one adversary (`adversary_0`, agent 0) and one
/// good agent (`agent_0`, agent 1), both of size 0.05, mass 1, accel 5 (MPE2's default
/// sensitivity), no max speed, moving, colliding with each other and silent (dim_c 2: their
/// communication stays zero); two landmarks (size 0.05) that neither move nor collide. One of the
/// landmarks is the goal of both agents (the memory's "goal", its index).
///
/// Reset: the goal uniform among the landmarks, then the agents and the landmarks uniform in
/// [−1, 1)² (coral's RNG). Colours, which the good agent observes (float64, as MPE2 builds them):
/// landmark j is (0.1, 0.1, 0.1) with 0.8 added to component j + 1 (0.1 + 0.8 in float64); the
/// good agent is (0.25, 0.25, 0.25) with 0.5 added to component goal + 1.
///
/// Observation (float64 arithmetic, then float32), MPE2's order:
/// - adversary (8): own velocity, each landmark − own position, the good agent − own position;
/// - good agent (19): own velocity, goal − own position, own colour (3), each landmark − own
///   position, each landmark's colour (3 each), the adversary − own position.
/// Reward (no local ratio): good agent −|p − g|; adversary min over good agents of |p_a − g|
/// (one: that distance) − |g − p_adv|, with |d| = sqrt(d_x·d_x + d_y·d_y). 25 steps, then
/// truncation; never terminal.

#include <memory>

#include "envs/mpe/scenario.h"

namespace coral::envs::mpe {

/// Options of the scenario (MPE2's defaults; dynamic_rescaling and benchmark_data change no
/// number).
struct PushConfig {
  int max_cycles = 25;
  bool continuous_actions = false;
};

class PushScenario final : public Scenario {
 public:
  static constexpr int kAdversary = 0, kGood = 1;  ///< agent indices
  static constexpr int kLandmarks = 2;

  /// Throws core::Error for max_cycles < 1.
  explicit PushScenario(PushConfig config);

  const PushConfig& config() const { return config_; }
  std::string name() const override { return "simple_push_v3"; }
  const WorldSpec& world() const override { return world_; }
  int max_cycles() const override { return config_.max_cycles; }
  bool continuous_actions() const override { return config_.continuous_actions; }
  std::string agent_name(int i) const override {
    return i == kAdversary ? "adversary_0" : "agent_0";
  }
  int observation_size(int i) const override { return i == kAdversary ? 8 : 19; }
  using Scenario::observation_size;
  void reset(Worlds& worlds, int e, core::Rng& rng) const override;
  /// Throws core::Error for a goal (a given start's memory) that is not a landmark's index.
  void prepare(Worlds& worlds, int e) const override;
  void observe(const Worlds& worlds, int e, float* out) const override;
  void reward(const Worlds& worlds, int e, double* out) const override;
  /// "goal": the goal landmark's index (0 or 1).
  std::vector<MemoryField> memory() const override;
  /// MPE2's: the adversary (0.75, 0.25, 0.25), the good agent and the landmarks as above.
  Colour colour(const Worlds& worlds, int e, int m) const override;

 private:
  PushConfig config_;
  WorldSpec world_;
  double landmark_color_[kLandmarks][3] = {};  // MPE2's 0.1 + 0.8 on component j + 1
};

std::shared_ptr<const PushScenario> simple_push(PushConfig config = {});

class Options;
/// From MPE2's options (max_cycles, continuous_actions, dynamic_rescaling, benchmark_data;
/// registry.h).
std::shared_ptr<const Scenario> make_simple_push(Options& options);

}  // namespace coral::envs::mpe
