// The simple_spread agent's landmark under the optimal assignment, from its own observation: the
// optimum where the nearest landmark is not it, and a wrong observation size named.

#include "policy/spread_assignment.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "core/error.h"

namespace coral::policy {
namespace {

// N = 2: velocity, position, landmarks relative (2 × 2), the other agent relative, its comm.
std::vector<float> two_agents(float ax, float bx, float other_x) {
  return {0, 0, 0.3f, -0.2f, ax, 0, bx, 0, other_x, 0, 0, 0};
}

TEST(SpreadAssignment, TakesTheOptimumNotTheNearest) {
  SpreadAssignment assignment;
  // Landmark 0 at +1 is the nearer (1 against 3), but the other agent stands 0.2 from it:
  // 3 + 0.2 beats 1 + 4.2, so this agent takes landmark 1.
  EXPECT_EQ(assignment.landmark(two_agents(1.0f, -3.0f, 1.2f)), 1);
  // With the other agent behind this one, each takes its nearer landmark.
  EXPECT_EQ(assignment.landmark(two_agents(1.0f, -3.0f, -1.5f)), 0);
  float out[2] = {9, 9};
  assignment.assigned_input(two_agents(1.0f, -3.0f, 1.2f), out);
  EXPECT_EQ(out[0], -3.0f);
  EXPECT_EQ(out[1], 0.0f);
}

TEST(SpreadAssignment, AWrongSizeIsNamed) {
  SpreadAssignment assignment;
  try {
    assignment.landmark(std::vector<float>(13, 0.0f));
    FAIL() << "accepted 13 numbers";
  } catch (const core::Error& error) {
    EXPECT_NE(std::string(error.what()).find("13 numbers"), std::string::npos) << error.what();
  }
}

}  // namespace
}  // namespace coral::policy
