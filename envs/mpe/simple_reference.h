#pragma once
/// \file
/// MPE's cooperative reference game, `simple_reference_v3`, number for number with the maintained
/// Python package MPE2 (mpe2 1.1.0, `simple_reference/simple_reference.py`; MPE.md in data/mpe):
/// two agents that move and speak each know which landmark the OTHER must reach, and must tell it.
///
/// Entities: `agent_0`, `agent_1` (size 0.05, mass 1, move with accel 5 and no speed limit,
/// speak), then three landmarks (size 0.05); nothing collides. Communication has dim_c 10 words:
/// an action is a movement and a word (Discrete(50): movement a % 5, word a / 5; or Box(15): the
/// movement's 5 numbers, then the word's 10, whose clipped float32 numbers are the communication
/// state). Landmark colours are (0.75, 0.25, 0.25), (0.25, 0.75, 0.25), (0.25, 0.25, 0.75).
///
/// Reset: agent 0's goal landmark g_0, then agent 1's g_1, each uniform in {0, 1, 2} (memory
/// "goal"), then the agents and the landmarks uniform in [−1, 1)² (coral's RNG). Observation of
/// agent i (21 float32, computed in float64): its velocity, the landmarks relative to it, the
/// colour of its goal g_i, the other agent's communication. Reward: agent i's own term is
/// r_i = −|p_j − l_{g_i}| (j the other agent: i is rewarded for guiding it), the global one
/// (0 + r_0 + r_1) / 2 (Python's sum from the integer 0, then the mean), and the reward is
/// global·(1 − λ) + r_i·λ with λ = local_ratio. 25 steps, then truncation; MPE2's options
/// local_ratio (in [0, 1], 0.5), max_cycles, continuous_actions, dynamic_rescaling (drawing),
/// benchmark_data (infos: MPE2 has no benchmark_data for it).

#include <memory>

#include "envs/mpe/scenario.h"

namespace coral::envs::mpe {

/// Options of the scenario (MPE2's defaults).
struct ReferenceConfig {
  double local_ratio = 0.5;
  int max_cycles = 25;
  bool continuous_actions = false;
};

class ReferenceScenario final : public Scenario {
 public:
  static constexpr int kAgents = 2, kLandmarks = 3;

  /// Throws core::Error for a local ratio outside [0, 1] or max_cycles < 1.
  explicit ReferenceScenario(ReferenceConfig config);

  const ReferenceConfig& config() const { return config_; }
  std::string name() const override { return "simple_reference_v3"; }
  const WorldSpec& world() const override { return world_; }
  int max_cycles() const override { return config_.max_cycles; }
  bool continuous_actions() const override { return config_.continuous_actions; }
  int observation_size(int) const override { return 21; }
  using Scenario::observation_size;
  void reset(Worlds& worlds, int e, core::Rng& rng) const override;
  /// Throws core::Error when a goal of the memory is not a landmark's index.
  void prepare(Worlds& worlds, int e) const override;
  void observe(const Worlds& worlds, int e, float* out) const override;
  void reward(const Worlds& worlds, int e, double* out) const override;
  /// MPE2's colours (drawing only).
  Colour colour(const Worlds& worlds, int e, int m) const override;
  /// "goal": agent 0's goal landmark, then agent 1's.
  std::vector<MemoryField> memory() const override;

 private:
  ReferenceConfig config_;
  WorldSpec world_;
};

/// The scenario, shared by the environments that play it.
std::shared_ptr<const ReferenceScenario> simple_reference(ReferenceConfig config = {});

class Options;
/// From MPE2's options (local_ratio, max_cycles, continuous_actions, …; registry.h).
std::shared_ptr<const Scenario> make_simple_reference(Options& options);

}  // namespace coral::envs::mpe
