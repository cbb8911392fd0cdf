#include "core/assignment.h"

#include <cmath>
#include <limits>
#include <string>

#include "core/error.h"

namespace coral::core {

const Assignment& AssignmentSolver::solve(std::span<const double> costs, int rows, int columns) {
  if (rows < 0 || columns < rows)
    throw Error(
        "assignment: " + std::to_string(rows) + " rows and " + std::to_string(columns) + " columns",
        "every row needs a column of its own: rows ≤ columns");
  if (costs.size() != static_cast<std::size_t>(rows) * static_cast<std::size_t>(columns))
    throw Error("assignment: " + std::to_string(costs.size()) + " costs for a " +
                    std::to_string(rows) + " × " + std::to_string(columns) + " table",
                "give rows × columns costs, row-major");
  for (std::size_t k = 0; k < costs.size(); ++k)
    if (!std::isfinite(costs[k]))
      throw Error("assignment: the cost of row " + std::to_string(k / columns) + ", column " +
                      std::to_string(k % columns) + " is not finite",
                  "give every pair a finite cost (a large one to discourage it)");
  constexpr double kInf = std::numeric_limits<double>::infinity();
  // 1-based rows and columns; column 0 is the virtual start of each augmenting path.
  const auto m1 = static_cast<std::size_t>(columns) + 1;
  u_.assign(static_cast<std::size_t>(rows) + 1, 0.0);
  v_.assign(m1, 0.0);
  row_of_column_.assign(m1, 0);
  way_.assign(m1, 0);
  min_to_.resize(m1);
  used_.resize(m1);
  auto cost = [&](int r, int c) {
    return costs[static_cast<std::size_t>(r - 1) * static_cast<std::size_t>(columns) +
                 static_cast<std::size_t>(c - 1)];
  };
  for (int r = 1; r <= rows; ++r) {
    row_of_column_[0] = r;
    int c0 = 0;
    std::fill(min_to_.begin(), min_to_.end(), kInf);
    std::fill(used_.begin(), used_.end(), 0);
    do {  // grow the shortest-path tree until it reaches a free column
      used_[static_cast<std::size_t>(c0)] = 1;
      const int r0 = row_of_column_[static_cast<std::size_t>(c0)];
      double delta = kInf;
      int c1 = 0;
      for (int c = 1; c <= columns; ++c) {
        const auto cu = static_cast<std::size_t>(c);
        if (used_[cu]) continue;
        const double reduced = cost(r0, c) - u_[static_cast<std::size_t>(r0)] - v_[cu];
        if (reduced < min_to_[cu]) {
          min_to_[cu] = reduced;
          way_[cu] = c0;
        }
        if (min_to_[cu] < delta) {
          delta = min_to_[cu];
          c1 = c;
        }
      }
      for (int c = 0; c <= columns; ++c) {
        const auto cu = static_cast<std::size_t>(c);
        if (used_[cu]) {
          u_[static_cast<std::size_t>(row_of_column_[cu])] += delta;
          v_[cu] -= delta;
        } else {
          min_to_[cu] -= delta;
        }
      }
      c0 = c1;
    } while (row_of_column_[static_cast<std::size_t>(c0)] != 0);
    do {  // flip the path
      const int c1 = way_[static_cast<std::size_t>(c0)];
      row_of_column_[static_cast<std::size_t>(c0)] = row_of_column_[static_cast<std::size_t>(c1)];
      c0 = c1;
    } while (c0 != 0);
  }
  result_.column_of_row.assign(static_cast<std::size_t>(rows), -1);
  result_.cost = 0;
  for (int c = 1; c <= columns; ++c) {
    const int r = row_of_column_[static_cast<std::size_t>(c)];
    if (r == 0) continue;
    result_.column_of_row[static_cast<std::size_t>(r - 1)] = c - 1;
  }
  for (int r = 1; r <= rows; ++r)
    result_.cost += cost(r, result_.column_of_row[static_cast<std::size_t>(r - 1)] + 1);
  return result_;
}

Assignment solve_assignment(std::span<const double> costs, int rows, int columns) {
  AssignmentSolver solver;
  return solver.solve(costs, rows, columns);
}

}  // namespace coral::core
