#pragma once
/// \file
/// Spaces (Gymnasium's vocabulary): the set of valid observations or actions.

#include <cstdint>

#include "core/rng.h"

namespace coral::rl {

/// The integers 0 .. n-1.
struct DiscreteSpace {
  int n = 0;
  bool contains(int x) const { return x >= 0 && x < n; }
  int sample(core::Rng& rng) const {
    return static_cast<int>(rng.below(static_cast<std::uint64_t>(n)));
  }
};

}  // namespace coral::rl
