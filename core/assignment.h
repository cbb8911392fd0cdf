#pragma once
/// \file
/// The assignment problem: given an n × m cost table (n ≤ m, row-major), choose a distinct column
/// for every row so that the total cost is least. Kuhn's Hungarian method with Munkres' O(n²·m)
/// bookkeeping (row and column potentials, one shortest augmenting path per row; Kuhn 1955,
/// Munkres 1957, in the shortest-augmenting-path form of Jonker & Volgenant 1987). Among equal
/// optima the answer depends only on the table, never on anything else. Costs must be finite.
///
/// Used by the fleet arena (each robot's goal in training, the optimal assignment of the
/// episode's goals) and by the broker's Contract Net (issue 16).

#include <span>
#include <vector>

namespace coral::core {

struct Assignment {
  std::vector<int> column_of_row;  ///< the column chosen for each row
  double cost = 0;                 ///< the sum of the chosen costs
};

/// Reusable buffers: solving tables of one size again allocates nothing.
class AssignmentSolver {
 public:
  /// Solves `costs` (rows × columns, row-major, rows ≤ columns); throws core::Error naming what
  /// is wrong when the sizes do not fit or a cost is not finite.
  const Assignment& solve(std::span<const double> costs, int rows, int columns);

 private:
  Assignment result_;
  std::vector<double> u_, v_, min_to_;
  std::vector<int> row_of_column_, way_;
  std::vector<char> used_;
};

/// One-shot form of AssignmentSolver::solve.
Assignment solve_assignment(std::span<const double> costs, int rows, int columns);

}  // namespace coral::core
