/// \file
/// `_coral.policy`: a policy file the command line wrote (policy/policy_file.h), read with the
/// rule its kind has, and acted with from Python:
///
/// - "shared-actor" (coral mpe train): an observation of observation_size floats → an action
///   (an int; for a continuous actor, num_actions float32 numbers); an (M, observation_size)
///   array → M actions; a dict {agent: observation} → {agent: action}
///   (what a PettingZoo parallel_env's step takes).
/// - the gridworld kinds ("tabular", "linear-q", "softmax-linear", "mlp-q"; coral grid learn):
///   a state (int) → an action, on the grid the file names (GridPolicy).
/// - "team-linear" (coral marl/arena train, import-table): the agents' positions, an (N, 2)
///   array → N actions.
///
/// Stochastic rules draw from the policy's own stream, core::Rng(seed).

#include <optional>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "core/error.h"
#include "core/rng.h"
#include "envs/gridworld/gridworld.h"
#include "policy/grid_policy.h"
#include "policy/policy_file.h"
#include "policy/shared_actor_file.h"
#include "policy/team_policy_file.h"
#include "python/bindings.h"
#include "python/json_convert.h"
#include "python/numpy_support.h"

namespace py = pybind11;

namespace coral::python {
namespace {

bool is_grid_kind(const std::string& kind) {
  return kind == "tabular" || kind == "linear-q" || kind == "softmax-linear" || kind == "mlp-q";
}

class Policy {
 public:
  Policy(const std::string& path, std::uint64_t seed, std::optional<double> epsilon, bool greedy)
      : document_(policy::read_policy_file(path)), rng_(seed), greedy_(greedy) {
    const std::string& kind = document_.kind;
    if (kind == policy::kSharedActorKind) {
      actor_ = policy::read_shared_actor(document_);
    } else if (kind == policy::kTeamLinearKind) {
      team_ = policy::team_policy_from_document(document_, std::nullopt);
      if (epsilon) team_->set_epsilon(*epsilon);
    } else if (is_grid_kind(kind)) {
      const auto config = envs::GridWorldConfig::from_json(document_.env_config);
      const policy::GridGeometry geometry{config.rows,   config.cols,       config.goal.i,
                                          config.goal.j, config.obstacle.i, config.obstacle.j};
      grid_ = policy::GridPolicy::load(document_, geometry, epsilon);
      grid_states_ = geometry.num_states();
    } else {
      throw core::Error(document_.source + ": a policy of kind \"" + kind + "\" cannot act here",
                        "coral.policy acts with shared-actor, team-linear and the gridworld "
                        "kinds (tabular, linear-q, softmax-linear, mlp-q)");
    }
  }

  const policy::PolicyDocument& document() const { return document_; }

  py::object act(const py::handle& observation) {
    if (actor_) return act_shared(observation);
    if (team_) return act_team(observation);
    const std::optional<long long> state = integer_of(observation);
    if (!state) {
      throw py::type_error(document_.source + ": a " + document_.kind +
                           " policy acts on a state (an int), not " + describe(observation));
    }
    if (*state < 0 || *state >= grid_states_) {
      throw py::value_error(document_.source + ": state " + std::to_string(*state) +
                            " is outside the policy's grid of " + std::to_string(grid_states_) +
                            " states");
    }
    return py::int_(grid_->choose(static_cast<int>(*state), rng_));
  }

  std::string description() const {
    if (grid_) return grid_->description();
    if (actor_) {
      const auto rule = actor_->rule();
      return std::string("shared-actor, ") +
             (rule == policy::SharedActorPolicy::Rule::kGreedy   ? "greedy"
              : rule == policy::SharedActorPolicy::Rule::kSample ? "sampled"
                                                                 : "deterministic continuous");
    }
    return "team-linear (" + team_->algo() + "), " + std::to_string(team_->num_agents()) +
           " agents" + (greedy_ ? ", greedy" : "");
  }

