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

/// The arena of `task` with `robots` robots: the thesis' for two; for 1, 3 and 4, N landmarks
/// evenly on y = 200 between x = 200 and 300 and N stations on x = 100 between y = 100 and 300;
/// from 5 on (where those lines would put goals closer than a robot can pass between: 25 units
/// at 5, 1.6 at 64), the stations on a square grid kArenaGridSpacing apart, ⌈√N⌉ columns, row by
/// row, centred in the arena, and landmark k half a spacing up and right of station k, so that
/// every goal is ≥ 28 units from every other and 64 robots fit (issue 34). The stations are
/// also the fallback starts.
CoverageConfig arena_for(ArenaTask task, int robots);

/// The grid spacing of arena_for from 5 robots on.
inline constexpr int kArenaGridSpacing = 40;

/// "landmarks" or "stations"; throws `core::Error` for another name.
ArenaTask arena_task_from_name(const std::string& name);
std::string arena_task_name(ArenaTask task);

}  // namespace coral::envs
