#include "algos/linear/linear_sarsa.h"

namespace coral::algos::linear {

LinearSarsaResult train_linear_sarsa(envs::GridWorld& world, const LinearSarsaConfig& config,
                                     const EpisodeCallback& on_episode) {
  check_common(config.episodes, config.gamma);
  if (!(config.alpha > 0.0 && config.alpha <= 1.0))
    throw core::Error("linear sarsa: alpha must lie in (0, 1]");
  if (!(config.initial_low <= config.initial_high)) {
    throw core::Error("linear sarsa: initial_low must not exceed initial_high");
  }
  const policy::BearingFeatures features(geometry_of(world.config()));
  LinearSarsaResult result;
  policy::LinearActionValues& q = result.values;
  core::Rng init = core::Rng::stream(config.seed, "linear-sarsa-init");
  for (double& w : q.weights()) w = init.uniform(config.initial_low, config.initial_high);
  result.episodes.reserve(static_cast<std::size_t>(config.episodes));
  core::Rng rng = core::Rng::stream(config.seed, "linear-sarsa");
  const std::uint64_t env_seed = core::Rng::stream(config.seed, "env").next();
  const double alpha = config.alpha, gamma = config.gamma;
  for (int episode = 1; episode <= config.episodes; ++episode) {
    const std::uint64_t threshold = policy::epsilon_threshold(config.epsilon.at(episode));
    int state = episode == 1 ? world.reset(env_seed) : world.reset();
    const double* phi = features.of(state);
    int action = q.epsilon_greedy(phi, threshold, rng);
    EpisodeRecord record{episode, 0, 0.0, false};
    for (;;) {
      const auto step = world.step(action);
      record.ret += step.reward;
      const double estimate = q.value(phi, action);
      if (step.terminated) {
        q.add_scaled_features(phi, action, alpha * (step.reward - estimate));
        record.terminated = true;
        break;
      }
      const double* next_phi = features.of(step.observation);
      const int next_action = q.epsilon_greedy(next_phi, threshold, rng);
      const double target = step.reward + gamma * q.value(next_phi, next_action);
      q.add_scaled_features(phi, action, alpha * (target - estimate));
      if (step.truncated) break;
      phi = next_phi;
      action = next_action;
    }
    finish_episode(result, record, world.steps(), on_episode);
  }
  return result;
}

}  // namespace coral::algos::linear
