#include "policy/spread_assignment.h"

#include <cmath>
#include <string>

#include "core/error.h"

namespace coral::policy {

int SpreadAssignment::landmark(std::span<const float> observation) {
  const std::size_t size = observation.size();
  if (size < 6 || size % 6 != 0)
    throw core::Error(
        "simple_spread assignment: an observation of " + std::to_string(size) + " numbers",
        "simple_spread_v3's observation has 6N numbers for N agents");
  const int n = static_cast<int>(size / 6);
  costs_.resize(static_cast<std::size_t>(n) * static_cast<std::size_t>(n));
  const float* landmarks = observation.data() + 4;
  const float* others = landmarks + 2 * n;
  // Row 0 is this agent (at the origin of its own view), rows 1 … N − 1 the others in order.
  for (int a = 0; a < n; ++a) {
    const float ax = a == 0 ? 0.0f : others[2 * (a - 1)];
    const float ay = a == 0 ? 0.0f : others[2 * (a - 1) + 1];
    for (int l = 0; l < n; ++l) {
      const double dx = static_cast<double>(landmarks[2 * l] - ax);
      const double dy = static_cast<double>(landmarks[2 * l + 1] - ay);
      costs_[static_cast<std::size_t>(a * n + l)] = std::sqrt(dx * dx + dy * dy);
    }
  }
  return solver_.solve(costs_, n, n).column_of_row[0];
}

void SpreadAssignment::assigned_input(std::span<const float> observation, float* out) {
  const int l = landmark(observation);
  out[0] = observation[static_cast<std::size_t>(4 + 2 * l)];
  out[1] = observation[static_cast<std::size_t>(5 + 2 * l)];
}

}  // namespace coral::policy
