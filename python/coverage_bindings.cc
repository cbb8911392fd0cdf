/// \file
/// `_coral.coverage`: the coverage world (envs/coverage) configured as the thesis' two-agent
/// grid (SPEC §3, envs/multigrid) or arena (SPEC §4, envs/arena), for coral.coverage. One step
/// takes every agent's action at once (the parallel API); positions come back as an (N, 2)
/// int64 array (x, y), the team reward as one number.

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include "core/error.h"
#include "envs/arena/arena.h"
#include "envs/coverage/coverage_world.h"
#include "envs/multigrid/multigrid.h"
#include "python/bindings.h"
#include "python/json_convert.h"
#include "python/numpy_support.h"

namespace py = pybind11;

namespace coral::python {
namespace {

py::array_t<std::int64_t> positions_array(const envs::Positions& positions) {
  py::array_t<std::int64_t> out({static_cast<py::ssize_t>(positions.size()), py::ssize_t{2}});
  auto view = out.mutable_unchecked<2>();
  for (std::size_t i = 0; i < positions.size(); ++i) {
    view(i, 0) = positions[i].x, view(i, 1) = positions[i].y;
  }
  return out;
}

envs::CoverageConfig config_named(const std::string& name, int agents, const std::string& task) {
  if (name == "multigrid") {
    return agents == 2 ? envs::thesis_multigrid() : envs::multigrid(agents);
  }
  if (name == "arena") return envs::arena_for(envs::arena_task_from_name(task), agents);
  throw core::Error("unknown coverage world \"" + name + "\"", "multigrid or arena");
}

class Coverage {
 public:
  explicit Coverage(envs::CoverageConfig config)
      : world_(std::move(config)), actions_(static_cast<std::size_t>(world_.num_agents())) {}

  const envs::CoverageWorld& world() const { return world_; }

  py::array_t<std::int64_t> reset(std::uint64_t seed) {
    return positions_array(world_.reset(seed));
  }
  py::array_t<std::int64_t> reset_next() { return positions_array(world_.reset()); }

  // (positions, team reward, terminated, truncated) after every agent's action (0..3 each).
  py::tuple step(const py::handle& actions) {
    const py::array array = integer_array(actions, "the actions", "(N,) int array");
    if (array.ndim() != 1 || array.shape(0) != world_.num_agents()) {
      throw py::value_error("the actions have shape " + shape_text(array) + "; this world takes " +
                            std::to_string(world_.num_agents()) + " (one per agent)");
    }
    const int* data = contiguous_as<int>(array, actions_);
    for (int i = 0; i < world_.num_agents(); ++i) {
      if (data[i] < 0 || data[i] > 3) {
        throw py::value_error("the action of agent_" + std::to_string(i) + " is " +
                              std::to_string(data[i]) +
                              ", outside Discrete(4): 0 +x, 1 +y, 2 -x, 3 -y");
      }
    }
    const auto& step = world_.step({data, static_cast<std::size_t>(world_.num_agents())});
    return py::make_tuple(positions_array(step.observation), step.rewards.at(0),
                          step.terminated.at(0) != 0, step.truncated.at(0) != 0);
  }

 private:
  envs::CoverageWorld world_;
  std::vector<int> actions_;
};

}  // namespace

void bind_coverage(py::module_& m) {
  py::class_<Coverage>(m, "Coverage", "N agents covering N goals (thesis §3.2 and §5.1)")
      .def(py::init([](const std::string& name, int agents, const std::string& task,
                       const py::dict& overrides) {
             envs::CoverageConfig config = config_named(name, agents, task);
             if (!overrides.empty()) {
               config =
                   envs::CoverageConfig::from_json(with_options(config.to_json(), overrides, name));
             }
             config.validate();
             return Coverage(std::move(config));
           }),
           py::arg("name"), py::arg("agents"), py::arg("task"), py::arg("overrides"))
      .def("reset", &Coverage::reset, py::arg("seed"))
      .def("reset", &Coverage::reset_next)
      .def("step", &Coverage::step, py::arg("actions"))
      .def_property_readonly("num_agents", [](const Coverage& c) { return c.world().num_agents(); })
      .def_property_readonly(
          "config", [](const Coverage& c) { return to_python(c.world().config().to_json()); })
      .def_property_readonly("steps", [](const Coverage& c) { return c.world().steps(); })
      .def_property_readonly("outcome", [](const Coverage& c) { return c.world().outcome(); })
      .def_property_readonly(
          "positions", [](const Coverage& c) { return positions_array(c.world().positions()); });
}

}  // namespace coral::python
