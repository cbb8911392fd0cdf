#pragma once
/// \file
/// MPE's covert communication, `simple_crypto_v3`, number for number with the maintained Python
/// package MPE2 (mpe2 1.1.0, `simple_crypto/simple_crypto.py`; MPE.md in data/mpe): alice must
/// tell bob a goal colour over a public channel that eve overhears; alice and bob share a key.
///
/// Entities: `eve_0` (agent 0, the adversary), `bob_0` (agent 1), `alice_0` (agent 2, the
/// speaker), then two landmarks; all of size 0.05, none moves or collides (the positions are
/// drawn and never used). Communication has dim_c 4 words and every agent speaks: an action is a
/// word (Discrete(4), or Box(4) whose clipped float32 numbers are the communication state).
/// Landmark j's colour is the dim_c-vector e_j (float64 zeros with 1 at j).
///
/// Reset: the goal landmark g, then the landmark k whose colour is the key, each uniform in
/// {0, 1} (memory "goal" and "key"), then the agents and the landmarks uniform in [−1, 1)²
/// (coral's RNG). Observations (float32 of the float64 numbers): eve (4) alice's communication;
/// bob (8) the key e_k, then alice's communication; alice (8) the goal colour e_g, then the key.
///
/// Rewards, with s(a) = Σ_k (c_a,k − e_g,k)² (summed left to right, as numpy's sum of 4) and a
/// communication state of all zeros SKIPPED (MPE2's `(c == 0).all()`: no term at all, which only
/// a continuous action of zeros, or one clipped to zeros, gives): eve 0 − s(eve); bob and alice
/// alike (0 + s(eve)) + (0 − s(bob)). Python's integer 0 starts each, so a zero term is +0.0.
/// 25 steps, then truncation; MPE2's options max_cycles, continuous_actions, dynamic_rescaling
/// (drawing), benchmark_data (infos).

#include <memory>

#include "envs/mpe/scenario.h"

namespace coral::envs::mpe {

/// Options of the scenario (MPE2's defaults).
struct CryptoConfig {
  int max_cycles = 25;
  bool continuous_actions = false;
};

class CryptoScenario final : public Scenario {
 public:
  static constexpr int kEve = 0, kBob = 1, kAlice = 2, kLandmarks = 2, kDimC = 4;

  /// Throws core::Error for max_cycles < 1.
  explicit CryptoScenario(CryptoConfig config);

  const CryptoConfig& config() const { return config_; }
  std::string name() const override { return "simple_crypto_v3"; }
  const WorldSpec& world() const override { return world_; }
  int max_cycles() const override { return config_.max_cycles; }
  bool continuous_actions() const override { return config_.continuous_actions; }
  /// eve_0, bob_0, alice_0.
  std::string agent_name(int i) const override;
  int observation_size(int i) const override { return i == kEve ? kDimC : 2 * kDimC; }
  using Scenario::observation_size;
  void reset(Worlds& worlds, int e, core::Rng& rng) const override;
  /// Throws core::Error when the memory's goal or key is not a landmark's index.
  void prepare(Worlds& worlds, int e) const override;
  void observe(const Worlds& worlds, int e, float* out) const override;
  void reward(const Worlds& worlds, int e, double* out) const override;
  /// MPE2's colours (drawing only).
  Colour colour(const Worlds& worlds, int e, int m) const override;
  /// "goal": the goal landmark; "key": the landmark whose colour is the key.
  std::vector<MemoryField> memory() const override;

 private:
  CryptoConfig config_;
  WorldSpec world_;
};

/// The scenario, shared by the environments that play it.
std::shared_ptr<const CryptoScenario> simple_crypto(CryptoConfig config = {});

class Options;
/// From MPE2's options (max_cycles, continuous_actions, …; registry.h).
std::shared_ptr<const Scenario> make_simple_crypto(Options& options);

}  // namespace coral::envs::mpe
