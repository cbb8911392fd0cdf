#pragma once
/// \file
/// Every MPE2 scenario by its module name (`simple_tag_v3`; the name without its version is
/// accepted too), made from MPE2's constructor options (options.h): what `coral mpe
/// --scenario NAME --option key=value`, the reference replay and the Python modules use.

#include <memory>
#include <string>
#include <vector>

#include "core/json.h"
#include "envs/mpe/scenario.h"

namespace coral::envs::mpe {

/// MPE2's module names, in MPE2's order.
std::vector<std::string> scenario_names();

/// The scenario `name` with `options` (an object, or null for the defaults); throws core::Error
/// for an unknown name (listing the known ones) or an option the scenario does not have or
/// refuses (naming it and the accepted ones).
/// `where` says where the options came from in errors (e.g. "ep.json.params.").
std::shared_ptr<const Scenario> make_scenario(const std::string& name, const core::Json& options,
                                              const std::string& where = "");

}  // namespace coral::envs::mpe
