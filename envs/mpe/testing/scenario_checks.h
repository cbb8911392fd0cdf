#pragma once
/// \file
/// What the MPE scenarios' own tests share: the message a scenario's options are refused with,
/// and one agent's observation.

#include <string>
#include <vector>

#include "core/error.h"
#include "core/json.h"
#include "envs/mpe/env.h"
#include "envs/mpe/registry.h"

namespace coral::envs::mpe {

/// The error make_scenario(name, options) throws, "" if it accepts them.
inline std::string option_error(const std::string& name, const core::Json& options) {
  try {
    make_scenario(name, options);
  } catch (const core::Error& e) {
    return e.what();
  }
  return "";
}

/// Agent i's observation (a new vector).
inline std::vector<float> observation(const Env& env, int agent) {
  std::vector<float> out(static_cast<std::size_t>(env.observation_size(agent)));
  env.observe(agent, out);
  return out;
}

}  // namespace coral::envs::mpe
