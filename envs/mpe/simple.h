#pragma once
/// \file
/// MPE's `simple_v3` (mpe2 1.1.0, `simple/simple.py`), the one-agent warm-up: one agent (size
/// 0.05, mass 1, moves, does not collide) and one landmark (does not move or collide); no
/// communication (dim_c 0). Reset: agent then landmark uniform in [−1, 1)². Observation (4
/// float32): own velocity, landmark − own position. Reward: −|p − l|² (no square root, no local
/// ratio). 25 steps, then truncation. Physics as world.h (no contact: nothing collides).

#include <memory>

#include "envs/mpe/scenario.h"

namespace coral::envs::mpe {

struct SimpleConfig {
  int max_cycles = 25;
  bool continuous_actions = false;
};

class SimpleScenario final : public Scenario {
 public:
  /// Throws core::Error for max_cycles < 1.
  explicit SimpleScenario(SimpleConfig config);

  std::string name() const override { return "simple_v3"; }
  const WorldSpec& world() const override { return world_; }
  int observation_size(int) const override { return 4; }
  using Scenario::observation_size;
  int max_cycles() const override { return config_.max_cycles; }
  bool continuous_actions() const override { return config_.continuous_actions; }
  void reset(Worlds& worlds, int e, core::Rng& rng) const override;
  void observe(const Worlds& worlds, int e, float* out) const override;
  void reward(const Worlds& worlds, int e, double* out) const override;
  /// MPE2's: a dark grey agent, a red landmark.
  Colour colour(const Worlds&, int, int m) const override {
    return m == 0 ? Colour{0.25, 0.25, 0.25} : Colour{0.75, 0.25, 0.25};
  }

 private:
  SimpleConfig config_;
  WorldSpec world_;
};

std::shared_ptr<const SimpleScenario> simple(SimpleConfig config = {});

class Options;
/// From MPE2's options (max_cycles, continuous_actions, …; registry.h).
std::shared_ptr<const Scenario> make_simple(Options& options);

}  // namespace coral::envs::mpe
