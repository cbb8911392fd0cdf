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
/// read once (world.h: discrete choices, continuous numbers and where they start).
class ScenarioHandle {
 public:
  /// `options`: MPE2's constructor keywords but render_mode (a dict of JSON values); throws
  /// coral.Error for an unknown scenario, an option it does not have or a value it refuses, and
  /// TypeError for a value with no JSON form.
  ScenarioHandle(const std::string& name, const pybind11::dict& options)
      : scenario_(mpe::make_scenario(name, to_json(options, name + " options"))) {
    const mpe::Worlds worlds(scenario_->world(), 1);
    for (int i = 0; i < scenario_->agents(); ++i) {
      discrete_.push_back(worlds.discrete_actions(i));
      width_.push_back(worlds.action_width(i));
      offset_.push_back(worlds.action_offset(i));
    }
    action_width_ = worlds.action_width();
  }

  const std::shared_ptr<const mpe::Scenario>& get() const { return scenario_; }
  const mpe::Scenario& operator*() const { return *scenario_; }
  const mpe::Scenario* operator->() const { return scenario_.get(); }

  int discrete_actions(int i) const { return discrete_[static_cast<std::size_t>(i)]; }
  int action_width(int i) const { return width_[static_cast<std::size_t>(i)]; }
  int action_offset(int i) const { return offset_[static_cast<std::size_t>(i)]; }
  const std::vector<int>& discrete_actions() const { return discrete_; }
  const std::vector<int>& action_widths() const { return width_; }
  const std::vector<int>& action_offsets() const { return offset_; }
  int action_width() const { return action_width_; }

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
  std::vector<int> discrete_, width_, offset_;
  int action_width_ = 0;
};

/// `_coral.mpe.Scenario` and `scenario_names` (called by bind_mpe).
void bind_mpe_scenario(pybind11::module_& m);

}  // namespace coral::python
