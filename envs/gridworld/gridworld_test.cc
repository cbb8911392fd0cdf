#include "envs/gridworld/gridworld.h"

#include <array>

#include <gtest/gtest.h>

#include "rl/conformance.h"

namespace coral::envs {
namespace {

TEST(GridWorld, PassesConformance) {
  rl::check_env_conformance([] { return GridWorld(); }, 5);
  GridWorldConfig small;
  small.max_steps = 20;
  small.random_start = true;
  EXPECT_TRUE(rl::check_env_conformance([&] { return GridWorld(small); }, 50))
      << "a 20-step cap must truncate some random episodes";
}

TEST(GridWorld, ThesisLayout) {
  GridWorld world;
  EXPECT_EQ(world.num_states(), 900);
  EXPECT_EQ(world.cell_of(world.reset(1)), (Cell{5, 5}));
  EXPECT_TRUE(world.is_terminal(world.state_of({25, 25})));
  EXPECT_TRUE(world.is_terminal(world.state_of({15, 15})));
  EXPECT_EQ(world.reward_on_entering(world.state_of({25, 25})), 1.0);
  EXPECT_EQ(world.reward_on_entering(world.state_of({15, 15})), -1.0);
  EXPECT_EQ(world.reward_on_entering(world.state_of({5, 6})), 0.0);
}

TEST(GridWorld, MovesFollowTheThesisActionOrder) {
  GridWorld world;
  const int s = world.state_of({5, 5});
  EXPECT_EQ(world.cell_of(world.neighbour(s, 0)), (Cell{6, 5}));
  EXPECT_EQ(world.cell_of(world.neighbour(s, 1)), (Cell{5, 6}));
  EXPECT_EQ(world.cell_of(world.neighbour(s, 2)), (Cell{4, 5}));
  EXPECT_EQ(world.cell_of(world.neighbour(s, 3)), (Cell{5, 4}));
  const int corner = world.state_of({1, 1});
  EXPECT_EQ(world.neighbour(corner, 2), corner) << "a move off the grid leaves the agent in place";
  EXPECT_EQ(world.neighbour(corner, 3), corner);
}

TEST(GridWorld, SlipFrequencies) {
  GridWorld world;
  world.reset(3);
  const int s = world.state_of({10, 10});
  std::array<int, 4> counts{};
  const int n = 200000;
  for (int t = 0; t < n; ++t) {
    world.reset_to(s);
    const int next = world.step(1).observation;  // action +j
    for (int d = 0; d < 4; ++d) counts[d] += next == world.neighbour(s, d);
  }
  EXPECT_NEAR(counts[1] / double(n), 0.8, 0.005);  // intended
  EXPECT_NEAR(counts[2] / double(n), 0.1, 0.005);  // (a+1) mod 4
  EXPECT_NEAR(counts[0] / double(n), 0.1, 0.005);  // (a+3) mod 4
  EXPECT_EQ(counts[3], 0);                         // never backwards
}

TEST(GridWorld, DeterministicWithoutSlip) {
  GridWorldConfig c;
  c.slip = 0;
  GridWorld world(c);
  world.reset(1);
  world.reset_to(world.state_of({24, 25}));
  const auto step = world.step(0);
  EXPECT_EQ(world.cell_of(step.observation), (Cell{25, 25}));
  EXPECT_TRUE(step.terminated);
  EXPECT_FALSE(step.truncated);
  EXPECT_EQ(step.reward, 1.0);
}

TEST(GridWorld, ModelProbabilitiesSumToOne) {
  GridWorld world;
  GridWorldModel model(world);
  for (int s = 0; s < model.num_states(); ++s) {
    for (int a = 0; a < 4; ++a) {
      const auto outcomes = model.transitions(s, a);
      if (model.is_terminal(s)) {
        EXPECT_TRUE(outcomes.empty());
        continue;
      }
      double total = 0;
      for (const auto& t : outcomes) total += t.probability;
      ASSERT_NEAR(total, 1.0, 1e-12);
      ASSERT_EQ(outcomes[0].next_state, world.neighbour(s, a));
    }
  }
}

TEST(GridWorld, RandomStartsCoverNonTerminalCellsOnly) {
  GridWorldConfig c;
  c.random_start = true;
  GridWorld world(c);
  world.reset(5);
  std::vector<int> seen(world.num_states());
  for (int e = 0; e < 20000; ++e) {
    const int s = world.reset();
    ASSERT_FALSE(world.is_terminal(s));
    seen[s] = 1;
  }
  int covered = 0;
  for (int v : seen) covered += v;
  EXPECT_EQ(covered, 898);
}

TEST(GridWorld, ConfigErrorsNameTheField) {
  GridWorldConfig c;
  c.goal = {31, 5};
  EXPECT_THROW(
      {
        try {
          GridWorld world(c);
        } catch (const core::Error& e) {
          EXPECT_NE(std::string(e.what()).find("goal"), std::string::npos);
          throw;
        }
      },
      core::Error);
  GridWorldConfig d;
  d.slip = 1.5;
  EXPECT_THROW(GridWorld{d}, core::Error);
}

TEST(GridWorld, ConfigJsonRoundTripAndScaling) {
  GridWorldConfig c;
  c.slip = 0.3;
  const auto back = GridWorldConfig::from_json(c.to_json());
  EXPECT_EQ(back.to_json(), c.to_json());
  const auto big = GridWorldConfig{}.scaled(10);
  EXPECT_EQ(big.rows, 300);
  EXPECT_EQ(big.goal, (Cell{250, 250}));
  EXPECT_EQ(big.obstacle, (Cell{150, 150}));
  EXPECT_EQ(big.start, (Cell{50, 50}));
  EXPECT_EQ(big.max_steps, 30000);
}

}  // namespace
}  // namespace coral::envs
