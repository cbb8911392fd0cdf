/// \file
/// `_coral.grid`: the thesis' gridworld (envs/gridworld, SPEC §2) for coral.gym.GridWorld.

#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "core/error.h"
#include "envs/gridworld/gridworld.h"
#include "python/bindings.h"
#include "python/json_convert.h"

namespace py = pybind11;

namespace coral::python {
namespace {

// The configuration from GridWorldConfig's JSON fields (`options`), then `size`: the thesis'
// transfer, which scales the grid, its cells and the step cap by size / rows.
envs::GridWorldConfig grid_config(int size, const py::dict& options) {
  envs::GridWorldConfig config = envs::GridWorldConfig::from_json(
      with_options(envs::GridWorldConfig{}.to_json(), options, "GridWorld"));
  if (size != config.rows) {
    if (config.rows != config.cols || size <= 0 || size % config.rows != 0) {
      throw core::Error("GridWorld size " + std::to_string(size) + " is not a multiple of the " +
                            std::to_string(config.rows) + " × " + std::to_string(config.cols) +
                            " grid",
                        "size scales the square grid (the thesis' 30 → 300 transfer); give rows "
                        "and cols for another shape");
    }
    config = config.scaled(size / config.rows);
  }
  config.validate();
  return config;
}

}  // namespace

void bind_grid(py::module_& m) {
  py::class_<envs::GridWorld>(m, "GridWorld", "The stochastic gridworld of thesis §2.2")
      .def(py::init([](int size, const py::dict& options) {
             return envs::GridWorld(grid_config(size, options));
           }),
           py::arg("size"), py::arg("options"))
      .def("reset", py::overload_cast<std::uint64_t>(&envs::GridWorld::reset), py::arg("seed"))
      .def("reset", py::overload_cast<>(&envs::GridWorld::reset))
      .def(
          "step",
          [](envs::GridWorld& world, const py::handle& action) {
            if (!PyLong_Check(action.ptr()) && !PyIndex_Check(action.ptr())) {
              throw py::type_error("a GridWorld action is an int 0 to 3 (+i, +j, -i, -j), not " +
                                   py::repr(action).cast<std::string>());
            }
            const auto a = py::reinterpret_steal<py::int_>(PyNumber_Index(action.ptr()));
            if (!a) throw py::error_already_set();
            const long value = a.cast<long>();
            if (value < 0 || value >= envs::kNumActions) {
              throw py::value_error("GridWorld action " + std::to_string(value) +
                                    " is outside Discrete(4): 0 +i, 1 +j, 2 -i, 3 -j");
            }
            const auto step = world.step(static_cast<int>(value));
            return py::make_tuple(step.observation, step.reward, step.terminated, step.truncated);
          },
          py::arg("action"))
      .def_property_readonly("state", &envs::GridWorld::state)
      .def_property_readonly("steps", &envs::GridWorld::steps)
      .def_property_readonly("num_states", &envs::GridWorld::num_states)
      .def_property_readonly("rows", &envs::GridWorld::rows)
      .def_property_readonly("cols", &envs::GridWorld::cols)
      .def_property_readonly(
          "config", [](const envs::GridWorld& w) { return to_python(w.config().to_json()); })
      .def("cell_of",
           [](const envs::GridWorld& w, int state) {
             const envs::Cell c = w.cell_of(state);
             return py::make_tuple(c.i, c.j);
           })
      .def("state_of",
           [](const envs::GridWorld& w, int i, int j) {
             return w.state_of({i, j});
           })
      .def("is_terminal", &envs::GridWorld::is_terminal);
}

}  // namespace coral::python
