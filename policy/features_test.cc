#include "policy/features.h"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "policy/linear.h"
#include "policy/replay_buffer.h"

namespace coral::policy {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(Features, BearingPairsFollowSpecConventions) {
  // θ = atan2(dy, dx), dx along the first coordinate; the zero vector has θ = 0.
  auto p = bearing_pair(1, 0);
  EXPECT_DOUBLE_EQ(p[0], 0.0);
  EXPECT_DOUBLE_EQ(p[1], 1.0 / kPi);
  p = bearing_pair(0, 1);
  EXPECT_DOUBLE_EQ(p[0], 1.0 / kPi);
  EXPECT_NEAR(p[1], 0.0, 1e-16);
  p = bearing_pair(0, 0);
  EXPECT_EQ(p[0], 0.0);
  EXPECT_EQ(p[1], 1.0 / kPi);
  // From (5,5) the goal (25,25) and the obstacle (15,15) lie on the same diagonal.
  const GridGeometry g;
  const BearingFeatures f(g);
  const double* x = f.of(g.state_of(5, 5));
  EXPECT_DOUBLE_EQ(x[0], std::sin(kPi / 4) / kPi);
  EXPECT_DOUBLE_EQ(x[1], std::cos(kPi / 4) / kPi);
  EXPECT_DOUBLE_EQ(x[2], x[0]);
  EXPECT_DOUBLE_EQ(x[3], x[1]);
  // Above the obstacle (smaller i): the obstacle lies in +i.
  x = f.of(g.state_of(10, 15));
  EXPECT_DOUBLE_EQ(x[2], 0.0);
  EXPECT_DOUBLE_EQ(x[3], 1.0 / kPi);
}

TEST(Features, BearingsAreScaleInvariant) {
  // The thesis' transfer: cell (10i−?, ...) of the ×10 grid sees the same bearings when it is
  // the scaled image of a 30×30 cell.
  GridGeometry small, big{300, 300, 250, 250, 150, 150};
  const BearingFeatures a(small), b(big);
  for (int i : {1, 7, 20, 30}) {
    for (int j : {2, 15, 29}) {
      const double* x = a.of(small.state_of(i, j));
      const double* y = b.of(big.state_of(10 * i, 10 * j));
      for (int k = 0; k < 4; ++k) EXPECT_NEAR(x[k], y[k], 1e-15);
    }
  }
}

TEST(Features, DistancesAreNormalisedByTheDiagonal) {
  const GridGeometry g;
  const DistanceFeatures f(g);
  EXPECT_DOUBLE_EQ(f.max_distance(), 29 * std::sqrt(2.0));
  const double* x = f.of(g.state_of(5, 5));
  EXPECT_DOUBLE_EQ(x[0], 1.0 / (29 * std::sqrt(2.0)));
  EXPECT_DOUBLE_EQ(x[1], 20 * std::sqrt(2.0) / (29 * std::sqrt(2.0)));
  EXPECT_DOUBLE_EQ(x[2], 10 * std::sqrt(2.0) / (29 * std::sqrt(2.0)));
}

TEST(Features, OneHotPlanes) {
  const GridGeometry g;
  const OneHotPlanes planes(g);
  EXPECT_EQ(planes.size(), 2700);
  const auto active = planes.active(g.state_of(5, 5));
  EXPECT_EQ(active[0], 4 * 30 + 4);
  EXPECT_EQ(active[1], 900 + 24 * 30 + 24);
  EXPECT_EQ(active[2], 1800 + 14 * 30 + 14);
  std::vector<double> dense(2700);
  planes.dense(g.state_of(5, 5), dense);
  double sum = 0;
  for (double v : dense) sum += v;
  EXPECT_EQ(sum, 3.0);
  EXPECT_EQ(dense[active[1]], 1.0);
  std::vector<double> wrong(10);
  EXPECT_THROW(planes.dense(0, wrong), core::Error);
}

TEST(Features, GeometryErrorsNameTheField) {
  GridGeometry g;
  g.goal_i = 31;
  try {
    g.validate();
    FAIL();
  } catch (const core::Error& e) {
    EXPECT_NE(std::string(e.what()).find("goal (31,25) lies outside"), std::string::npos);
  }
}

TEST(Linear, ActionBlockLayout) {
  LinearActionValues q(4, 4);
  ASSERT_EQ(q.size(), 17);
  for (int k = 0; k < 17; ++k) q.weights()[k] = k;
  const double phi[4] = {1, 2, 3, 4};
  // q(s, a) = w0 + w[1+4a .. 4+4a]·φ
  EXPECT_EQ(q.value(phi, 0), 0 + 1 * 1 + 2 * 2 + 3 * 3 + 4 * 4);
  EXPECT_EQ(q.value(phi, 3), 0 + 13 * 1 + 14 * 2 + 15 * 3 + 16 * 4);
  EXPECT_EQ(q.greedy(phi), 3);
  q.add_scaled_features(phi, 1, 0.5);
  EXPECT_EQ(q.weights()[0], 0.5);
  EXPECT_EQ(q.weights()[5], 5 + 0.5);
  EXPECT_EQ(q.weights()[8], 8 + 2.0);
  EXPECT_EQ(q.weights()[1], 1.0);
  // Ties go to the first action.
  LinearActionValues zero(4, 4);
  EXPECT_EQ(zero.greedy(phi), 0);
}

TEST(Linear, SoftmaxLogGradientMatchesFiniteDifferences) {
  SoftmaxLinearPolicy pi(4, 4);
  core::Rng rng(3);
  for (double& w : pi.weights()) w = rng.uniform(-1, 1);
  const double phi[4] = {0.1, -0.3, 0.25, 0.2};
  double p[4];
  pi.probabilities(phi, p);
  EXPECT_NEAR(p[0] + p[1] + p[2] + p[3], 1.0, 1e-15);
  const int action = 2;
  SoftmaxLinearPolicy stepped = pi;
  stepped.add_scaled_log_gradient(phi, action, p, 1.0);  // θ' − θ = ∇ln π(a|s)
  for (int k = 0; k < pi.size(); ++k) {
    const double h = 1e-6;
    SoftmaxLinearPolicy plus = pi, minus = pi;
    plus.weights()[k] += h;
    minus.weights()[k] -= h;
    double pp[4], pm[4];
    plus.probabilities(phi, pp);
    minus.probabilities(phi, pm);
    const double numeric = (std::log(pp[action]) - std::log(pm[action])) / (2 * h);
    EXPECT_NEAR(stepped.weights()[k] - pi.weights()[k], numeric, 1e-8) << "weight " << k;
  }
  // Sampling follows the probabilities.
  int counts[4] = {0, 0, 0, 0};
  for (int n = 0; n < 40000; ++n) ++counts[pi.sample(p, rng)];
  for (int a = 0; a < 4; ++a) EXPECT_NEAR(counts[a] / 40000.0, p[a], 0.01);
}

TEST(ReplayBuffer, IsFifoOfFixedCapacity) {
  ReplayBuffer<int> buffer(3);
  EXPECT_FALSE(buffer.full());
  for (int k = 1; k <= 5; ++k) buffer.push(k);
  EXPECT_TRUE(buffer.full());
  EXPECT_EQ(buffer.size(), 3u);
  EXPECT_EQ(buffer.at_age(0), 3);
  EXPECT_EQ(buffer.at_age(2), 5);
  core::Rng rng(1);
  int seen[6] = {};
  for (int n = 0; n < 300; ++n) ++seen[buffer.sample(rng)];
  EXPECT_EQ(seen[1] + seen[2], 0);
  EXPECT_GT(seen[3], 60);
  EXPECT_GT(seen[4], 60);
  EXPECT_GT(seen[5], 60);
  EXPECT_THROW(ReplayBuffer<int>(0), core::Error);
}

}  // namespace
}  // namespace coral::policy
