/// \file
/// `_coral.mpe`: MPE's simple_spread_v3 and simple_v3 (envs/mpe) for coral.mpe.
///
/// - `Parallel`: one environment stepped with PettingZoo's parallel-API dicts, built here in
///   C++ so that the dict API costs one call per step: `step(actions)` takes {agent: action} and
///   returns (observations, rewards, terminations, truncations, infos), every array and dict
///   new (a caller may keep them, as with MPE2).
/// - `Vector` (mpe_vector_bindings.cc): the batch of E environments as numpy views.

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
#include "viz/particles.h"

namespace py = pybind11;

namespace coral::python {
namespace {

std::string agent_name(int i) { return "agent_" + std::to_string(i); }

// The live agents, for error messages: "agent_0, agent_1, agent_2".
std::string name_list(int agents) {
  std::string out;
  for (int i = 0; i < agents; ++i) out += (i ? ", " : "") + agent_name(i);
  return out;
}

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
                          " (x, y) pairs, an array of " + "shape (" + std::to_string(rows) +
                          ", 2)");
  }
  std::vector<mpe::Vec2> out(rows);
  for (std::size_t k = 0; k < rows; ++k) out[k] = {array.at(k, 0), array.at(k, 1)};
  return out;
}

class Parallel {
 public:
  explicit Parallel(std::shared_ptr<const mpe::Scenario> scenario)
      : env_(std::move(scenario)),
        agents_(env_.num_agents()),
        size_(env_.observation_size()),
        continuous_(env_.scenario().continuous_actions()),
        observations_(static_cast<std::size_t>(agents_ * size_)),
        discrete_(static_cast<std::size_t>(agents_)),
        continuous_actions_(static_cast<std::size_t>(agents_ * kContinuousActionSize)) {
    for (int i = 0; i < agents_; ++i) names_.emplace_back(agent_name(i));
  }

  const mpe::Env& env() const { return env_; }

  py::dict reset(std::uint64_t seed) {
    env_.reset(seed);
    return observation_dict();
  }

  // A new episode from a given state: the agents' positions and velocities, then the other
  // entities' (landmarks') positions.
  py::dict set_state(const py::handle& agent_pos, const py::handle& agent_vel,
                     const py::handle& other_pos) {
    const auto agents = static_cast<std::size_t>(agents_);
    const auto others = static_cast<std::size_t>(env_.world().entities() - agents_);
    env_.set_state(points(agent_pos, agents, "agent_pos"), points(agent_vel, agents, "agent_vel"),
                   points(other_pos, others, "landmark_pos"));
    return observation_dict();
  }

  py::tuple step(const py::handle& actions) {
    read_actions(actions);
    if (continuous_) {
      env_.step_continuous(continuous_actions_);
    } else {
      env_.step(discrete_);
    }
    py::dict rewards, terminations, truncations, infos;
    const bool truncated = env_.truncated();
    for (int i = 0; i < agents_; ++i) {
      const py::str& name = names_[static_cast<std::size_t>(i)];
      rewards[name] = py::float_(env_.rewards()[static_cast<std::size_t>(i)]);
      terminations[name] = py::bool_(false);
      truncations[name] = py::bool_(truncated);
      infos[name] = py::dict();
    }
    return py::make_tuple(observation_dict(), rewards, terminations, truncations, infos);
  }

  py::array_t<float> observe(int agent) {
    if (agent < 0 || agent >= agents_) throw py::key_error("no agent " + std::to_string(agent));
    py::array_t<float> out(size_);
    env_.observe(agent, {out.mutable_data(), static_cast<std::size_t>(size_)});
    return out;
  }

  // The N observations concatenated (MPE2's state()).
  py::array_t<float> state() {
    py::array_t<float> out(static_cast<py::ssize_t>(agents_) * size_);
    env_.observe_all({out.mutable_data(), static_cast<std::size_t>(agents_ * size_)});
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

 private:
  py::dict observation_dict() {
    env_.observe_all(observations_);
    py::dict out;
    for (int i = 0; i < agents_; ++i) {
      py::array_t<float> one(size_);
      std::memcpy(one.mutable_data(), observations_.data() + static_cast<std::size_t>(i) * size_,
                  sizeof(float) * static_cast<std::size_t>(size_));
      out[names_[static_cast<std::size_t>(i)]] = std::move(one);
    }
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
                            ": step needs one for every live agent (" + name_list(agents_) + ")");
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
                              ": the live agents are " + name_list(agents_));
        }
      }
    }
  }

  int read_discrete_action(const py::handle& value, int agent) const {
    const std::string whose = "the action of " + agent_name(agent);
    const std::optional<long long> number = integer_of(value);
    if (!number) {
      throw py::type_error(whose + " is " + describe(value) +
                           "; Discrete(5) actions are the ints 0 to 4");
    }
    if (*number < 0 || *number > 4) {
      throw py::value_error(whose + " is " + std::to_string(*number) +
                            ", outside Discrete(5): 0 none, 1 -x, 2 +x, 3 -y, 4 +y");
    }
    return static_cast<int>(*number);
  }

  void read_box_action(const py::handle& value, int agent) {
    const std::string whose = "the action of " + agent_name(agent);
    const py::array array =
        real_array(value, whose, "array of 5 floats (Box(0, 1, (5,), float32))");
    if (array.ndim() != 1 || array.shape(0) != kContinuousActionSize) {
      throw py::value_error(whose + " has shape " + shape_text(array) +
                            "; Box(0, 1, (5,), float32) actions have shape (5,)");
    }
    const auto floats =
        py::array_t<float, py::array::c_style | py::array::forcecast>::ensure(array);
    std::memcpy(
        continuous_actions_.data() + static_cast<std::size_t>(agent) * kContinuousActionSize,
        floats.data(), sizeof(float) * kContinuousActionSize);
  }

  mpe::Env env_;
  int agents_, size_;
  bool continuous_;
  std::vector<py::str> names_;
  std::vector<float> observations_;
  std::vector<int> discrete_;
  std::vector<float> continuous_actions_;
};

