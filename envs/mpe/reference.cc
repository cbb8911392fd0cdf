#include "envs/mpe/reference.h"

#include "core/error.h"
#include "envs/mpe/env.h"
#include "envs/mpe/simple.h"
#include "envs/mpe/simple_spread.h"

namespace coral::envs::mpe {

namespace {

std::vector<Vec2> points(const core::Json& object, const std::string& key, std::size_t n,
                         const std::string& context) {
  const auto rows = core::get_field<core::Json>(object, key, context);
  const std::string where = context + "." + key;
  if (!rows.is_array() || rows.size() != n)
    throw core::Error(where + " must hold " + std::to_string(n) + " [x, y] pairs");
  std::vector<Vec2> out;
  for (const auto& r : rows) {
    if (!r.is_array() || r.size() != 2 || !r[0].is_number() || !r[1].is_number())
      throw core::Error(where + " must hold [x, y] pairs of numbers");
    out.push_back({r[0].get<double>(), r[1].get<double>()});
  }
  return out;
}

// n [x, y] pairs of get(i).
template <class Get>
core::Json pairs(int n, Get get) {
  core::Json out = core::Json::array();
  for (int i = 0; i < n; ++i) {
    const Vec2 p = get(i);
    out.push_back({p.x, p.y});
  }
  return out;
}

core::Json observations(const Env& env) {
  core::Json out = core::Json::array();
  const auto size = static_cast<std::size_t>(env.observation_size());
  std::vector<float> all(size * static_cast<std::size_t>(env.num_agents()));
  env.observe_all(all);
  for (std::size_t first = 0; first < all.size(); first += size) {
    core::Json row = core::Json::array();
    for (std::size_t k = first; k < first + size; ++k) row.push_back(static_cast<double>(all[k]));
    out.push_back(std::move(row));
  }
  return out;
}

}  // namespace

core::Json replay_reference(const core::Json& reference, const std::string& context) {
  const auto params = core::get_field<core::Json>(reference, "params", context);
  const std::string pc = context + ".params";
  const auto name = core::get_field_or<std::string>(reference, "env", context, "simple_spread_v3");
  const int max_cycles = core::get_field_or<int>(params, "max_cycles", pc, 25);
  const bool continuous = core::get_field_or<bool>(params, "continuous_actions", pc, false);
  if (max_cycles < 1 || max_cycles > 1'000'000)
    throw core::Error(pc + ".max_cycles must be 1 to 1000000, not " + std::to_string(max_cycles));
  std::shared_ptr<const Scenario> scenario;
  if (name == "simple_spread_v3") {
    SpreadConfig config;
    config.agents = core::get_field<int>(params, "N", pc);
    config.local_ratio = core::get_field_or<double>(params, "local_ratio", pc, 0.5);
    config.max_cycles = max_cycles;
    config.continuous_actions = continuous;
    if (config.agents < 1 || config.agents > 1000)
      throw core::Error(pc + ".N must be 1 to 1000, not " + std::to_string(config.agents));
    if (!(config.local_ratio >= 0 && config.local_ratio <= 1))
      throw core::Error(pc + ".local_ratio must lie in [0, 1]");
    scenario = simple_spread(config);
  } else if (name == "simple_v3") {
    scenario = simple({max_cycles, continuous});
  } else {
    throw core::Error(context + ".env is \"" + name + "\"",
                      "coral replays simple_spread_v3 and simple_v3");
  }
  Env env(scenario);
  const auto n = static_cast<std::size_t>(env.num_agents());
  const auto others = static_cast<std::size_t>(env.world().entities()) - n;
  const auto init = core::get_field<core::Json>(reference, "initial_state", context);
  const std::string ic = context + ".initial_state";
  env.set_state(points(init, "agent_pos", n, ic), points(init, "agent_vel", n, ic),
                points(init, "landmark_pos", others, ic));
  std::vector<std::string> agents;
  for (std::size_t i = 0; i < n; ++i) agents.push_back("agent_" + std::to_string(i));
  core::Json out;
  out["env"] = name;
  out["params"] = params;
  out["agents"] = agents;
  out["initial_state"] = init;
  out["reset_obs"] = observations(env);
  out["steps"] = core::Json::array();
  const auto steps = core::get_field<core::Json>(reference, "steps", context);
  if (!steps.is_array()) throw core::Error(context + ".steps must be an array");
  std::vector<int> discrete(n);
  std::vector<float> values(5 * n);
  for (std::size_t s = 0; s < steps.size(); ++s) {
    const std::string sc = context + ".steps[" + std::to_string(s) + "]";
    if (env.truncated())
      throw core::Error(sc + " comes after the episode's last step (max_cycles " +
                        std::to_string(max_cycles) + ")");
    const auto actions = core::get_field<core::Json>(steps[s], "actions", sc);
    if (!actions.is_array() || actions.size() != n)
      throw core::Error(sc + ".actions must hold one action per agent (" + std::to_string(n) + ")");
    for (std::size_t i = 0; i < n; ++i) {
      const auto& a = actions[i];
      if (continuous) {
        if (!a.is_array() || a.size() != 5)
          throw core::Error(sc + ".actions[" + std::to_string(i) + "] must be 5 numbers");
        for (std::size_t k = 0; k < 5; ++k) {
          if (!a[k].is_number()) throw core::Error(sc + ".actions must hold numbers");
          values[5 * i + k] = static_cast<float>(a[k].get<double>());
        }
      } else {
        if (!a.is_number_integer() || a.get<int>() < 0 || a.get<int>() > 4)
          throw core::Error(sc + ".actions[" + std::to_string(i) + "] must be an integer 0..4");
        discrete[i] = a.get<int>();
      }
    }
    if (continuous) {
      env.step_continuous(values);
    } else {
      env.step(discrete);
    }
    core::Json step;
    step["t"] = env.steps();
    step["actions"] = actions;
    const int count = env.num_agents();
    step["u"] = pairs(count, [&](int i) { return env.action_force(i); });
    step["obs"] = observations(env);
    step["rewards"] = env.rewards();
    std::vector<int> collisions;
    for (int i = 0; i < count; ++i) collisions.push_back(env.collisions(i));
    step["collisions"] = collisions;
    step["terminations"] = std::vector<bool>(n, false);
    step["truncations"] = std::vector<bool>(n, env.truncated());
    // The parallel API removes every agent at truncation.
    step["agents_alive_after"] = env.truncated() ? std::vector<std::string>() : agents;
    step["state_after"] = {{"agent_pos", pairs(count, [&](int i) { return env.position(i); })},
                           {"agent_vel", pairs(count, [&](int i) { return env.velocity(i); })}};
    out["steps"].push_back(std::move(step));
  }
  return out;
}

}  // namespace coral::envs::mpe
