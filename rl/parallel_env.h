#pragma once
/// \file
/// The multi-agent environment API, modelled on PettingZoo's parallel API: N agents act at once.
/// `reset(seed)` starts an episode and seeds the environment's stream, `reset()` starts the next
/// one on the same stream, `step(actions)` takes one action per agent and returns, per agent,
/// the reward and the `terminated` / `truncated` flags (as rl::Env: truncation at the step cap
/// is not termination), with the joint observation. The result lives in the environment and is
/// overwritten by the next step, so stepping allocates nothing.

#include <concepts>
#include <cstdint>
#include <span>
#include <vector>

namespace coral::rl {

/// What one parallel `step` returns (owned by the environment).
template <class Observation>
struct ParallelStep {
  Observation observation;
  std::vector<double> rewards;   ///< one per agent
  std::vector<char> terminated;  ///< one per agent
  std::vector<char> truncated;   ///< one per agent
  /// Whether the episode is over for every agent.
  bool done() const {
    for (std::size_t i = 0; i < terminated.size(); ++i) {
      if (!terminated[i] && !truncated[i]) return false;
    }
    return true;
  }
};

/// A parallel multi-agent environment.
template <class E>
concept ParallelEnv = requires(E env, const E cenv, std::uint64_t seed,
                               std::span<const int> actions) {
  typename E::Observation;
  { cenv.num_agents() } -> std::convertible_to<int>;
  { env.reset(seed) } -> std::same_as<const typename E::Observation&>;
  { env.reset() } -> std::same_as<const typename E::Observation&>;
  { env.step(actions) } -> std::same_as<const ParallelStep<typename E::Observation>&>;
  {cenv.action_space(0)};
  { cenv.contains(std::declval<const typename E::Observation&>()) } -> std::convertible_to<bool>;
  { cenv.steps() } -> std::convertible_to<int>;
  { cenv.max_steps() } -> std::convertible_to<int>;
};

}  // namespace coral::rl
