#include "envs/coverage/coverage_world.h"
#include "envs/coverage/coverage_batch.h"
#include "rl/batch_conformance.h"

#include <array>

#include <gtest/gtest.h>

#include "envs/arena/arena.h"
#include "envs/multigrid/multigrid.h"
#include "rl/parallel_conformance.h"

namespace coral::envs {
namespace {

void encode(const Positions& p, std::vector<double>& trace) {
  for (const auto& q : p) {
    trace.push_back(q.x);
    trace.push_back(q.y);
  }
}

const rl::ParallelStep<Positions>& act(CoverageWorld& world, std::vector<int> actions) {
  return world.step(actions);
}

TEST(MultiGrid, PassesConformance) {
  auto small_cap = thesis_multigrid();
  small_cap.max_steps = 30;
  EXPECT_TRUE(rl::check_parallel_env_conformance([&] { return CoverageWorld(small_cap); }, encode,
                                                 10, /*random_starts=*/false));
  EXPECT_TRUE(rl::check_parallel_env_conformance(
      [] {
        auto c = multigrid(4);
        c.max_steps = 50;
        return CoverageWorld(c);
      },
      encode, 10));
}

TEST(Arena, PassesConformance) {
  auto c = thesis_arena(ArenaTask::kLandmarks);
  c.max_steps = 40;
  EXPECT_TRUE(rl::check_parallel_env_conformance([&] { return CoverageWorld(c); }, encode, 10));
}

TEST(MultiGrid, ThesisStartsAndMoves) {
  CoverageWorld world(thesis_multigrid());
  const auto& start = world.reset(1);
  EXPECT_EQ(start, (Positions{{7, 7}, {7, 21}}));
  const auto& step = act(world, {0, 1});  // agent 1 +x, agent 2 +y
  EXPECT_EQ(step.observation, (Positions{{8, 7}, {7, 22}}));
  EXPECT_EQ(step.rewards, (std::vector<double>{-1.0, -1.0}));
  EXPECT_FALSE(step.terminated[0]);
  act(world, {2, 3});
  EXPECT_EQ(world.positions(), (Positions{{7, 7}, {7, 21}}));
}

TEST(MultiGrid, MoveOffTheGridLeavesThatAgentInPlace) {
  CoverageWorld world(thesis_multigrid());
  world.reset(1);
  world.reset_to({{1, 1}, {30, 30}});
  act(world, {2, 0});  // agent 1 −x off the grid, agent 2 +x off the grid
  EXPECT_EQ(world.positions(), (Positions{{1, 1}, {30, 30}}));
  act(world, {3, 1});
  EXPECT_EQ(world.positions(), (Positions{{1, 1}, {30, 30}}));
  act(world, {1, 3});
  EXPECT_EQ(world.positions(), (Positions{{1, 2}, {30, 29}}));
}

TEST(MultiGrid, SuccessForEitherAssignmentWithDistanceBelowTwo) {
  CoverageWorld world(thesis_multigrid());
  world.reset(1);
  // Agent 1 next to goal 2 (21,14), agent 2 diagonal to goal 1 (14,14): √2 < 2.
  world.reset_to({{20, 14}, {15, 16}});
  auto& step = act(world, {0, 3});  // → (21,14) and (15,15)
  EXPECT_EQ(step.rewards[0], 10.0);
  EXPECT_TRUE(step.terminated[0] && step.terminated[1]);
  EXPECT_EQ(world.outcome(), 1);
  // Distance exactly 2 is not success.
  world.reset_to({{14, 11}, {21, 13}});
  auto& not_yet = act(world, {1, 1});  // → (14,12): distance 2 from (14,14); (21,14)
  EXPECT_EQ(not_yet.rewards[0], -1.0);
  EXPECT_FALSE(not_yet.terminated[0]);
  // Both agents near the same goal is not success.
  world.reset_to({{13, 14}, {15, 13}});
  auto& same_goal = act(world, {1, 1});
  EXPECT_FALSE(same_goal.terminated[0]);
}

TEST(MultiGrid, CollisionIsCheckedLastAndOverridesSuccess) {
  CoverageWorld world(thesis_multigrid());
  world.reset(1);
  world.reset_to({{5, 5}, {7, 5}});
  auto& collision = act(world, {0, 2});  // both to (6,5)
  EXPECT_EQ(collision.rewards[1], -100.0);
  EXPECT_TRUE(collision.terminated[0]);
  EXPECT_EQ(world.outcome(), -1);
  // Goals one cell apart: both agents on one cell cover both goals, and still collide.
  auto c = thesis_multigrid();
  c.goals = {{10, 10}, {10, 11}};
  CoverageWorld close(c);
  close.reset(1);
  close.reset_to({{9, 10}, {11, 10}});
  auto& both = act(close, {0, 2});  // both to (10,10)
  EXPECT_TRUE(close.covered(both.observation));
  EXPECT_EQ(both.rewards[0], -100.0);
  EXPECT_EQ(close.outcome(), -1);
  // Swapping places is not a collision (only the positions after the moves count).
  world.reset_to({{5, 5}, {6, 5}});
  auto& swap = act(world, {0, 2});
  EXPECT_FALSE(swap.terminated[0]);
}

TEST(MultiGrid, TheCapTruncates) {
  auto c = thesis_multigrid();
  c.max_steps = 3;
  CoverageWorld world(c);
  world.reset(1);
  act(world, {1, 3});
  act(world, {3, 1});
  auto& last = act(world, {1, 3});
  EXPECT_TRUE(last.truncated[0] && last.truncated[1]);
  EXPECT_FALSE(last.terminated[0]);
}

TEST(MultiGrid, NAgentsNeedAPerfectMatching) {
  auto c = multigrid(4);
  CoverageWorld world(c);
  world.reset(2);
  Positions on_goals(c.goals.begin(), c.goals.end());
  EXPECT_TRUE(world.covered(on_goals));
  Positions two_on_one = on_goals;
  two_on_one[1] = {c.goals[0].x + 1, c.goals[0].y};
  EXPECT_FALSE(world.covered(two_on_one));
  EXPECT_EQ(c.goals.size(), 4u);
  for (int e = 0; e < 100; ++e) {
    const auto& p = world.reset();
    for (std::size_t i = 0; i < p.size(); ++i) {
      for (std::size_t k = i + 1; k < p.size(); ++k) ASSERT_NE(p[i], p[k]);
    }
  }
}

TEST(Arena, MovesCollisionsAndStarts) {
  CoverageWorld world(thesis_arena(ArenaTask::kLandmarks));
  world.reset(4);
  world.reset_to({{398, 50}, {50, 3}});
  auto& step = act(world, {0, 3});  // 402 would leave the area; 3 − 4 < 1 too
  EXPECT_EQ(step.observation, (Positions{{398, 50}, {50, 3}}));
  EXPECT_DOUBLE_EQ(step.rewards[0], -0.1);
  world.reset_to({{196, 200}, {300, 196}});
  auto& success = act(world, {0, 1});  // (200,200) and (300,200)
  EXPECT_EQ(success.rewards[0], 100.0);
  world.reset_to({{100, 100}, {100, 112}});
  auto& collision = act(world, {1, 3});  // 4 apart < 10
  EXPECT_EQ(collision.rewards[0], -1000.0);
  world.reset_to({{100, 100}, {100, 118}});
  auto& apart = act(world, {1, 3});  // 10 apart: not a collision
  EXPECT_FALSE(apart.terminated[0]);
  // Random starts cover the area; a start on a goal falls back to the stations.
  int low = 0, high = 0;
  for (int e = 0; e < 2000; ++e) {
    const auto& p = world.reset();
    for (const auto& q : p) {
      ASSERT_TRUE(q.x >= 1 && q.x <= 400 && q.y >= 1 && q.y <= 400);
      low += q.x <= 200;
      high += q.x > 200;
    }
  }
  EXPECT_NEAR(low, high, 300);
  EXPECT_DOUBLE_EQ(world.config().max_distance(), 399 * std::sqrt(2.0));
}

TEST(Coverage, ConfigErrorsAndJson) {
  auto c = thesis_multigrid();
  EXPECT_EQ(CoverageConfig::from_json(c.to_json()).to_json(), c.to_json());
  c.goals.pop_back();
  EXPECT_THROW(CoverageWorld{c}, core::Error);
  auto d = thesis_multigrid();
  d.goals[0] = {0, 5};
  try {
    CoverageWorld world(d);
    FAIL();
  } catch (const core::Error& e) {
    EXPECT_NE(std::string(e.what()).find("goal (0,5)"), std::string::npos);
  }
  CoverageWorld world(thesis_multigrid());
  world.reset(1);
  const std::vector<int> one_action = {0};
  EXPECT_THROW(world.step(one_action), core::Error);
}

}  // namespace
}  // namespace coral::envs

