#pragma once
/// \file
/// Glue between the gridworld and the feature sets of `policy/`: the geometry of a gridworld
/// and the thesis' ε schedule of the function-approximation learners.

#include <algorithm>
#include <cmath>

#include "envs/gridworld/gridworld.h"
#include "policy/features.h"

namespace coral::algos {

/// The geometry the features of `config`'s grid need.
inline policy::GridGeometry geometry_of(const envs::GridWorldConfig& config) {
  return {config.rows,   config.cols,       config.goal.i,
          config.goal.j, config.obstacle.i, config.obstacle.j};
}

/// ε = max(base^ln(episode), floor) for the 1-based episode (SPEC §2.3: base 0.8, floor 0.3):
/// 1 in the first episode, 0.3 from episode 221 on.
struct ThesisEpsilon {
  double base = 0.8;
  double floor = 0.3;
  double at(int episode) const {
    return std::max(std::pow(base, std::log(static_cast<double>(std::max(episode, 1)))), floor);
  }
};

}  // namespace coral::algos
