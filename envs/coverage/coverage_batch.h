#pragma once
/// \file
/// The coverage world (coverage_world.h: the thesis' two-agent gridworld, §3.2, and its arena,
/// §5.1) as the learners' interface (rl/multi_agent_batch.h): E worlds of N agents, one group
/// "agent" (4 actions: +x, +y, −x, −y, the thesis' order), for the deep learners that the
/// thesis' tabular ones (algos/marl/marl.h) are compared with.
///
/// Observation of agent i (floats): its position (x − 1)/(W − 1), (y − 1)/(H − 1); then every
/// goal relative to it, (gx − x)/(W − 1), (gy − y)/(H − 1), in the config's order; then every other
/// agent likewise, in agent order — 2 + 2·goals + 2·(N − 1) numbers (a side of one cell counts
/// as 1). The global state: every agent's position, then every goal's, in those units.
/// Rewards are the world's team reward (the same for every agent); success and collision
/// terminate, the step cap truncates. World e draws its random starts from the stream
/// (seed, "coverage.batch", e); the worlds step on the calling thread (`threads` is accepted
/// for the interface; the numbers would not depend on it).

#include <cstdint>
#include <vector>

#include "envs/coverage/coverage_world.h"
#include "rl/multi_agent_batch.h"

namespace coral::envs {

class CoverageBatch final : public rl::MultiAgentBatch {
 public:
  /// Throws core::Error for an invalid config (CoverageConfig::validate) or envs < 1.
  CoverageBatch(const CoverageConfig& config, int envs, std::uint64_t seed);

  const rl::BatchSpec& spec() const override { return spec_; }
  void reset(std::span<float> observations) override;
  /// Throws core::Error naming the environment, agent and value of an action outside 0…3.
  void step(std::span<const int> actions, const rl::BatchStep& out) override;
  /// Throws core::Error: the world's actions are discrete.
  void step_continuous(std::span<const float> actions, const rl::BatchStep& out) override;
  void state(std::span<float> out) const override;

  const CoverageWorld& world(int e) const { return worlds_[static_cast<std::size_t>(e)]; }

 private:
  void observe(int e, float* out) const;
  void state_of(std::size_t e, float* out) const;

  CoverageConfig config_;
  std::vector<CoverageWorld> worlds_;
  rl::BatchSpec spec_;
  std::uint64_t seed_;
  float sx_ = 1, sy_ = 1;  // 1 / (W − 1), 1 / (H − 1)
  bool started_ = false;
};

}  // namespace coral::envs
