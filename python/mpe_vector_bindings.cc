/// \file
/// `_coral.mpe.Vector`: `mpe::Batch` of E environments whose outputs are numpy arrays over the
/// batch's own buffers (`views()`): `step` writes them in place and returns nothing, so a step
/// copies no observation and allocates nothing when the actions are C-contiguous int32
/// (discrete) or float32 (continuous); other integer or float arrays are converted into a
/// buffer kept for that. The GIL is released while the batch steps.
///
/// Layouts (envs/mpe/batch.h): discrete actions (E, N) ints; continuous (E, W) float32 with W
/// the agents' widths summed (each agent's numbers at its action offset), or, for a scenario
/// whose agents all have one space, (E, N, w). Observations are (E, N, D) for agents that all
/// observe D numbers, otherwise (E, T) with T the agents' sizes summed (coral.mpe._vector cuts
/// it into its groups' views).

#include <algorithm>
#include <memory>
#include <optional>
#include <vector>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "envs/mpe/batch.h"
#include "python/bindings.h"
#include "python/mpe_scenario.h"
#include "python/numpy_support.h"

namespace py = pybind11;

namespace coral::python {
namespace {

class Vector {
 public:
  Vector(const ScenarioHandle& scenario, int envs, std::uint64_t seed, int threads)
      : scenario_(scenario),
        threads_(threads),
        batch_(std::make_unique<mpe::Batch>(scenario_.get(), envs, seed, threads)),
        buffers_(*batch_),
        ended_(static_cast<std::size_t>(envs)) {}

  int envs() const { return batch_->envs(); }
  int agents() const { return batch_->agents(); }
  int threads() const { return batch_->threads(); }
  const mpe::Batch& batch() const { return *batch_; }

  // A new episode everywhere; a seed starts the environments' seed streams again from it (the
  // curriculum stage stays).
  void reset(std::optional<std::uint64_t> seed) {
    if (seed) {
      batch_ = std::make_unique<mpe::Batch>(scenario_.get(), envs(), *seed, threads_);
      batch_->set_curriculum_stage(stage_);
    }
    batch_->reset(buffers_.observations);
    std::fill(ended_.begin(), ended_.end(), std::uint8_t{0});
  }

  void set_curriculum_stage(int stage) {
    batch_->set_curriculum_stage(stage);
    stage_ = batch_->worlds().stage();
  }
  int curriculum_stage() const { return batch_->worlds().stage(); }

  void step(const py::handle& actions) {
    const bool continuous = scenario_->continuous_actions();
    const py::ssize_t e = envs(), n = agents();
    const bool per_agent = scenario_.homogeneous();
    const py::ssize_t w = scenario_.action_width(0);
    std::vector<py::ssize_t> shape;
    std::string what;
    if (!continuous) {
      shape = {e, n};
      what = "(E, N) int array";
    } else if (per_agent) {
      shape = {e, n, w};
      what = "(E, N, " + std::to_string(w) + ") float32 array";
    } else {
      shape = {e, scenario_.action_width()};
      what = "(E, " + std::to_string(scenario_.action_width()) +
             ") float32 array (each agent's numbers at its action offset)";
    }
    const py::array array = continuous ? real_array(actions, "the actions", what)
                                       : integer_array(actions, "the actions", what);
    if (array.ndim() != static_cast<py::ssize_t>(shape.size()) ||
        !std::equal(shape.begin(), shape.end(), array.shape())) {
      throw py::value_error("the actions have shape " + shape_text(array) + "; this vector_env " +
                            "takes an " + what + " of shape " + shape_text(shape));
    }
    const auto out = buffers_.output();
    if (continuous) {
      const float* data = contiguous_as<float>(array, float_actions_);
      const std::span<const float> span(data, array.size());
      py::gil_scoped_release release;
      batch_->step_continuous(span, out);
    } else {
      const int* data = contiguous_as<int>(array, int_actions_);
      const std::span<const int> span(data, array.size());
      py::gil_scoped_release release;
      batch_->step(span, out);
    }
    const auto count = static_cast<std::size_t>(n);
    for (std::size_t k = 0; k < ended_.size(); ++k) {
      std::uint8_t any = 0;
      for (std::size_t i = 0; i < count; ++i) {
        any |= buffers_.terminations[k * count + i] | buffers_.truncations[k * count + i];
      }
      ended_[k] = any;
    }
  }

  // The arrays over the buffers, each with `self` as its base (which keeps the buffers alive):
  // observations float32 ((E, N, D) or (E, T), see the file's comment), rewards (E, N) float64,
  // terminations and truncations (E, N) bool, final observations (as the observations), and
  // which environments ended (E,) bool.
  static py::tuple views(const py::object& self) {
    auto& v = self.cast<Vector&>();
    const py::ssize_t e = v.envs(), n = v.agents();
    const auto flags = [&](std::vector<std::uint8_t>& data, std::vector<py::ssize_t> shape) {
      return py::array(py::dtype("bool"), std::move(shape), {}, data.data(), self);
    };
    std::vector<py::ssize_t> shape = {e, v.batch_->observation_total()};
    const auto& s = *v.scenario_;
    bool same = true;
    for (int i = 1; i < s.agents(); ++i)
      same = same && s.observation_size(i) == s.observation_size(0);
    if (same) shape = {e, n, s.observation_size(0)};
    return py::make_tuple(py::array_t<float>(shape, {}, v.buffers_.observations.data(), self),
                          py::array_t<double>({e, n}, {}, v.buffers_.rewards.data(), self),
                          flags(v.buffers_.terminations, {e, n}),
                          flags(v.buffers_.truncations, {e, n}),
                          py::array_t<float>(shape, {}, v.buffers_.final_observations.data(), self),
                          flags(v.ended_, {e}));
  }

  std::uintptr_t observation_address() const {
    return reinterpret_cast<std::uintptr_t>(buffers_.observations.data());
  }

 private:
  ScenarioHandle scenario_;
  int threads_;
  int stage_ = 0;
  std::unique_ptr<mpe::Batch> batch_;
  mpe::BatchBuffers buffers_;
  std::vector<std::uint8_t> ended_;
  std::vector<int> int_actions_;      // conversions of actions given in another integer type
  std::vector<float> float_actions_;  // ... or float type
};

}  // namespace

void bind_mpe_vector(py::module_& m) {
  py::class_<Vector>(m, "Vector", "E MPE environments stepped together into numpy views")
      .def(py::init([](const ScenarioHandle& scenario, int envs, std::uint64_t seed, int threads) {
             return std::make_unique<Vector>(scenario, envs, seed, threads);
           }),
           py::arg("scenario"), py::arg("num_envs"), py::arg("seed"), py::arg("threads"))
      .def_property_readonly("num_envs", &Vector::envs)
      .def_property_readonly("num_agents", &Vector::agents)
      .def_property_readonly("threads", &Vector::threads)
      .def_property_readonly("observation_address", &Vector::observation_address)
      .def_property("curriculum_stage", &Vector::curriculum_stage, &Vector::set_curriculum_stage,
                    "Every environment's curriculum stage (set: clamped to the scenario's)")
      .def("reset", &Vector::reset, py::arg("seed") = py::none())
      .def("step", &Vector::step, py::arg("actions"))
      .def("views", &Vector::views)
      .def("steps", [](const Vector& v, int e) { return v.batch().steps(e); })
      .def("episodes", [](const Vector& v, int e) { return v.batch().episodes(e); });
}

}  // namespace coral::python
