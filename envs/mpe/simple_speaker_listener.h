#pragma once
/// \file
/// MPE's cooperative communication, `simple_speaker_listener_v4`, number for number with the
/// maintained Python package MPE2 (mpe2 1.1.0,
/// `simple_speaker_listener/simple_speaker_listener.py`; MPE.md in data/mpe): a speaker that sees
/// the goal but cannot move tells a silent listener which of three landmarks to go to.
///
/// Entities: `speaker_0` (agent 0: size 0.075, does not move, speaks), `listener_0` (agent 1: size
/// 0.075, mass 1, moves with accel 5 and no speed limit, silent), then three landmarks (size
/// 0.04); nothing collides. Communication has dim_c 3 words: the speaker's action is a word
/// (Discrete(3), or Box(3) whose clipped float32 numbers are its communication state), the
/// listener's a movement (Discrete(5) / Box(5)). Landmark colours are (0.65, 0.15, 0.15),
/// (0.15, 0.65, 0.15), (0.15, 0.15, 0.65).
///
/// Reset: the goal landmark g uniform in {0, 1, 2} (memory "goal"), then the agents and the
/// landmarks uniform in [−1, 1)² (coral's RNG). Observations (float64 computed, float32 cast):
/// the speaker (3) sees the goal's colour; the listener (11) its velocity, the landmarks relative
/// to it, the speaker's communication. Reward, both agents alike (MPE2 has no local ratio here):
/// −|p_listener − l_g|² (the squares summed, no square root). 25 steps, then truncation; MPE2's
/// options max_cycles, continuous_actions, dynamic_rescaling (drawing), benchmark_data (infos).

#include <memory>

#include "envs/mpe/scenario.h"

namespace coral::envs::mpe {

/// Options of the scenario (MPE2's defaults).
struct SpeakerListenerConfig {
  int max_cycles = 25;
  bool continuous_actions = false;
};

class SpeakerListenerScenario final : public Scenario {
 public:
  static constexpr int kSpeaker = 0, kListener = 1, kLandmarks = 3;

  /// Throws core::Error for max_cycles < 1.
  explicit SpeakerListenerScenario(SpeakerListenerConfig config);

  const SpeakerListenerConfig& config() const { return config_; }
  std::string name() const override { return "simple_speaker_listener_v4"; }
  const WorldSpec& world() const override { return world_; }
  int max_cycles() const override { return config_.max_cycles; }
  bool continuous_actions() const override { return config_.continuous_actions; }
  std::string agent_name(int i) const override {
    return i == kSpeaker ? "speaker_0" : "listener_0";
  }
  int observation_size(int i) const override { return i == kSpeaker ? 3 : 11; }
  using Scenario::observation_size;
  void reset(Worlds& worlds, int e, core::Rng& rng) const override;
  /// Throws core::Error when the memory's goal is not a landmark's index.
  void prepare(Worlds& worlds, int e) const override;
  void observe(const Worlds& worlds, int e, float* out) const override;
  void reward(const Worlds& worlds, int e, double* out) const override;
  /// MPE2's colours (drawing only).
  Colour colour(const Worlds& worlds, int e, int m) const override;
  /// "goal": the index of the goal landmark.
  std::vector<MemoryField> memory() const override;

 private:
  SpeakerListenerConfig config_;
  WorldSpec world_;
};

/// The scenario, shared by the environments that play it.
std::shared_ptr<const SpeakerListenerScenario> simple_speaker_listener(
    SpeakerListenerConfig config = {});

class Options;
/// From MPE2's options (max_cycles, continuous_actions, …; registry.h).
std::shared_ptr<const Scenario> make_simple_speaker_listener(Options& options);

}  // namespace coral::envs::mpe
