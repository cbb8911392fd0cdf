#include "envs/mpe/play.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <type_traits>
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

namespace {

void snapshot(const Env& env, double episode_return, SceneTrace& trace) {
  const Worlds& w = env.world();
  const Scenario& scenario = env.scenario();
  std::vector<Vec2> where;
  std::vector<Colour> colours;
  for (int m = 0; m < w.entities(); ++m) {
    const bool shown = scenario.visible(w, 0, m);
    const double nan = std::nan("");
    where.push_back(shown ? env.position(m) : Vec2{nan, nan});
    colours.push_back(scenario.colour(w, 0, m));
  }
  std::vector<int> words;
  for (int i = 0; i < w.agents(); ++i) {
    const double* c = w.comm(0, i);
    int loudest = -1;
    for (int k = 0; k < w.dim_c(); ++k)
      if (c[k] != 0 && (loudest < 0 || c[k] > c[loudest])) loudest = k;
    words.push_back(w.spec().entities[static_cast<std::size_t>(i)].silent ? -1 : loudest);
  }
  trace.entities.push_back(std::move(where));
  trace.colours.push_back(std::move(colours));
  trace.words.push_back(std::move(words));
  trace.returns.push_back(episode_return / w.agents());
}

}  // namespace

std::map<std::string, double> returns_per_role(const Scenario& scenario,
                                               const ScenarioPlayResult& result) {
  std::map<std::string, double> sum;
  std::map<std::string, int> count;
  for (int i = 0; i < scenario.agents(); ++i) {
    const std::string r = role(scenario.agent_name(i));
    sum[r] += result.returns[static_cast<std::size_t>(i)];
    ++count[r];
  }
  for (auto& [name, value] : sum) value /= count[name];
  return sum;
}

DiscretePolicy random_policy(core::Rng& rng) {
  return [&rng](const Env& env, std::span<int> actions) {
    for (std::size_t i = 0; i < actions.size(); ++i)
      actions[i] = rng.uniform_int(0, env.world().discrete_actions(static_cast<int>(i)) - 1);
  };
}

namespace {

// The episodes of play_scenario, with actions of type Action (int: discrete, float: continuous).
template <class Action, class Policy>
ScenarioPlayResult play_episodes(std::shared_ptr<const Scenario> scenario, const Policy& policy,
                                 int episodes, std::uint64_t seed, SceneTrace* trace) {
  core::require(episodes >= 1, "mpe play: episodes must be at least 1");
  constexpr bool continuous = std::is_same_v<Action, float>;
  core::require(scenario->continuous_actions() == continuous,
                "mpe play: " + scenario->name() +
                    (continuous ? " has discrete actions; a continuous policy plays it with "
                                  "continuous_actions=true"
                                : " with continuous_actions plays continuous policies; a "
                                  "discrete one plays it with continuous_actions false"));
  Env env(std::move(scenario));
  const auto n = static_cast<std::size_t>(env.num_agents());
  core::Rng seeds(seed);
  std::vector<Action> actions(continuous ? static_cast<std::size_t>(env.world().action_width())
                                         : n);
  ScenarioPlayResult result;
  result.episodes = episodes;
  result.returns.assign(n, 0.0);
  long long steps = 0;
  for (int e = 0; e < episodes; ++e) {
    env.reset(seeds.next());
    const bool record = trace != nullptr && e == 0;
    double episode_return = 0.0;
    if (record) {
      *trace = {};
      for (const auto& entity : env.world().spec().entities) trace->sizes.push_back(entity.size);
      snapshot(env, 0.0, *trace);
    }
    while (!env.done()) {
      policy(env, std::span<Action>(actions));
      if constexpr (continuous) {
        env.step_continuous(actions);
      } else {
        env.step(actions);
      }
      for (std::size_t i = 0; i < n; ++i) {
        result.returns[i] += env.rewards()[i];
        episode_return += env.rewards()[i];
      }
      ++steps;
      if (record) snapshot(env, episode_return, *trace);
    }
  }
  for (double& r : result.returns) r /= episodes;
  result.steps = static_cast<double>(steps) / episodes;
  return result;
}

}  // namespace

ScenarioPlayResult play_scenario(std::shared_ptr<const Scenario> scenario,
                                 const DiscretePolicy& policy, int episodes, std::uint64_t seed,
                                 SceneTrace* trace) {
  return play_episodes<int>(std::move(scenario), policy, episodes, seed, trace);
}

ScenarioPlayResult play_scenario(std::shared_ptr<const Scenario> scenario,
                                 const ContinuousPolicy& policy, int episodes, std::uint64_t seed,
                                 SceneTrace* trace) {
  return play_episodes<float>(std::move(scenario), policy, episodes, seed, trace);
}

ContinuousPolicy one_hot_policy(const Scenario& scenario, DiscretePolicy discrete) {
  const WorldSpec& spec = scenario.world();
  const ActionLayout layout = action_layout(spec);
  auto chosen = std::make_shared<std::vector<int>>(static_cast<std::size_t>(spec.agents));
  return [spec, layout, chosen, discrete = std::move(discrete)](const Env& env,
                                                                std::span<float> actions) {
    discrete(env, *chosen);
    std::fill(actions.begin(), actions.end(), 0.0f);
    for (std::size_t i = 0; i < chosen->size(); ++i) {
      const auto& agent = spec.entities[i];
      int a = (*chosen)[i];
      float* out = actions.data() + layout.offset[i];
      if (agent.movable) {
        out[a % 5] = 1.0f;
        a /= 5;
        out += 5;
      }
      if (!agent.silent) out[a] = 1.0f;
    }
  };
}

ContinuousPolicy random_continuous_policy(core::Rng& rng) {
  return [&rng](const Env&, std::span<float> actions) {
    for (float& a : actions) a = static_cast<float>(rng.uniform());
  };
}

}  // namespace coral::envs::mpe
