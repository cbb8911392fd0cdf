#pragma once
/// \file
/// simple_spread (simple_spread.h) as an rl::ParallelEnv with discrete actions: the observation
/// is every agent's 6N float32 numbers, agent after agent (the global state of MPE.md); step
/// returns the rewards and, at max_cycles, truncation for every agent (never termination).

#include <cstdint>
#include <span>
#include <vector>

#include "envs/mpe/env.h"
#include "envs/mpe/simple_spread.h"
#include "rl/parallel_env.h"
#include "rl/spaces.h"

namespace coral::envs::mpe {

/// The parallel environment.
class SpreadEnv {
 public:
  using Observation = std::vector<float>;

  explicit SpreadEnv(SpreadConfig config = {});

  int num_agents() const { return env_.num_agents(); }
  const Observation& reset(std::uint64_t seed);
  const Observation& reset();
  const rl::ParallelStep<Observation>& step(std::span<const int> actions);
  rl::DiscreteSpace action_space(int /*agent*/) const { return {5}; }
  bool contains(const Observation& observation) const;
  int steps() const { return env_.steps(); }
  int max_steps() const { return env_.scenario().max_cycles(); }
  const Env& world() const { return env_; }

 private:
  Env env_;
  std::uint64_t next_seed_ = 0;
  Observation reset_observation_;
  rl::ParallelStep<Observation> step_;
};

static_assert(rl::ParallelEnv<SpreadEnv>);

}  // namespace coral::envs::mpe
