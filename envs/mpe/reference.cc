#include "envs/mpe/reference.h"

#include "core/error.h"
#include "envs/mpe/env.h"
#include "envs/mpe/registry.h"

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

// The agents' communication states, dim_c numbers each (zeros if the file has none).
std::vector<double> comms(const core::Json& init, std::size_t agents, int dim_c,
                          const std::string& context) {
  std::vector<double> out(agents * static_cast<std::size_t>(dim_c), 0.0);
  if (!init.contains("agent_c")) return out;
  const auto& rows = init["agent_c"];
  const std::string where = context + ".agent_c";
  if (!rows.is_array() || rows.size() != agents)
    throw core::Error(where + " must hold one row per agent (" + std::to_string(agents) + ")");
  for (std::size_t i = 0; i < agents; ++i) {
    if (!rows[i].is_array() || rows[i].size() != static_cast<std::size_t>(dim_c))
      throw core::Error(where + "[" + std::to_string(i) + "] must hold dim_c (" +
                        std::to_string(dim_c) + ") numbers");
    for (int k = 0; k < dim_c; ++k) {
      if (!rows[i][k].is_number()) throw core::Error(where + " must hold numbers");
      out[i * static_cast<std::size_t>(dim_c) + static_cast<std::size_t>(k)] =
          rows[i][k].get<double>();
    }
  }
  return out;
}

// The scenario's memory fields from `init.memory`.
void read_memory(const core::Json& init, const Scenario& scenario, std::vector<int>& ints,
                 std::vector<double>& reals, const std::string& context) {
  ints.assign(static_cast<std::size_t>(scenario.world().memory_ints), 0);
  reals.assign(static_cast<std::size_t>(scenario.world().memory_reals), 0.0);
  const auto fields = scenario.memory();
  if (fields.empty()) return;
  const auto memory = core::get_field<core::Json>(init, "memory", context);
  for (const auto& f : fields) {
    const std::string where = context + ".memory." + f.name;
    const auto values = core::get_field<core::Json>(memory, f.name, context + ".memory");
    if (!values.is_array() || values.size() != static_cast<std::size_t>(f.count))
      throw core::Error(where + " must hold " + std::to_string(f.count) + " numbers");
    for (int k = 0; k < f.count; ++k) {
      const auto& v = values[static_cast<std::size_t>(k)];
      const auto at = static_cast<std::size_t>(f.offset + k);
      if (f.integer) {
        if (!v.is_number_integer()) throw core::Error(where + " must hold integers");
        ints[at] = v.get<int>();
      } else {
        if (!v.is_number()) throw core::Error(where + " must hold numbers");
        reals[at] = v.get<double>();
      }
    }
  }
}

core::Json memory_json(const Env& env) {
  core::Json out = core::Json::object();
  const Worlds& w = env.world();
  for (const auto& f : env.scenario().memory()) {
    core::Json values = core::Json::array();
    for (int k = 0; k < f.count; ++k) {
      if (f.integer) {
        values.push_back(w.ints(0)[f.offset + k]);
      } else {
        values.push_back(w.reals(0)[f.offset + k]);
      }
    }
    out[f.name] = std::move(values);
  }
  return out;
}

// n [x, y] pairs of get(i).
template <class Get>
core::Json pairs(int first, int end, Get get) {
  core::Json out = core::Json::array();
  for (int i = first; i < end; ++i) {
    const Vec2 p = get(i);
    out.push_back({p.x, p.y});
  }
  return out;
}

core::Json observations(const Env& env) {
  core::Json out = core::Json::array();
  std::vector<float> all(static_cast<std::size_t>(env.observation_total()));
  env.observe_all(all);
  std::size_t first = 0;
  for (int i = 0; i < env.num_agents(); ++i) {
    const auto size = static_cast<std::size_t>(env.observation_size(i));
    core::Json row = core::Json::array();
    for (std::size_t k = first; k < first + size; ++k) row.push_back(static_cast<double>(all[k]));
    out.push_back(std::move(row));
    first += size;
  }
  return out;
}

