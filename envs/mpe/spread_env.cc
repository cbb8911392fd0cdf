#include "envs/mpe/spread_env.h"

#include <cmath>

#include "core/rng.h"

namespace coral::envs::mpe {

SpreadEnv::SpreadEnv(SpreadConfig config) : env_(simple_spread(config)) {
  const auto n = static_cast<std::size_t>(env_.num_agents());
  const auto size = n * static_cast<std::size_t>(env_.observation_size());
  reset_observation_.assign(size, 0.0f);
  step_.observation.assign(size, 0.0f);
  step_.rewards.assign(n, 0.0);
  step_.terminated.assign(n, 0);
  step_.truncated.assign(n, 0);
}

const SpreadEnv::Observation& SpreadEnv::reset(std::uint64_t seed) {
  next_seed_ = seed;
  return reset();
}

const SpreadEnv::Observation& SpreadEnv::reset() {
  // Episode k of a seed starts from the k-th number of the seed's stream.
  next_seed_ = core::Rng(next_seed_).next();
  env_.reset(next_seed_);
  env_.observe_all(reset_observation_);
  return reset_observation_;
}

const rl::ParallelStep<SpreadEnv::Observation>& SpreadEnv::step(std::span<const int> actions) {
  env_.step(actions);
  env_.observe_all(step_.observation);
  for (std::size_t i = 0; i < step_.rewards.size(); ++i) {
    step_.rewards[i] = env_.rewards()[i];
    step_.truncated[i] = env_.truncated();
  }
  return step_;
}

bool SpreadEnv::contains(const Observation& observation) const {
  if (observation.size() != reset_observation_.size()) return false;
  for (float x : observation)
    if (!std::isfinite(x)) return false;
  return true;
}

}  // namespace coral::envs::mpe
