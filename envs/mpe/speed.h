#pragma once
/// \file
/// How fast a batch of an MPE scenario's environments steps (`coral mpe bench`): E environments on
/// T threads with uniform random actions (each agent's own choices) drawn before the clock starts
/// (a table of 64 steps' actions, cycled), so the figure is the environment's alone, as the MPE2
/// baseline (bench/mpe2_speed.py) measures MPE2's.

#include <cstdint>
#include <memory>

#include "envs/mpe/scenario.h"

namespace coral::envs::mpe {

struct SpeedResult {
  int agents = 0, envs = 0, threads = 0;
  long long steps = 0;  ///< batch steps timed
  double seconds = 0;
  double env_steps_per_s = 0;
  double agent_steps_per_s = 0;
};

/// Steps a batch `steps` times after a warm-up of max_cycles steps.
SpeedResult measure_speed(std::shared_ptr<const Scenario> scenario, int envs, int threads,
                          long long steps, std::uint64_t seed);

}  // namespace coral::envs::mpe