 private:
  py::object act_shared(const py::handle& observation) {
    const int size = actor_->observation_size();
    if (PyDict_Check(observation.ptr())) {
      py::dict out;
      for (const auto& [agent, one] : py::reinterpret_borrow<py::dict>(observation)) {
        out[agent] = act_shared(one);
      }
      return out;
    }
    const std::string what = document_.source + ": the observation";
    const py::array array = real_array(observation, what, "array of observation_size floats");
    const bool one = array.ndim() == 1;
    if ((array.ndim() != 1 && array.ndim() != 2) || array.shape(array.ndim() - 1) != size) {
      throw py::value_error(what + " has shape " + shape_text(array) + "; this policy acts on (" +
                            std::to_string(size) + ",) or (M, " + std::to_string(size) + ")");
    }
    const float* data = contiguous_as<float>(array, floats_);
    if (actor_->is_continuous()) return act_continuous(data, one ? 1 : array.shape(0), one);
    if (one) return py::int_(actor_->act({data, static_cast<std::size_t>(size)}, rng_));
    py::array_t<std::int64_t> actions(array.shape(0));
    for (py::ssize_t m = 0; m < array.shape(0); ++m) {
      actions.mutable_at(m) = actor_->act({data + m * size, static_cast<std::size_t>(size)}, rng_);
    }
    return actions;
  }

  // A continuous actor's actions: (width,) float32 for one observation, (M, width) for M.
  py::object act_continuous(const float* data, py::ssize_t rows, bool one) {
    const auto size = static_cast<std::size_t>(actor_->observation_size());
    const auto width = static_cast<py::ssize_t>(actor_->num_actions());
    py::array_t<float> actions =
        one ? py::array_t<float>({width}) : py::array_t<float>({rows, width});
    float* out = actions.mutable_data();
    for (py::ssize_t m = 0; m < rows; ++m)
      actor_->act_continuous({data + static_cast<std::size_t>(m) * size, size},
                             {out + m * width, static_cast<std::size_t>(width)});
    return actions;
  }

  py::object act_team(const py::handle& observation) {
    const int agents = team_->num_agents();
    const std::string what = document_.source + ": the positions";
    const py::array array = real_array(observation, what, "(N, 2) array of (x, y)");
    if (array.ndim() != 2 || array.shape(0) != agents || array.shape(1) != 2) {
      throw py::value_error(what + " have shape " + shape_text(array) + "; this policy drives " +
                            std::to_string(agents) + " agents: (" + std::to_string(agents) +
                            ", 2)");
    }
    const double* data = contiguous_as<double>(array, doubles_);
    std::vector<policy::XY> positions(static_cast<std::size_t>(agents));
    for (int i = 0; i < agents; ++i) positions[i] = {data[2 * i], data[2 * i + 1]};
    std::vector<int> chosen(static_cast<std::size_t>(agents));
    team_->act(positions, rng_, greedy_, chosen);
    py::array_t<std::int64_t> out(agents);
    for (int i = 0; i < agents; ++i) out.mutable_at(i) = chosen[i];
    return out;
  }

  policy::PolicyDocument document_;
  core::Rng rng_;
  bool greedy_;
  std::optional<policy::SharedActorPolicy> actor_;
  std::optional<policy::TeamPolicy> team_;
  std::optional<policy::GridPolicy> grid_;
  int grid_states_ = 0;
  std::vector<float> floats_;
  std::vector<double> doubles_;
};

}  // namespace

void bind_policy(py::module_& m) {
  py::class_<Policy>(m, "Policy", "A policy file read with its kind's action rule")
      .def(py::init<const std::string&, std::uint64_t, std::optional<double>, bool>(),
           py::arg("path"), py::arg("seed"), py::arg("epsilon"), py::arg("greedy"))
      .def("act", &Policy::act, py::arg("observation"))
      .def_property_readonly("kind", [](const Policy& p) { return p.document().kind; })
      .def_property_readonly("path", [](const Policy& p) { return p.document().source; })
      .def_property_readonly("description", &Policy::description)
      .def_property_readonly("env",
                             [](const Policy& p) {
                               py::dict env;
                               env["name"] = p.document().env_name;
                               env["config"] = to_python(p.document().env_config);
                               return env;
                             })
      .def_property_readonly(
          "config", [](const Policy& p) { return to_python(p.document().learner_config); });
}

}  // namespace coral::python
