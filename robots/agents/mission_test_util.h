#pragma once
/// \file
/// For tests of missions: the error a configuration is refused with.

#include <string>

#include "core/error.h"
#include "robots/agents/mission.h"

namespace coral::robots::agents::testing {

/// What Mission(config) throws (core::Error's text), or "no error" when it accepts `config`.
inline std::string mission_error(const MissionConfig& config) {
  try {
    Mission m(config);
  } catch (const core::Error& e) {
    return e.what();
  }
  return "no error";
}

}  // namespace coral::robots::agents::testing
