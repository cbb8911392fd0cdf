/// \file
/// `_coral.mpe`: every MPE2 scenario (envs/mpe, by module name through its registry) for
/// coral.mpe.
///
/// - `Scenario`: a scenario made from MPE2's options, and what Python builds the spaces, names
///   and drawings from (agents' names, observation sizes, action spaces, entity sizes, memory).
/// - `Parallel`: one environment stepped with PettingZoo's parallel-API dicts, built here in
///   C++ so that the dict API costs one call per step: `step(actions)` takes {agent: action} and
///   returns (observations, rewards, terminations, truncations, infos), every array and dict
///   new (a caller may keep them, as with MPE2).
/// - `Vector` (mpe_vector_bindings.cc): the batch of E environments as numpy views.

#include <cmath>
#include <cstring>
#include <optional>
#include <string>
#include <vector>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "envs/mpe/batch.h"
#include "envs/mpe/env.h"
#include "python/bindings.h"
#include "python/mpe_scenario.h"
#include "python/numpy_support.h"

namespace py = pybind11;

namespace coral::python {
namespace {

// The (count, 2) float64 array of vector(k) for k < count.
template <class Get>
py::array_t<double> vectors(int count, Get vector) {
  py::array_t<double> out({count, 2});
  auto view = out.mutable_unchecked<2>();
  for (int k = 0; k < count; ++k) {
    const mpe::Vec2 v = vector(k);
    view(k, 0) = v.x, view(k, 1) = v.y;
  }
  return out;
}

// An (rows, 2) float64 array as points; throws ValueError naming `what` for another shape.
std::vector<mpe::Vec2> points(const py::handle& value, std::size_t rows, const std::string& what) {
  const auto array = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(value);
  if (!array || array.ndim() != 2 || static_cast<std::size_t>(array.shape(0)) != rows ||
      array.shape(1) != 2) {
    throw py::value_error(what + " must be " + std::to_string(rows) +
                          " (x, y) pairs, an array of shape (" + std::to_string(rows) + ", 2)");
  }
  std::vector<mpe::Vec2> out(rows);
  for (std::size_t k = 0; k < rows; ++k) out[k] = {array.at(k, 0), array.at(k, 1)};
  return out;
}

// `count` numbers of `value` (None: none, which the environment reads as zeros); throws
// ValueError naming `what` for another count.
template <class T>
std::vector<T> numbers(const py::handle& value, std::size_t count, const std::string& what,
                       const std::string& form) {
  if (value.is_none()) return {};
  const auto array = py::array_t<T, py::array::c_style | py::array::forcecast>::ensure(value);
  if (!array || static_cast<std::size_t>(array.size()) != count) {
    throw py::value_error(what + " must be " + std::to_string(count) + " " + form);
  }
  return std::vector<T>(array.data(), array.data() + count);
}

// The numbers one step of a scenario draws (collect_treasure's respawns), given in the order it
// draws them: a recording of MPE2's episode replayed instead of coral's stream.
class ListDraws final : public mpe::Draws {
 public:
  explicit ListDraws(std::vector<double> numbers) : numbers_(std::move(numbers)) {}
  double uniform(double lo, double hi) override {
    const double x = next();
    if (!(x >= lo && x < hi)) {
      throw core::Error("draws[" + std::to_string(used_ - 1) + "] is " + core::Json(x).dump() +
                        ", not a number in [" + core::Json(lo).dump() + ", " +
                        core::Json(hi).dump() + ") as the scenario draws it");
    }
    return x;
  }
  int integer(int n) override {
    const double x = next();
    if (!(x >= 0 && x < n && x == std::floor(x))) {
      throw core::Error("draws[" + std::to_string(used_ - 1) + "] is " + core::Json(x).dump() +
                        ", not an integer 0.." + std::to_string(n - 1) +
                        " as the scenario draws it");
    }
    return static_cast<int>(x);
  }
  // Throws core::Error unless the step drew every number.
  void finish() const {
    if (used_ != numbers_.size()) {
      throw core::Error("the step's draws hold " + std::to_string(numbers_.size()) +
                        " numbers; the scenario drew " + std::to_string(used_));
    }
  }