core::Json state_json(const Env& env) {
  const Worlds& w = env.world();
  const int n = env.num_agents();
  core::Json comm = core::Json::array();
  for (int i = 0; i < n; ++i)
    comm.push_back(std::vector<double>(w.comm(0, i), w.comm(0, i) + w.dim_c()));
  return {{"agent_pos", pairs(0, n, [&](int i) { return env.position(i); })},
          {"agent_vel", pairs(0, n, [&](int i) { return env.velocity(i); })},
          {"agent_c", std::move(comm)},
          {"landmark_pos", pairs(n, w.entities(), [&](int m) { return env.position(m); })},
          {"memory", memory_json(env)}};
}

// The numbers a step of MPE2's episode drew, handed out in order.
class RecordedDraws final : public Draws {
 public:
  RecordedDraws(const core::Json& numbers, std::string context)
      : numbers_(numbers), context_(std::move(context)) {
    if (!numbers_.is_array()) throw core::Error(context_ + " must be an array of numbers");
  }
  double uniform(double lo, double hi) override {
    const auto& v = next();
    const double x = v.get<double>();
    if (!(x >= lo && x < hi))
      throw core::Error(where() + " is " + v.dump() + ", not a number in [" +
                        core::Json(lo).dump() + ", " + core::Json(hi).dump() + ")");
    return x;
  }
  int integer(int n) override {
    const auto& v = next();
    if (!v.is_number_integer() || v.get<long long>() < 0 || v.get<long long>() >= n)
      throw core::Error(where() + " is " + v.dump() + ", not an integer 0.." +
                        std::to_string(n - 1));
    return v.get<int>();
  }
  void finish() const {
    if (used_ != numbers_.size())
      throw core::Error(context_ + " holds " + std::to_string(numbers_.size()) +
                        " numbers; the scenario drew " + std::to_string(used_));
  }

 private:
  std::string where() const { return context_ + "[" + std::to_string(used_ - 1) + "]"; }
  const core::Json& next() {
    if (used_ >= numbers_.size())
      throw core::Error(context_ + " holds " + std::to_string(numbers_.size()) +
                        " numbers; the scenario draws more");
    const auto& v = numbers_[used_++];
    if (!v.is_number()) throw core::Error(where() + " is not a number");
    return v;
  }
  const core::Json& numbers_;
  std::string context_;
  std::size_t used_ = 0;
};

// Reads step `sc`'s actions into `discrete` or `values`.
void read_actions(const core::Json& actions, const Env& env, bool continuous,
                  std::vector<int>& discrete, std::vector<float>& values, const std::string& sc) {
  const auto n = static_cast<std::size_t>(env.num_agents());
  const Worlds& w = env.world();
  if (!actions.is_array() || actions.size() != n)
    throw core::Error(sc + ".actions must hold one action per agent (" + std::to_string(n) + ")");
  for (std::size_t i = 0; i < n; ++i) {
    const auto& a = actions[i];
    const int agent = static_cast<int>(i);
    const std::string ac = sc + ".actions[" + std::to_string(i) + "]";
    if (continuous) {
      const auto width = static_cast<std::size_t>(w.action_width(agent));
      if (!a.is_array() || a.size() != width)
        throw core::Error(ac + " must be " + std::to_string(width) + " numbers");
      for (std::size_t k = 0; k < width; ++k) {
        if (!a[k].is_number()) throw core::Error(ac + " must hold numbers");
        values[static_cast<std::size_t>(w.action_offset(agent)) + k] =
            static_cast<float>(a[k].get<double>());
      }
    } else {
      const int choices = w.discrete_actions(agent);
      if (!a.is_number_integer() || a.get<long long>() < 0 || a.get<long long>() >= choices)
        throw core::Error(ac + " must be an integer 0.." + std::to_string(choices - 1));
      discrete[i] = a.get<int>();
    }
  }
}

