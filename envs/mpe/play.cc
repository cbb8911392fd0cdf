#include "envs/mpe/play.h"

#include <cmath>
#include <vector>

#include "core/error.h"
#include "core/rng.h"

namespace coral::envs::mpe {

PlayResult play(const SpreadConfig& config, const DiscretePolicy& policy, int episodes,
                std::uint64_t seed, EpisodeTrace* trace) {
  core::require(episodes >= 1, "mpe play: episodes must be at least 1");
  Env env(simple_spread(config));
  core::Rng seeds(seed);
  std::vector<int> actions(static_cast<std::size_t>(config.agents));
  double total = 0.0;
  long long occupied = 0, collisions = 0;
  double final_distance = 0.0;
  for (int e = 0; e < episodes; ++e) {
    env.reset(seeds.next());
    const bool record = trace != nullptr && e == 0;
    double episode_return = 0.0;
    auto snapshot = [&] {
      std::vector<Vec2> frame;
      for (int i = 0; i < config.agents; ++i) frame.push_back(env.position(i));
      trace->agents.push_back(std::move(frame));
      trace->returns.push_back(episode_return / config.agents);
    };
    if (record) {
      *trace = {};
      for (int j = 0; j < config.agents; ++j)
        trace->landmarks.push_back(env.position(config.agents + j));
      snapshot();
    }
    while (!env.truncated()) {
      policy(env, actions);
      env.step(actions);
      for (double r : env.rewards()) episode_return += r;
      for (int i = 0; i < config.agents; ++i) collisions += env.collisions(i);
      if (record) snapshot();
    }
    total += episode_return;
    for (int j = 0; j < config.agents; ++j) {
      const Vec2 l = env.position(config.agents + j);
      double nearest = 1e300;
      for (int i = 0; i < config.agents; ++i) {
        const Vec2 p = env.position(i);
        nearest = std::min(nearest, std::hypot(p.x - l.x, p.y - l.y));
      }
      occupied += nearest < 0.1;
      final_distance += nearest;
    }
  }
  PlayResult result;
  result.episodes = episodes;
  const double per_agent = static_cast<double>(episodes) * config.agents;
  result.occupied = static_cast<double>(occupied) / per_agent;
  result.collisions = static_cast<double>(collisions) / per_agent;
  result.final_distance = final_distance / per_agent;
  result.mean_return = total / per_agent;
  return result;
}

}  // namespace coral::envs::mpe
