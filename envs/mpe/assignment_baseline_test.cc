// MPE.md's centralized assignment baseline: the optimal (not the nearest) landmark, the
// lookahead's choice by hand, the assignment kept for the episode, and its score.
#include "envs/mpe/assignment_baseline.h"

#include <gtest/gtest.h>

#include <tuple>
#include <vector>

#include "core/error.h"
#include "envs/mpe/play.h"
#include "envs/mpe/simple_spread.h"

namespace coral::envs::mpe {
namespace {

Env spread(int n) {
  SpreadConfig config;
  config.agents = n;
  return Env(simple_spread(config));
}

TEST(AssignmentBaseline, TakesTheOptimalLandmarkNotTheNearest) {
  // Agent 0's nearest landmark is 0 (0.4 away), but agent 1 is 0.1 from it: the least total
  // sends agent 0 to landmark 1 (1.0 + 0.1 against 0.4 + 1.5).
  Env env = spread(2);
  const std::vector<Vec2> agents = {{0, 0}, {0.5, 0}}, still = {{0, 0}, {0, 0}},
                          landmarks = {{0.4, 0}, {-1, 0}};
  env.set_state(agents, still, landmarks);
  AssignmentBaseline baseline;
  EXPECT_THROW(baseline.landmark_of(0), core::Error);  // nothing assigned yet
  std::vector<int> actions(2);
  baseline(env, actions);
  EXPECT_EQ(baseline.landmark_of(0), 1);
  EXPECT_THROW(baseline.landmark_of(2), core::Error);
  EXPECT_EQ(baseline.landmark_of(1), 0);
  EXPECT_EQ(actions[0], 1);  // −x, toward landmark 1
  EXPECT_EQ(actions[1], 1);  // −x, toward landmark 0 at 0.4
}

TEST(AssignmentBaseline, TheLookaheadChoosesByHand) {
  Env env = spread(1);
  AssignmentBaseline baseline;
  std::vector<int> action(1);
  auto choose = [&](Vec2 p, Vec2 v, Vec2 landmark) {
    const std::vector<Vec2> a = {p}, va = {v}, l = {landmark};
    env.set_state(a, va, l);
    baseline(env, action);
    return action[0];
  };
  EXPECT_EQ(choose({0, 0}, {0, 0}, {1, 0}), 2);   // +x
  EXPECT_EQ(choose({0, 0}, {0, 0}, {0, -1}), 3);  // −y
  EXPECT_EQ(choose({0, 0}, {0, 0}, {0, 0}), 0);   // on it, at rest: no push
  // At 2 units/s toward a landmark 0.2 ahead: coasting ends at 0.2 + 0.15 + 0.1125 = 0.4625,
  // braking (v 1.5 − 0.5 = 1.0 after the push) at 0.2 + 0.1 + 0.075 = 0.375: it brakes.
  EXPECT_EQ(choose({0, 0}, {2, 0}, {0.2, 0}), 1);
}

TEST(AssignmentBaseline, KeepsTheAssignmentForTheEpisodeAndRedoesItAtAReset) {
  Env env = spread(3);
  AssignmentBaseline baseline;
  std::vector<int> actions(3);
  env.reset(11);
  baseline(env, actions);
  std::vector<int> first = {baseline.landmark_of(0), baseline.landmark_of(1),
                            baseline.landmark_of(2)};
  std::vector<int> seen(3, 0);
  for (int l : first) ++seen[static_cast<std::size_t>(l)];
  EXPECT_EQ(seen, (std::vector<int>{1, 1, 1}));  // a permutation
  while (!env.truncated()) {
    baseline(env, actions);
    for (int i = 0; i < 3; ++i)
      EXPECT_EQ(baseline.landmark_of(i), first[static_cast<std::size_t>(i)]);
    env.step(actions);
  }
  // A reset that swaps agents 0 and 1 swaps their landmarks.
  const std::vector<Vec2> still(3);
  env.reset(11);
  const std::vector<Vec2> start = {env.position(1), env.position(0), env.position(2)},
                          marks = {env.position(3), env.position(4), env.position(5)};
  env.set_state(start, still, marks);
  baseline(env, actions);
  EXPECT_EQ(baseline.landmark_of(0), first[1]);
  EXPECT_EQ(baseline.landmark_of(1), first[0]);
  EXPECT_EQ(baseline.landmark_of(2), first[2]);
  std::vector<int> wrong(2);
  EXPECT_THROW(baseline(env, wrong), core::Error);
}

TEST(AssignmentBaseline, ScoresMpeMdsBaseline) {
  // MPE.md: −7.8 (N = 3) and −18.0 (N = 8), 94.5 / 78.5 % occupied, on MPE2's resets.
  SpreadConfig config;
  for (const auto& [n, expected, occupied] :
       std::vector<std::tuple<int, double, double>>{{3, -7.8, 0.945}, {8, -18.0, 0.785}}) {
    config.agents = n;
    const PlayResult r = play(config, AssignmentBaseline(), 1000, 5);
    EXPECT_NEAR(r.mean_return, expected, 0.5) << n;
    EXPECT_NEAR(r.occupied, occupied, 0.04) << n;
    EXPECT_GT(r.collisions, 0.0) << n;
    EXPECT_LT(r.final_distance, 0.12) << n;
  }
}

}  // namespace
}  // namespace coral::envs::mpe