// The still of an episode: frames (T + 1, N, 2) agent positions, landmarks (L, 2).
py::array_t<std::uint8_t> render_rgb(const py::handle& frames, const py::handle& landmarks,
                                     double agent_size, double landmark_size, int pixels,
                                     const std::string& title, const std::string& caption) {
  const auto f = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(frames);
  const auto l = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(landmarks);
  if (!f || f.ndim() != 3 || f.shape(2) != 2 || !l || l.ndim() != 2 || l.shape(1) != 2) {
    throw py::value_error("render_rgb takes frames of shape (T + 1, N, 2) and landmarks (L, 2)");
  }
  viz::ParticleEpisode episode;
  episode.title = title;
  episode.caption = caption;
  episode.pixels = pixels;
  episode.landmark_size = landmark_size;
  episode.agent_sizes.assign(static_cast<std::size_t>(f.shape(1)), agent_size);
  for (py::ssize_t t = 0; t < f.shape(0); ++t) {
    auto& frame = episode.frames.emplace_back();
    for (py::ssize_t i = 0; i < f.shape(1); ++i) frame.emplace_back(f.at(t, i, 0), f.at(t, i, 1));
  }
  for (py::ssize_t k = 0; k < l.shape(0); ++k)
    episode.landmarks.emplace_back(l.at(k, 0), l.at(k, 1));
  const std::vector<std::uint8_t> rgb = viz::render_rgb(episode);
  py::array_t<std::uint8_t> out({pixels, pixels, 3});
  std::memcpy(out.mutable_data(), rgb.data(), rgb.size());
  return out;
}

}  // namespace

void bind_mpe(py::module_& m) {
  py::class_<Parallel>(m, "Parallel",
                       "One MPE environment stepped with PettingZoo parallel-API dicts")
      .def(py::init([](const std::string& scenario, int agents, double local_ratio, int max_cycles,
                       bool continuous) {
             return Parallel(make_scenario(scenario, agents, local_ratio, max_cycles, continuous));
           }),
           py::arg("scenario"), py::arg("N"), py::arg("local_ratio"), py::arg("max_cycles"),
           py::arg("continuous_actions"))
      .def_property_readonly("num_agents", [](const Parallel& p) { return p.env().num_agents(); })
      .def_property_readonly("observation_size",
                             [](const Parallel& p) { return p.env().observation_size(); })
      .def_property_readonly("entities",
                             [](const Parallel& p) { return p.env().world().entities(); })
      .def_property_readonly(
          "agent_size", [](const Parallel& p) { return p.env().world().spec().entities[0].size; })
      .def_property_readonly("landmark_size",
                             [](const Parallel& p) {
                               const auto& entities = p.env().world().spec().entities;
                               return entities.back().size;
                             })
      .def_property_readonly("steps", [](const Parallel& p) { return p.env().steps(); })
      .def_property_readonly("max_cycles",
                             [](const Parallel& p) { return p.env().scenario().max_cycles(); })
      .def_property_readonly("truncated", [](const Parallel& p) { return p.env().truncated(); })
      .def("reset", &Parallel::reset, py::arg("seed"), "New episode from seed; observations")
      .def("set_state", &Parallel::set_state, py::arg("agent_pos"), py::arg("agent_vel"),
           py::arg("landmark_pos"), "New episode from a given state; observations")
      .def("step", &Parallel::step, py::arg("actions"),
           "(observations, rewards, terminations, truncations, infos) of one parallel step")
      .def("observe", &Parallel::observe, py::arg("agent"))
      .def("state", &Parallel::state)
      .def("positions", &Parallel::positions, "(M, 2) positions of every entity, agents first")
      .def("velocities", &Parallel::velocities, "(N, 2) velocities of the agents")
      .def("collisions", [](const Parallel& p, int agent) { return p.env().collisions(agent); });

  bind_mpe_vector(m);
  m.def("episode_seeds", &mpe::Batch::episode_seeds, py::arg("seed"), py::arg("env"),
        py::arg("count"), "The first episode seeds of environment `env` of a batch seeded so");
  m.def("render_rgb", &render_rgb, py::arg("frames"), py::arg("landmarks"), py::arg("agent_size"),
        py::arg("landmark_size"), py::arg("pixels"), py::arg("title") = "", py::arg("caption") = "",
        "The still of an episode as an (H, W, 3) uint8 image");
}

}  // namespace coral::python
