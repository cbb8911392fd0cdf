#include "algos/linear/actor_critic.h"

namespace coral::algos::linear {

ActorCriticResult train_actor_critic(envs::GridWorld& world, const ActorCriticConfig& config,
                                     const EpisodeCallback& on_episode) {
  check_common(config.episodes, config.gamma);
  if (!(config.actor_alpha > 0.0 && config.critic_alpha > 0.0)) {
    throw core::Error("actor-critic: the step sizes must be positive");
  }
  const auto geometry = geometry_of(world.config());
  const policy::BearingFeatures features(geometry);
  const policy::DistanceFeatures critic_features(geometry);
  ActorCriticResult result;
  policy::SoftmaxLinearPolicy& actor = result.actor;
  double* w = result.critic.data();
  auto value = [&](int state) {
    const double* psi = critic_features.of(state);
    return w[0] * psi[0] + w[1] * psi[1] + w[2] * psi[2];
  };
  result.episodes.reserve(static_cast<std::size_t>(config.episodes));
  core::Rng rng = core::Rng::stream(config.seed, "actor-critic");
  const std::uint64_t env_seed = core::Rng::stream(config.seed, "env").next();
  const double gamma = config.gamma;
  double probabilities[policy::SoftmaxLinearPolicy::kMaxActions];
  for (int episode = 1; episode <= config.episodes; ++episode) {
    int state = episode == 1 ? world.reset(env_seed) : world.reset();
    EpisodeRecord record{episode, 0, 0.0, false};
    for (;;) {
      const double* phi = features.of(state);
      actor.probabilities(phi, probabilities);
      const int action = actor.sample(probabilities, rng);
      const auto step = world.step(action);
      record.ret += step.reward;
      const double delta = step.terminated
                               ? step.reward - value(state)
                               : step.reward + gamma * value(step.observation) - value(state);
      const double* psi = critic_features.of(state);
      const double critic_step = config.critic_alpha * delta;
      for (int k = 0; k < policy::DistanceFeatures::kSize; ++k) w[k] += critic_step * psi[k];
      actor.add_scaled_log_gradient(phi, action, probabilities, config.actor_alpha * delta);
      if (step.terminated) record.terminated = true;
      if (step.done()) break;
      state = step.observation;
    }
    finish_episode(result, record, world.steps(), on_episode);
  }
  return result;
}

}  // namespace coral::algos::linear
