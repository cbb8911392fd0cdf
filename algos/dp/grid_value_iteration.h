#pragma once
/// \file
/// Value iteration specialised to the gridworld's structure (a 4-neighbour stencil with slip),
/// for speed on large grids: no transition lists, rows processed as contiguous arrays, and the
/// synchronous sweep vectorised, and the backup factored so that it needs half the arithmetic
/// (see `combine` in the .cc). It computes what `dp::value_iteration` computes on a
/// `GridWorldModel` up to rounding in the last bits (tested: values within 1e-12, the same
/// sweep count); in-place and synchronous grid sweeps share the arithmetic exactly.

#include "algos/dp/dp.h"
#include "envs/gridworld/gridworld.h"

namespace coral::algos::dp {

/// Value iteration on `world` (see `value_iteration`).
DpResult grid_value_iteration(const envs::GridWorld& world,
                              const ValueIterationConfig& config = {});

/// Runs exactly `sweeps` sweeps of grid value iteration from `values` (for benchmarks); returns
/// the largest change of the last sweep.
double grid_value_sweeps(const envs::GridWorld& world, const ValueIterationConfig& config,
                         std::vector<double>& values, int sweeps);

}  // namespace coral::algos::dp
