#pragma once
/// \file
/// The MPE scenario of `_coral.mpe` (mpe_bindings.cc, mpe_vector_bindings.cc): any of MPE2's
/// twelve by module name with MPE2's constructor options (envs/mpe/registry.h), and what Python
/// reads of it to build the PettingZoo spaces, the agents' names and the drawing.

#include <memory>
#include <string>
#include <vector>

#include <pybind11/pybind11.h>

#include "envs/mpe/registry.h"
#include "envs/mpe/scenario.h"
#include "envs/mpe/world.h"
#include "python/json_convert.h"

namespace coral::python {

namespace mpe = envs::mpe;

/// A scenario made once and shared by the environments that play it, with its agents' spaces
/// (world.h's action_layout: discrete choices, continuous numbers and where they start).
class ScenarioHandle {
 public:
  /// `options`: MPE2's constructor keywords but render_mode (a dict of JSON values); throws
  /// coral.Error for an unknown scenario, an option it does not have or a value it refuses, and
  /// TypeError for a value with no JSON form.
  ScenarioHandle(const std::string& name, const pybind11::dict& options)
      : scenario_(mpe::make_scenario(name, to_json(options, name + " options"))),
        layout_(mpe::action_layout(scenario_->world())),
        offsets_(layout_.offset.begin(), layout_.offset.end() - 1) {}

  const std::shared_ptr<const mpe::Scenario>& get() const { return scenario_; }
  const mpe::Scenario& operator*() const { return *scenario_; }
  const mpe::Scenario* operator->() const { return scenario_.get(); }

  int discrete_actions(int i) const { return layout_.discrete[static_cast<std::size_t>(i)]; }
  int action_width(int i) const { return layout_.width[static_cast<std::size_t>(i)]; }
  int action_offset(int i) const { return layout_.offset[static_cast<std::size_t>(i)]; }
  const std::vector<int>& discrete_actions() const { return layout_.discrete; }
  const std::vector<int>& action_widths() const { return layout_.width; }
  const std::vector<int>& action_offsets() const { return offsets_; }  // one per agent
  int action_width() const { return layout_.offset.back(); }

  /// Every agent observes as many numbers and has the same action space.
  bool homogeneous() const {
    for (int i = 1; i < scenario_->agents(); ++i) {
      if (scenario_->observation_size(i) != scenario_->observation_size(0) ||
          discrete_actions(i) != discrete_actions(0) || action_width(i) != action_width(0))
        return false;
    }
    return true;
  }

 private:
  std::shared_ptr<const mpe::Scenario> scenario_;
  mpe::ActionLayout layout_;
  std::vector<int> offsets_;  // layout_.offset without the whole width, as Python reads it
};

/// `_coral.mpe.Scenario` and `scenario_names` (called by bind_mpe).
void bind_mpe_scenario(pybind11::module_& m);

}  // namespace coral::python