 private:
  double next() {
    if (used_ >= numbers_.size()) {
      throw core::Error("the step's draws hold " + std::to_string(numbers_.size()) +
                        " numbers; the scenario draws more");
    }
    return numbers_[used_++];
  }
  std::vector<double> numbers_;
  std::size_t used_ = 0;
};

// "0 none, 1 -x, 2 +x, 3 -y, 4 +y" and the words of Discrete(moves × words).
std::string discrete_meaning(int choices, bool moves, int dim_c) {
  const std::string movement = "0 none, 1 -x, 2 +x, 3 -y, 4 +y";
  if (moves && choices == 5) return movement;
  if (moves) {
    return "movement a % 5 (" + movement + "), word a // 5 (0 to " + std::to_string(dim_c - 1) +
           ")";
  }
  return "the word to say (0 to " + std::to_string(choices - 1) + ")";
}

class Parallel {
 public:
  explicit Parallel(const ScenarioHandle& scenario)
      : scenario_(scenario),
        env_(scenario.get()),
        agents_(env_.num_agents()),
        continuous_(env_.scenario().continuous_actions()),
        observations_(static_cast<std::size_t>(env_.observation_total())),
        discrete_(static_cast<std::size_t>(agents_)),
        continuous_actions_(static_cast<std::size_t>(scenario.action_width())) {
    for (int i = 0; i < agents_; ++i) {
      names_.emplace_back(scenario->agent_name(i));
      sizes_.push_back(scenario->observation_size(i));
      offsets_.push_back(scenario->observation_offset(i));
    }
  }

  const mpe::Env& env() const { return env_; }
  mpe::Env& env() { return env_; }

  py::dict reset(std::uint64_t seed) {
    env_.reset(seed);
    draws_.reset();
    return observation_dict();
  }

  // A new episode from a given state: the agents' positions and velocities, the other
  // entities' (landmarks') positions, the agents' communication (None: zeros) and the
  // scenario's memory (None: zeros).
  py::dict set_state(const py::handle& agent_pos, const py::handle& agent_vel,
                     const py::handle& other_pos, const py::handle& agent_c, const py::handle& ints,
                     const py::handle& reals) {
    const auto agents = static_cast<std::size_t>(agents_);
    const auto& spec = env_.world().spec();
    const auto others = static_cast<std::size_t>(env_.world().entities() - agents_);
    const auto pos = points(agent_pos, agents, "agent_pos");
    const auto vel = points(agent_vel, agents, "agent_vel");
    const auto landmarks = points(other_pos, others, "landmark_pos");
    const auto comm =
        numbers<double>(agent_c, agents * static_cast<std::size_t>(spec.dim_c), "agent_c",
                        "numbers (dim_c " + std::to_string(spec.dim_c) + " per agent, shape (" +
                            std::to_string(agents) + ", " + std::to_string(spec.dim_c) + "))");
    const auto i =
        numbers<int>(ints, static_cast<std::size_t>(spec.memory_ints), "memory", "integers");
    const auto r =
        numbers<double>(reals, static_cast<std::size_t>(spec.memory_reals), "memory", "numbers");
    mpe::StartState state;
    state.agent_pos = pos;
    state.agent_vel = vel;
    state.other_pos = landmarks;
    state.agent_c = comm;
    state.ints = i;
    state.reals = r;
    env_.set_state(state);
    draws_.reset();
    return observation_dict();
  }

  // The numbers the next step's scenario draws (a recording), or None for the episode's stream.
  void set_draws(const py::handle& numbers) {
    if (numbers.is_none()) {
      draws_.reset();
      return;
    }
    const auto array =
        py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(numbers);
    if (!array || array.ndim() != 1) {
      throw py::value_error(
          "draws must be a list of numbers (what the step's scenario draws, "
          "in order), or None");
    }
    draws_.emplace(std::vector<double>(array.data(), array.data() + array.size()));
  }

  py::tuple step(const py::handle& actions) {
    read_actions(actions);
    if (draws_) env_.set_draws(&*draws_);
    try {
      if (continuous_) {
        env_.step_continuous(continuous_actions_);
      } else {
        env_.step(discrete_);
      }
    } catch (...) {
      env_.set_draws(nullptr);
      draws_.reset();
      throw;
    }
    env_.set_draws(nullptr);
    if (draws_) {
      const ListDraws used = std::move(*draws_);
      draws_.reset();
      used.finish();
    }
    py::dict rewards, terminations, truncations, infos;
    const bool truncated = env_.truncated(), terminated = env_.terminated();
    for (int i = 0; i < agents_; ++i) {
      const py::str& name = names_[static_cast<std::size_t>(i)];
      rewards[name] = py::float_(env_.rewards()[static_cast<std::size_t>(i)]);
      terminations[name] = py::bool_(terminated);
      truncations[name] = py::bool_(truncated);
      infos[name] = py::dict();
    }
    return py::make_tuple(observation_dict(), rewards, terminations, truncations, infos);
  }

