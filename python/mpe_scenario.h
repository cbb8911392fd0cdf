#pragma once
/// \file
/// The MPE scenarios of `_coral.mpe` (mpe_bindings.cc, mpe_vector_bindings.cc) by MPE2's names.

#include <memory>
#include <string>

#include "core/error.h"
#include "envs/mpe/scenario.h"
#include "envs/mpe/simple.h"
#include "envs/mpe/simple_spread.h"

namespace coral::python {

namespace mpe = envs::mpe;

/// Numbers in one continuous action (MPE's Box(0, 1, (5,))).
inline constexpr int kContinuousActionSize = 5;

/// The scenario MPE2 calls `name` ("simple_spread_v3" or "simple_v3"), with its options
/// (simple_v3 has one agent and no local ratio); throws core::Error for another name.
inline std::shared_ptr<const mpe::Scenario> make_scenario(const std::string& name, int agents,
                                                          double local_ratio, int max_cycles,
                                                          bool continuous) {
  if (name == "simple_spread_v3") {
    return mpe::simple_spread({agents, local_ratio, max_cycles, continuous});
  }
  if (name == "simple_v3") return mpe::simple({max_cycles, continuous});
  throw core::Error("unknown MPE scenario \"" + name + "\"", "simple_spread_v3 or simple_v3");
}

}  // namespace coral::python
