// The colours of the finished scenarios (Scenario::colour, for drawing): MPE2's reset_world
// colours, the goal-dependent ones included, as float64 computes them.
#include <gtest/gtest.h>

#include <vector>

#include "envs/mpe/env.h"
#include "envs/mpe/registry.h"
#include "envs/mpe/simple_adversary.h"
#include "envs/mpe/simple_push.h"
#include "envs/mpe/simple_tag.h"
#include "envs/mpe/simple_world_comm.h"

namespace coral::envs::mpe {
namespace {

void expect_colour(const Colour& got, double r, double g, double b, const char* what) {
  EXPECT_EQ(got.r, r) << what;
  EXPECT_EQ(got.g, g) << what;
  EXPECT_EQ(got.b, b) << what;
}

/// An env of `scenario` started with every entity at the origin and the memory `ints`.
Env started(std::shared_ptr<const Scenario> scenario, const std::vector<int>& ints) {
  Env env(std::move(scenario));
  const auto& spec = env.scenario().world();
  const std::vector<Vec2> agents(static_cast<std::size_t>(spec.agents)),
      others(spec.entities.size() - static_cast<std::size_t>(spec.agents));
  StartState start;
  start.agent_pos = agents, start.agent_vel = agents, start.other_pos = others;
  start.ints = ints;
  env.set_state(start);
  return env;
}

TEST(ScenarioColours, SimplePushColoursTheGoodAgentByItsGoal) {
  for (int goal = 0; goal < 2; ++goal) {
    const Env env = started(simple_push(), {goal});
    const Scenario& s = env.scenario();
    expect_colour(s.colour(env.world(), 0, 0), 0.75, 0.25, 0.25, "adversary");
    expect_colour(s.colour(env.world(), 0, 1), 0.25, goal == 0 ? 0.75 : 0.25,
                  goal == 1 ? 0.75 : 0.25, "good agent");
    expect_colour(s.colour(env.world(), 0, 2), 0.1, 0.1 + 0.8, 0.1, "landmark 0");
    expect_colour(s.colour(env.world(), 0, 3), 0.1, 0.1, 0.1 + 0.8, "landmark 1");
  }
}

TEST(ScenarioColours, SimpleAdversaryShowsTheGoalGreen) {
  AdversaryConfig config;
  config.good = 3;
  const Env env = started(simple_adversary(config), {2});
  const Scenario& s = env.scenario();
  expect_colour(s.colour(env.world(), 0, 0), 0.85, 0.35, 0.35, "adversary");
  for (int i = 1; i < 4; ++i) expect_colour(s.colour(env.world(), 0, i), 0.35, 0.35, 0.85, "good");
  expect_colour(s.colour(env.world(), 0, 4), 0.15, 0.15, 0.15, "landmark 0");
  expect_colour(s.colour(env.world(), 0, 5), 0.15, 0.15, 0.15, "landmark 1");
  expect_colour(s.colour(env.world(), 0, 6), 0.15, 0.65, 0.15, "the goal, landmark 2");
}

TEST(ScenarioColours, SimpleTagPredatorsRedPreyGreen) {
  const Env env = started(simple_tag(), {});  // 3 predators, 1 prey, 2 obstacles
  const Scenario& s = env.scenario();
  for (int i = 0; i < 3; ++i) expect_colour(s.colour(env.world(), 0, i), 0.85, 0.35, 0.35, "pred");
  expect_colour(s.colour(env.world(), 0, 3), 0.35, 0.85, 0.35, "prey");
  for (int m = 4; m < 6; ++m) expect_colour(s.colour(env.world(), 0, m), 0.25, 0.25, 0.25, "obst");
}

TEST(ScenarioColours, SimpleWorldCommDarkensTheLeader) {
  // 4 predators (the leader first), 2 prey; 1 obstacle, 2 food, 2 forests.
  const Env env = started(simple_world_comm(), {});
  const Scenario& s = env.scenario();
  expect_colour(s.colour(env.world(), 0, 0), 0.95 - 0.3, 0.45 - 0.3, 0.45 - 0.3, "leader");
  for (int i = 1; i < 4; ++i) expect_colour(s.colour(env.world(), 0, i), 0.95, 0.45, 0.45, "pred");
  for (int i = 4; i < 6; ++i) expect_colour(s.colour(env.world(), 0, i), 0.45, 0.95, 0.45, "prey");
  expect_colour(s.colour(env.world(), 0, 6), 0.25, 0.25, 0.25, "obstacle");
  for (int m = 7; m < 9; ++m) expect_colour(s.colour(env.world(), 0, m), 0.15, 0.15, 0.65, "food");
  for (int m = 9; m < 11; ++m) expect_colour(s.colour(env.world(), 0, m), 0.6, 0.9, 0.6, "forest");
  // Without predators agent 0 is a leader with a prey's green, darkened.
  WorldCommConfig config;
  config.adversaries = 0;
  const Env lone = started(simple_world_comm(config), {});
  expect_colour(lone.scenario().colour(lone.world(), 0, 0), 0.45 - 0.3, 0.95 - 0.3, 0.45 - 0.3,
                "prey-bodied leader");
  expect_colour(lone.scenario().colour(lone.world(), 0, 1), 0.45, 0.95, 0.45, "prey");
}

}  // namespace
}  // namespace coral::envs::mpe
