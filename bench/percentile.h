#pragma once
/// \file
/// The nearest-rank percentile of the round-trip benchmarks (as tools/jade's Java probes compute
/// it, so that both sides of a comparison are read alike), and the median of the benchmarks'
/// rounds.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

namespace coral::bench {

/// The value at rank ⌈q·n⌉ of the sorted `v` (0 for an empty one).
inline double nearest_rank(std::vector<double> v, double q) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const auto rank = static_cast<std::size_t>(std::ceil(q * static_cast<double>(v.size())));
  return v[std::min(v.size() - 1, rank == 0 ? 0 : rank - 1)];
}

/// The upper median: the value at index n/2 of the sorted `v` (0 for an empty one).
inline double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

}  // namespace coral::bench