namespace coral::envs {
namespace {

// The learners' interface (rl/multi_agent_batch.h) over the thesis' arena (random starts) and
// its gridworld (fixed starts: another seed may give the same run), and the observation by hand.
TEST(CoverageBatch, ConformsToTheLearnersInterface) {
  CoverageConfig arena = thesis_arena(ArenaTask::kLandmarks);
  arena.max_steps = 15;
  rl::check_batch_conformance([&](std::uint64_t seed, int envs, int) {
    return std::make_unique<CoverageBatch>(arena, envs, seed);
  });
  CoverageConfig grid = thesis_multigrid();
  grid.max_steps = 9;
  rl::check_batch_conformance(
      [&](std::uint64_t seed, int envs, int) {
        return std::make_unique<CoverageBatch>(grid, envs, seed);
      },
      5, -1, false);

  CoverageConfig c;
  c.width = 5;
  c.height = 3;
  c.goals = {{5, 3}, {1, 1}};
  c.starts = {{1, 1}, {3, 2}};
  c.max_steps = 4;
  CoverageBatch batch(c, 1, 0);
  rl::BatchBuffers buffers(batch.spec());
  batch.reset(buffers.observations);
  EXPECT_EQ(buffers.observations,
            (std::vector<float>{0, 0, 1, 1, 0, 0, 0.5f, 0.5f,  // agent 0
                                0.5f, 0.5f, 0.5f, 0.5f, -0.5f, -0.5f, -0.5f, -0.5f}));
  std::vector<float> state(8);
  batch.state(state);
  EXPECT_EQ(state, (std::vector<float>{0, 0, 0.5f, 0.5f, 1, 1, 0, 0}));
  EXPECT_THROW(batch.step(std::vector<int>{0, 4}, buffers.output()), core::Error);
}

}  // namespace
}  // namespace coral::envs