  // Checks agent i's action as step would (TypeError or ValueError naming the agent).
  void check_action(int agent, const py::handle& value) {
    if (agent < 0 || agent >= agents_) throw py::key_error("no agent " + std::to_string(agent));
    if (continuous_) {
      read_box_action(value, agent);
    } else {
      read_discrete_action(value, agent);
    }
  }

  py::array_t<float> observe(int agent) {
    if (agent < 0 || agent >= agents_) throw py::key_error("no agent " + std::to_string(agent));
    const auto size = sizes_[static_cast<std::size_t>(agent)];
    py::array_t<float> out(size);
    env_.observe(agent, {out.mutable_data(), static_cast<std::size_t>(size)});
    return out;
  }

  // Every agent's observation, concatenated (MPE2's state()).
  py::array_t<float> state() {
    py::array_t<float> out(static_cast<py::ssize_t>(observations_.size()));
    env_.observe_all({out.mutable_data(), observations_.size()});
    return out;
  }

  // Every entity's position (agents first), an (M, 2) float64 array.
  py::array_t<double> positions() const {
    return vectors(env_.world().entities(), [&](int m) { return env_.position(m); });
  }

  // The agents' velocities, an (N, 2) float64 array.
  py::array_t<double> velocities() const {
    return vectors(agents_, [&](int i) { return env_.velocity(i); });
  }

  // The agents' communication states, an (N, dim_c) float64 array.
  py::array_t<double> comm() const {
    const int dim_c = env_.world().dim_c();
    py::array_t<double> out({agents_, dim_c});
    for (int i = 0; i < agents_ && dim_c > 0; ++i) {
      std::memcpy(out.mutable_data(i, 0), env_.world().comm(0, i),
                  sizeof(double) * static_cast<std::size_t>(dim_c));
    }
    return out;
  }

  // Every entity's colour as MPE2 draws it ((M, 3) float64, 0..1) and whether it is shown
  // ((M,) bool): the scenario's colour() and visible().
  py::tuple colours() const {
    const mpe::Worlds& w = env_.world();
    const int m = w.entities();
    py::array_t<double> colour({m, 3});
    py::array_t<bool> shown(m);
    for (int k = 0; k < m; ++k) {
      const mpe::Colour c = env_.scenario().colour(w, 0, k);
      colour.mutable_at(k, 0) = c.r, colour.mutable_at(k, 1) = c.g, colour.mutable_at(k, 2) = c.b;
      shown.mutable_at(k) = env_.scenario().visible(w, 0, k);
    }
    return py::make_tuple(colour, shown);
  }

  // The scenario's memory by field name (Scenario::memory): a list of ints or floats each.
  py::dict memory() const {
    py::dict out;
    const mpe::Worlds& w = env_.world();
    for (const auto& field : env_.scenario().memory()) {
      py::list values;
      for (int k = 0; k < field.count; ++k) {
        if (field.integer) {
          values.append(py::int_(w.ints(0)[field.offset + k]));
        } else {
          values.append(py::float_(w.reals(0)[field.offset + k]));
        }
      }
      out[py::str(field.name)] = std::move(values);
    }
    return out;
  }

 private:
  py::dict observation_dict() {
    env_.observe_all(observations_);
    py::dict out;
    for (int i = 0; i < agents_; ++i) {
      const auto k = static_cast<std::size_t>(i);
      py::array_t<float> one(sizes_[k]);
      std::memcpy(one.mutable_data(), observations_.data() + offsets_[k],
                  sizeof(float) * static_cast<std::size_t>(sizes_[k]));
      out[names_[k]] = std::move(one);
    }
    return out;
  }

  std::string agent_name(int i) const { return scenario_->agent_name(i); }

  // The live agents, for error messages: "agent_0, agent_1, agent_2".
  std::string name_list() const {
    std::string out;
    for (int i = 0; i < agents_; ++i) out += (i ? ", " : "") + agent_name(i);
    return out;
  }

