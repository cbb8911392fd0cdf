#pragma once
/// \file
/// Value iteration specialised to the gridworld's structure (a 4-neighbour stencil with slip),
/// for speed on large grids: no transition lists, rows processed as contiguous arrays, and the
/// synchronous sweep vectorised. It computes exactly what `dp::value_iteration` computes on a
/// `GridWorldModel` — the same operations in the same order, so bit-identical values and the
/// same sweep count (tested).

#include "algos/dp/dp.h"
#include "envs/gridworld/gridworld.h"

namespace coral::algos::dp {

/// Value iteration on `world` (see `value_iteration`).
DpResult grid_value_iteration(const envs::GridWorld& world, const ValueIterationConfig& config = {});

/// Runs exactly `sweeps` sweeps of grid value iteration from `values` (for benchmarks); returns
/// the largest change of the last sweep.
double grid_value_sweeps(const envs::GridWorld& world, const ValueIterationConfig& config,
                         std::vector<double>& values, int sweeps);

}  // namespace coral::algos::dp
