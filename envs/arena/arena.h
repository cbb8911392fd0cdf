#pragma once
/// \file
/// The benchmark arena of thesis §5.1 (SPEC §4) as a `CoverageWorld` configuration: 400 × 400,
/// moves of 4 units, stations (100,100), (100,300), landmarks (200,200), (300,200); r = −0.1 a
/// step, +100 when each robot is within < 5 of a different goal, −1000 when two robots are
/// closer than 10; cap 3000; random starts with the stations as the fallback.

#include <string>

#include "envs/coverage/coverage_world.h"

namespace coral::envs {

enum class ArenaTask { kLandmarks, kStations };

/// The thesis' arena for `task` (two robots).
CoverageConfig thesis_arena(ArenaTask task);

/// The arena of `task` with `robots` robots: the thesis' for two; otherwise N landmarks evenly on
/// y = 200 between x = 200 and 300 and N stations on x = 100 between y = 100 and 300 (the
/// stations are also the fallback starts).
CoverageConfig arena_for(ArenaTask task, int robots);

/// "landmarks" or "stations"; throws `core::Error` for another name.
ArenaTask arena_task_from_name(const std::string& name);
std::string arena_task_name(ArenaTask task);

}  // namespace coral::envs