  // Reads {agent: action} into discrete_ or continuous_actions_; throws KeyError for a missing
  // or unknown agent, TypeError or ValueError for an action that is not one of the space.
  void read_actions(const py::handle& actions) {
    if (!PyDict_Check(actions.ptr())) {
      throw py::type_error("step takes a dict {agent: action}, not a " +
                           py::str(actions.get_type().attr("__name__")).cast<std::string>());
    }
    const auto dict = py::reinterpret_borrow<py::dict>(actions);
    for (int i = 0; i < agents_; ++i) {
      const py::str& name = names_[static_cast<std::size_t>(i)];
      PyObject* value = PyDict_GetItemWithError(dict.ptr(), name.ptr());
      if (value == nullptr) {
        if (PyErr_Occurred()) throw py::error_already_set();
        throw py::key_error("no action for " + agent_name(i) +
                            ": step needs one for every live agent (" + name_list() + ")");
      }
      if (continuous_) {
        read_box_action(py::handle(value), i);
      } else {
        discrete_[static_cast<std::size_t>(i)] = read_discrete_action(py::handle(value), i);
      }
    }
    if (static_cast<int>(dict.size()) != agents_) {
      for (const auto& [key, value] : dict) {
        bool known = false;
        for (const py::str& name : names_) known = known || key.equal(name);
        if (!known) {
          throw py::key_error("unknown agent " + py::repr(key).cast<std::string>() +
                              ": the live agents are " + name_list());
        }
      }
    }
  }

  int read_discrete_action(const py::handle& value, int agent) const {
    const std::string whose = "the action of " + agent_name(agent);
    const int choices = scenario_.discrete_actions(agent);
    const std::string space = "Discrete(" + std::to_string(choices) + ")";
    const std::optional<long long> number = integer_of(value);
    if (!number) {
      throw py::type_error(whose + " is " + describe(value) + "; " + space +
                           " actions are the ints 0 to " + std::to_string(choices - 1));
    }
    if (*number < 0 || *number >= choices) {
      const bool moves = env_.world().spec().entities[static_cast<std::size_t>(agent)].movable;
      throw py::value_error(whose + " is " + std::to_string(*number) + ", outside " + space + ": " +
                            discrete_meaning(choices, moves, env_.world().dim_c()));
    }
    return static_cast<int>(*number);
  }

  void read_box_action(const py::handle& value, int agent) {
    const std::string whose = "the action of " + agent_name(agent);
    const int width = scenario_.action_width(agent);
    const std::string w = std::to_string(width);
    const std::string space = "Box(0, 1, (" + w + ",), float32)";
    const py::array array = real_array(value, whose, "array of " + w + " floats (" + space + ")");
    if (array.ndim() != 1 || array.shape(0) != width) {
      throw py::value_error(whose + " has shape " + shape_text(array) + "; " + space +
                            " actions have shape (" + w + ",)");
    }
    const auto floats =
        py::array_t<float, py::array::c_style | py::array::forcecast>::ensure(array);
    std::memcpy(continuous_actions_.data() + scenario_.action_offset(agent), floats.data(),
                sizeof(float) * static_cast<std::size_t>(width));
  }

