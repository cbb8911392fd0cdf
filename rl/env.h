#pragma once
/// \file
/// The single-agent environment API, modelled on Gymnasium: `reset(seed)` starts an episode and
/// seeds the environment's random stream, `reset()` starts the next episode on the same stream,
/// and `step(action)` returns the observation, the reward, `terminated` (a terminal state was
/// reached: no bootstrapping past it) and `truncated` (the episode was cut by the step cap: the
/// state is not terminal, and learners should bootstrap from it).
///
/// Environments are concrete classes checked by the `Env` concept, so that learners templated on
/// them inline `step` in their hot loops; nothing in the step path is virtual.

#include <concepts>
#include <cstdint>

namespace coral::rl {

/// What one `step` returns.
template <class Observation>
struct Step {
  Observation observation;
  double reward = 0.0;
  bool terminated = false;
  bool truncated = false;
  bool done() const { return terminated || truncated; }
};

/// A single-agent environment.
template <class E>
concept Env = requires(E env, const E cenv, std::uint64_t seed, typename E::Action action) {
  typename E::Observation;
  typename E::Action;
  { env.reset(seed) } -> std::same_as<typename E::Observation>;
  { env.reset() } -> std::same_as<typename E::Observation>;
  { env.step(action) } -> std::same_as<Step<typename E::Observation>>;
  {cenv.observation_space()};
  {cenv.action_space()};
  { cenv.steps() } -> std::convertible_to<int>;
  { cenv.max_steps() } -> std::convertible_to<int>;
};

}  // namespace coral::rl
