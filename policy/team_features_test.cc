#include "policy/team_features.h"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "policy/team_policy.h"

namespace coral::policy {
namespace {

TeamFeatures thesis(TeamFeatureSet set = TeamFeatureSet::kBearings) {
  return TeamFeatures(set, {{14, 14}, {21, 14}}, 29 * std::sqrt(2.0), 4.0);
}

TEST(TeamFeatures, ThesisBearingsAtTheStartByHand) {
  const auto f = thesis();
  const XY agents[2] = {{7, 7}, {7, 21}};
  double phi[20];
  f.compute(agents, phi);
  const double pi = std::numbers::pi;
  const double diag = std::sqrt(0.5) / pi;                                  // θ = ±45°
  const double s2 = 1 / std::sqrt(5.0) / pi, c2 = 2 / std::sqrt(5.0) / pi;  // θ = atan2(7, 14)
  const double expected[10] = {diag, diag, s2, c2, -diag, diag, -s2, c2, 1 / pi, 0.0};
  for (int k = 0; k < 10; ++k) {
    EXPECT_NEAR(phi[k], expected[k], 1e-15) << k;
    EXPECT_EQ(phi[10 + k], phi[k]) << "both agents see the joint state";
  }
}

TEST(TeamFeatures, ZeroVectorHasAngleZero) {
  const auto f = thesis();
  const XY agents[2] = {{14, 14}, {14, 14}};
  double phi[20];
  f.compute(agents, phi);
  EXPECT_EQ(phi[0], 0.0);
  EXPECT_DOUBLE_EQ(phi[1], 1 / std::numbers::pi);
  EXPECT_EQ(phi[8], 0.0);
  EXPECT_DOUBLE_EQ(phi[9], 1 / std::numbers::pi);
}

TEST(TeamFeatures, Table32RawDistances) {
  const auto f = thesis(TeamFeatureSet::kDistances);
  const XY agents[2] = {{7, 7}, {7, 21}};
  double phi[20];
  f.compute(agents, phi);
  const double expected[10] = {7, 7, 14, 7, 7, -7, 14, -7, 0, 14};
  for (int k = 0; k < 10; ++k) EXPECT_EQ(phi[k], expected[k]) << k;
}

TEST(TeamFeatures, CriticUsesTheAssignmentWithTheSmallerSum) {
  const auto f = thesis();
  const double d_max = 29 * std::sqrt(2.0);
  double psi[4];
  const XY start[2] = {{7, 7}, {7, 21}};  // both assignments sum to the same: (g1, g2)
  f.critic(start, psi);
  EXPECT_EQ(psi[0], 1.0);
  EXPECT_DOUBLE_EQ(psi[1], std::hypot(7, 7) / d_max);
  EXPECT_DOUBLE_EQ(psi[2], std::hypot(14, 7) / d_max);
  EXPECT_DOUBLE_EQ(psi[3], 14 / d_max);
  const XY crossed[2] = {{20, 14}, {14, 15}};  // agent 1 by goal 2, agent 2 by goal 1
  f.critic(crossed, psi);
  EXPECT_DOUBLE_EQ(psi[1], 1 / d_max);
  EXPECT_DOUBLE_EQ(psi[2], 1 / d_max);
}

TEST(TeamFeatures, LocalFeaturesDoNotGrowWithN) {
  std::vector<XY> goals = {{10, 10}, {20, 10}, {10, 20}, {20, 20}};
  TeamFeatures f(TeamFeatureSet::kLocal, goals, 29 * std::sqrt(2.0), 4.0);
  EXPECT_EQ(f.size(), 5);
  const XY agents[4] = {{9, 10}, {11, 10}, {21, 21}, {10, 25}};
  int assigned[4];
  f.assign_goals(agents, assigned);
  // Greedy by distance: agents 0 and 1 are both 1 from goal 0; agent 0 (lower index) gets it.
  EXPECT_EQ(assigned[0], 0);
  EXPECT_EQ(assigned[2], 3);
  EXPECT_EQ(assigned[3], 2);
  EXPECT_EQ(assigned[1], 1);
  double phi[20];
  f.compute(agents, phi);
  // Agent 0: goal 0 straight along +x; nearest agent 1 at distance 2, p = 1 − 2/4 = 0.5.
  EXPECT_NEAR(phi[0], 0.0, 1e-15);
  EXPECT_DOUBLE_EQ(phi[1], 1 / std::numbers::pi);
  EXPECT_DOUBLE_EQ(phi[4], 0.5);
  EXPECT_DOUBLE_EQ(phi[3], 0.5 / std::numbers::pi);
  // Agent 3 is alone: p = 0.
  EXPECT_EQ(phi[19], 0.0);
}

TEST(TeamFeatures, ErrorsNameTheProblem) {
  EXPECT_THROW(TeamFeatures(TeamFeatureSet::kBearings, {{1, 1}, {2, 2}, {3, 3}}, 10, 4),
               core::Error);
  EXPECT_THROW(team_feature_set_from_name("angles"), core::Error);
}

TEST(TeamPolicy, RoundTripsAndRejectsWrongSizes) {
  TeamPolicy p("maac", thesis(), ActionRule::kSoftmax, false);
  for (auto& w : p.weights()) {
    for (std::size_t k = 0; k < w.weights().size(); ++k) w.weights()[k] = 0.1 * k - 1.7;
  }
  p.critic() = {0.5, -1.25, 3.0, 1e-17};
  const auto json = p.to_json();
  const auto back = TeamPolicy::from_json(json, "p.json");
  EXPECT_EQ(back.to_json(), json);
  auto bad = json;
  bad["agents"][1]["weights"].erase(0);
  try {
    TeamPolicy::from_json(bad, "p.json");
    FAIL();
  } catch (const core::Error& e) {
    EXPECT_NE(std::string(e.what()).find("agents[1].weights has 40 numbers, expected 41"),
              std::string::npos);
  }
  bad = json;
  bad["features"]["set"] = "nope";
  EXPECT_THROW(TeamPolicy::from_json(bad, "p.json"), core::Error);
}

TEST(TeamPolicy, JointActionsDecodeAgentOneFirst) {
  TeamPolicy p("cq", thesis(), ActionRule::kEpsilonGreedy, true);
  EXPECT_EQ(p.weights().size(), 1u);
  EXPECT_EQ(p.weights()[0].size(), 161);
  // Make joint action 1·4 + 3 = 7 the best by its block's bias-like weight on feature 9.
  p.weights()[0].weights()[1 + 7 * 10 + 8] = 100.0;
  const XY agents[2] = {{7, 7}, {7, 21}};
  core::Rng rng(1);
  int actions[2];
  p.act(agents, rng, true, actions);
  EXPECT_EQ(actions[0], 1);
  EXPECT_EQ(actions[1], 3);
}

}  // namespace
}  // namespace coral::policy