  ScenarioHandle scenario_;
  mpe::Env env_;
  int agents_;
  bool continuous_;
  std::vector<py::str> names_;
  std::vector<int> sizes_, offsets_;
  std::vector<float> observations_;
  std::vector<int> discrete_;
  std::vector<float> continuous_actions_;
  std::optional<ListDraws> draws_;
};

}  // namespace

void bind_mpe_scenario(py::module_& m) {
  using S = ScenarioHandle;
  py::class_<S>(m, "Scenario", "An MPE2 scenario made from its constructor options")
      .def(py::init<const std::string&, const py::dict&>(), py::arg("name"), py::arg("options"))
      .def_property_readonly("name", [](const S& s) { return s->name(); })
      .def_property_readonly("num_agents", [](const S& s) { return s->agents(); })
      .def_property_readonly("agent_names",
                             [](const S& s) {
                               std::vector<std::string> out;
                               for (int i = 0; i < s->agents(); ++i)
                                 out.push_back(s->agent_name(i));
                               return out;
                             })
      .def_property_readonly("observation_sizes",
                             [](const S& s) {
                               std::vector<int> out;
                               for (int i = 0; i < s->agents(); ++i)
                                 out.push_back(s->observation_size(i));
                               return out;
                             })
      .def_property_readonly("observation_total", [](const S& s) { return s->observation_total(); })
      .def_property_readonly("discrete_actions", [](const S& s) { return s.discrete_actions(); })
      .def_property_readonly("action_widths", [](const S& s) { return s.action_widths(); })
      .def_property_readonly("action_offsets", [](const S& s) { return s.action_offsets(); })
      .def_property_readonly("action_width", [](const S& s) { return s.action_width(); })
      .def_property_readonly("homogeneous", &S::homogeneous)
      .def_property_readonly(
          "entities", [](const S& s) { return static_cast<int>(s->world().entities.size()); })
      .def_property_readonly("sizes",
                             [](const S& s) {
                               std::vector<double> out;
                               for (const auto& e : s->world().entities) out.push_back(e.size);
                               return out;
                             })
      .def_property_readonly("movable",
                             [](const S& s) {
                               std::vector<bool> out;
                               for (const auto& e : s->world().entities) out.push_back(e.movable);
                               return out;
                             })
      .def_property_readonly(
          "silent",
          [](const S& s) {
            std::vector<bool> out;
            for (int i = 0; i < s->agents(); ++i)
              out.push_back(s->world().entities[static_cast<std::size_t>(i)].silent);
            return out;
          })
      .def_property_readonly("dim_c", [](const S& s) { return s->world().dim_c; })
      .def_property_readonly("max_cycles", [](const S& s) { return s->max_cycles(); })
      .def_property_readonly("continuous_actions",
                             [](const S& s) { return s->continuous_actions(); })
      .def_property_readonly("stages", [](const S& s) { return s->stages(); })
      .def_property_readonly("memory_ints", [](const S& s) { return s->world().memory_ints; })
      .def_property_readonly("memory_reals", [](const S& s) { return s->world().memory_reals; })
      .def_property_readonly(
          "memory",
          [](const S& s) {
            py::list out;
            for (const auto& f : s->memory())
              out.append(py::make_tuple(f.name, f.integer, f.offset, f.count));
            return out;
          },
          "(name, integer, offset, count) of each field of the scenario's memory");
  m.def("scenario_names", &mpe::scenario_names, "MPE2's module names, in MPE2's order");
}

void bind_mpe(py::module_& m) {
  bind_mpe_scenario(m);
  py::class_<Parallel>(m, "Parallel",
                       "One MPE environment stepped with PettingZoo parallel-API dicts")
      .def(py::init<const ScenarioHandle&>(), py::arg("scenario"))
      .def_property_readonly("num_agents", [](const Parallel& p) { return p.env().num_agents(); })
      .def_property_readonly("entities",
                             [](const Parallel& p) { return p.env().world().entities(); })
      .def_property_readonly("steps", [](const Parallel& p) { return p.env().steps(); })
      .def_property_readonly("max_cycles",
                             [](const Parallel& p) { return p.env().scenario().max_cycles(); })
      .def_property_readonly("truncated", [](const Parallel& p) { return p.env().truncated(); })
      .def_property_readonly("terminated", [](const Parallel& p) { return p.env().terminated(); })
      .def_property_readonly("done", [](const Parallel& p) { return p.env().done(); })
      .def_property(
          "curriculum_stage", [](const Parallel& p) { return p.env().curriculum_stage(); },
          [](Parallel& p, int stage) { p.env().set_curriculum_stage(stage); },
          "The scenario's curriculum stage (set: clamped to its stages)")
      .def("reset", &Parallel::reset, py::arg("seed"), "New episode from seed; observations")
      .def("set_state", &Parallel::set_state, py::arg("agent_pos"), py::arg("agent_vel"),
           py::arg("landmark_pos"), py::arg("agent_c") = py::none(), py::arg("ints") = py::none(),
           py::arg("reals") = py::none(), "New episode from a given state; observations")
      .def("set_draws", &Parallel::set_draws, py::arg("numbers"),
           "The numbers the next step's scenario draws (a recording), or None")
      .def("step", &Parallel::step, py::arg("actions"),
           "(observations, rewards, terminations, truncations, infos) of one parallel step")
      .def("check_action", &Parallel::check_action, py::arg("agent"), py::arg("action"))
      .def("observe", &Parallel::observe, py::arg("agent"))
      .def("state", &Parallel::state)
      .def("positions", &Parallel::positions, "(M, 2) positions of every entity, agents first")
      .def("velocities", &Parallel::velocities, "(N, 2) velocities of the agents")
      .def("comm", &Parallel::comm, "(N, dim_c) communication states of the agents")
      .def("memory", &Parallel::memory, "The scenario's memory, {field: [numbers]}")
      .def("colours", &Parallel::colours,
           "((M, 3) colours 0..1, (M,) shown) of every entity, as MPE2 draws them")
      .def("collisions", [](const Parallel& p, int agent) { return p.env().collisions(agent); });

  bind_mpe_vector(m);
  m.def("episode_seeds", &mpe::Batch::episode_seeds, py::arg("seed"), py::arg("env"),
        py::arg("count"), "The first episode seeds of environment `env` of a batch seeded so");
}

}  // namespace coral::python
