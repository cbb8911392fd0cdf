#pragma once
/// \file
/// The two-agent gridworld of thesis §3.2 (SPEC §3) as a `CoverageWorld` configuration, and its
/// generalisation to N agents and N goals.

#include "envs/coverage/coverage_world.h"

namespace coral::envs {

/// SPEC §3: 30 × 30, deterministic moves of one cell, agent 1 at (7,7), agent 2 at (7,21), goals
/// (14,14) and (21,14); r = −1 a step, +10 when each agent is within distance < 2 of a different
/// goal, −100 when both share a cell; cap 3000. Cells (i, j) are positions (x, y).
CoverageConfig thesis_multigrid();

/// N agents and N goals on a rows × cols grid (the thesis' rules): goals evenly on a circle of
/// radius min(rows, cols)/4 around the centre, random starts on distinct cells off the goals.
/// For N = 2 on 30 × 30 use `thesis_multigrid()`.
CoverageConfig multigrid(int num_agents, int rows = 30, int cols = 30);

}  // namespace coral::envs
