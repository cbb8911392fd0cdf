// The assignment solver: hand-made tables with known answers, every small random table against
// brute force over all injections, and the errors for tables that do not fit.

#include "core/assignment.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <vector>

#include "core/error.h"
#include "core/rng.h"

namespace coral::core {
namespace {

// The least total cost over every injective choice of columns, by enumeration.
double brute_force(const std::vector<double>& costs, int rows, int columns) {
  std::vector<int> perm(static_cast<std::size_t>(columns));
  std::iota(perm.begin(), perm.end(), 0);
  double best = 1e300;
  do {  // the first `rows` entries of every permutation cover every injection
    double total = 0;
    for (int r = 0; r < rows; ++r)
      total += costs[static_cast<std::size_t>(r * columns + perm[static_cast<std::size_t>(r)])];
    best = std::min(best, total);
  } while (std::next_permutation(perm.begin(), perm.end()));
  return best;
}

TEST(Assignment, HandMadeTables) {
  // The diagonal is dearest; the anti-diagonal is the one optimum.
  const std::vector<double> three = {9, 7, 1, 6, 1, 9, 1, 9, 8};
  const Assignment a = solve_assignment(three, 3, 3);
  EXPECT_EQ(a.column_of_row, (std::vector<int>{2, 1, 0}));
  EXPECT_EQ(a.cost, 3.0);
  // Greedy (row 0 takes its cheapest, column 0) is wrong here: the optimum gives it to row 1.
  const std::vector<double> greedy_trap = {1, 2, 1, 100};
  EXPECT_EQ(solve_assignment(greedy_trap, 2, 2).column_of_row, (std::vector<int>{1, 0}));
  // Two robots, three goals: each takes its near goal, the far one stays free.
  const std::vector<double> rect = {5, 1, 7, 6, 8, 2};
  const Assignment r = solve_assignment(rect, 2, 3);
  EXPECT_EQ(r.column_of_row, (std::vector<int>{1, 2}));
  EXPECT_EQ(r.cost, 3.0);
  EXPECT_TRUE(solve_assignment({}, 0, 0).column_of_row.empty());
}

TEST(Assignment, EqualsBruteForceOnRandomTables) {
  Rng rng(7);
  AssignmentSolver solver;
  for (int trial = 0; trial < 600; ++trial) {
    const int rows = rng.uniform_int(1, 6), columns = rows + rng.uniform_int(0, 2);
    std::vector<double> costs(static_cast<std::size_t>(rows * columns));
    // Integer costs in a small range make ties common; negative costs are allowed.
    for (double& c : costs) c = trial % 2 ? rng.uniform_int(-3, 5) : rng.uniform(-10, 10);
    const Assignment& a = solver.solve(costs, rows, columns);
    std::vector<int> seen = a.column_of_row;
    std::sort(seen.begin(), seen.end());
    ASSERT_TRUE(std::adjacent_find(seen.begin(), seen.end()) == seen.end()) << trial;
    ASSERT_GE(seen.front(), 0);
    ASSERT_LT(seen.back(), columns);
    double total = 0;
    for (int r = 0; r < rows; ++r)
      total += costs[static_cast<std::size_t>(r * columns +
                                              a.column_of_row[static_cast<std::size_t>(r)])];
    EXPECT_DOUBLE_EQ(a.cost, total) << trial;
    EXPECT_NEAR(a.cost, brute_force(costs, rows, columns), 1e-9) << trial;
  }
}

TEST(Assignment, SixtyFourRobotsTakeTheirOwnGoals) {
  // Goal k sits at robot k's place, every other goal is farther: the identity is the optimum.
  const int n = 64;
  std::vector<double> costs(static_cast<std::size_t>(n * n));
  for (int r = 0; r < n; ++r)
    for (int c = 0; c < n; ++c) costs[static_cast<std::size_t>(r * n + c)] = std::abs(r - c) * 1.5;
  const Assignment a = solve_assignment(costs, n, n);
  for (int r = 0; r < n; ++r) EXPECT_EQ(a.column_of_row[static_cast<std::size_t>(r)], r);
  EXPECT_EQ(a.cost, 0.0);
}

TEST(Assignment, TablesThatDoNotFitAreRefusedWithTheReason) {
  const std::vector<double> two = {1, 2};
  EXPECT_THROW(solve_assignment(two, 2, 1), Error);  // more rows than columns
  EXPECT_THROW(solve_assignment(two, 2, 2), Error);  // 2 costs for 4 cells
  const std::vector<double> nan = {1, std::nan("")};
  try {
    solve_assignment(nan, 1, 2);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("row 0, column 1"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace coral::core