std::shared_ptr<const Scenario> scenario_of(const core::Json& reference,
                                            const std::string& context) {
  auto params = core::get_field<core::Json>(reference, "params", context);
  const auto name = core::get_field_or<std::string>(reference, "env", context, "simple_spread_v3");
  const auto format = core::get_field_or<std::string>(reference, "format", context, "");
  if (format.ends_with("-reference/1") && params.is_object()) {
    // The first format's params name the recording too (api) and simple_v3's N (always 1).
    params.erase("api");
    if (name == "simple_v3") params.erase("N");
  }
  if (!params.is_object()) throw core::Error(context + ".params must be an object");
  try {
    return make_scenario(name, params, context + ".params.");
  } catch (const core::Error& e) {
    throw core::Error(context + ".env/params: " + e.what());
  }
}

}  // namespace

core::Json replay_reference(const core::Json& reference, const std::string& context) {
  const auto scenario = scenario_of(reference, context);
  Env env(scenario);
  if (reference.contains("curriculum_stage"))
    env.set_curriculum_stage(core::get_field<int>(reference, "curriculum_stage", context));
  const auto n = static_cast<std::size_t>(env.num_agents());
  const auto others = static_cast<std::size_t>(env.world().entities()) - n;
  const auto init = core::get_field<core::Json>(reference, "initial_state", context);
  const std::string ic = context + ".initial_state";
  const auto agent_pos = points(init, "agent_pos", n, ic);
  const auto agent_vel = points(init, "agent_vel", n, ic);
  const auto other_pos = points(init, "landmark_pos", others, ic);
  const auto agent_c = comms(init, n, env.world().dim_c(), ic);
  std::vector<int> ints;
  std::vector<double> reals;
  read_memory(init, *scenario, ints, reals, ic);
  env.set_state({agent_pos, agent_vel, other_pos, agent_c, ints, reals});
  std::vector<std::string> agents;
  for (std::size_t i = 0; i < n; ++i) agents.push_back(scenario->agent_name(static_cast<int>(i)));
  core::Json out;
  out["env"] = scenario->name();
  out["params"] = reference["params"];
  out["agents"] = agents;
  out["initial_state"] = init;
  out["reset_obs"] = observations(env);
  out["steps"] = core::Json::array();
  const auto steps = core::get_field<core::Json>(reference, "steps", context);
  if (!steps.is_array()) throw core::Error(context + ".steps must be an array");
  const bool continuous = scenario->continuous_actions();
  std::vector<int> discrete(n);
  std::vector<float> values(static_cast<std::size_t>(env.world().action_width()));
  for (std::size_t s = 0; s < steps.size(); ++s) {
    const std::string sc = context + ".steps[" + std::to_string(s) + "]";
    if (env.done())
      throw core::Error(sc + " comes after the episode's last step (max_cycles " +
                        std::to_string(scenario->max_cycles()) + ")");
    const auto actions = core::get_field<core::Json>(steps[s], "actions", sc);
    read_actions(actions, env, continuous, discrete, values, sc);
    const core::Json none = core::Json::array();
    const core::Json& drawn = steps[s].contains("draws") ? steps[s]["draws"] : none;
    RecordedDraws draws(drawn, sc + ".draws");
    env.set_draws(&draws);
    if (continuous) {
      env.step_continuous(values);
    } else {
      env.step(discrete);
    }
    draws.finish();
    env.set_draws(nullptr);
    core::Json step;
    step["t"] = env.steps();
    step["actions"] = actions;
    const int count = env.num_agents();
    step["u"] = pairs(0, count, [&](int i) { return env.action_force(i); });
    step["obs"] = observations(env);
    step["rewards"] = env.rewards();
    std::vector<int> collisions;
    for (int i = 0; i < count; ++i) collisions.push_back(env.collisions(i));
    step["collisions"] = collisions;
    step["terminations"] = std::vector<bool>(n, env.terminated());
    step["truncations"] = std::vector<bool>(n, env.truncated());
    // The parallel API removes every agent at the episode's end.
    step["agents_alive_after"] = env.done() ? std::vector<std::string>() : agents;
    step["state_after"] = state_json(env);
    out["steps"].push_back(std::move(step));
  }
  return out;
}

}  // namespace coral::envs::mpe
