#pragma once
/// \file
/// The arena at fleet scale (fleet.h) as the learners' interface (rl/multi_agent_batch.h): E
/// arenas of N robots, one group "robot" (every robot shares the goal-conditioned observation
/// and the 5 actions: +x, +y, −x, −y, stay), the global state FleetBatch::team_features (5
/// numbers, the same for any N and any order of the robots: MAPPO's pooled critic input).
///
/// An episode ends for every robot of an arena at once: a success or a collision terminates it
/// (terminations 1 for each robot), a timeout at max_steps truncates it. Rewards are the
/// arena's float32 numbers, widened. No masks: a move the shield or the wall stops is a stay,
/// never an error. The arenas step on the calling thread (`threads` is accepted for the
/// interface; the numbers would not depend on it).

#include <cstdint>
#include <vector>

#include "envs/fleet/fleet.h"
#include "rl/multi_agent_batch.h"

namespace coral::envs::fleet {

class FleetAgents final : public rl::MultiAgentBatch {
 public:
  FleetAgents(FleetConfig config, int envs, std::uint64_t seed);

  const rl::BatchSpec& spec() const override { return spec_; }
  void reset(std::span<float> observations) override;
  void step(std::span<const int> actions, const rl::BatchStep& out) override;
  /// Throws core::Error: the arena's actions are discrete.
  void step_continuous(std::span<const float> actions, const rl::BatchStep& out) override;
  void state(std::span<float> out) const override;

  const FleetBatch& arenas() const { return batch_; }
  /// How each environment's last episode ended, and its length (as FleetStep has them).
  std::span<const Outcome> outcomes() const { return outcomes_; }
  std::span<const int> lengths() const { return lengths_; }

 private:
  FleetBatch batch_;
  rl::BatchSpec spec_;
  std::vector<float> rewards_;
  std::vector<std::uint8_t> ends_;
  std::vector<Outcome> outcomes_;
  std::vector<int> lengths_;
};

}  // namespace coral::envs::fleet
