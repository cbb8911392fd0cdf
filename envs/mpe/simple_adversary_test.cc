// simple_adversary_v3's own checks beside the replays of MPE2's episodes (scenarios_test.cc): its
// options, agents and sizes (with partial observability and padding), rewards and observations
// computed by hand, its memory.

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "core/error.h"
#include "core/json.h"
#include "envs/mpe/env.h"
#include "envs/mpe/registry.h"
#include "envs/mpe/simple_adversary.h"
#include "envs/mpe/testing/scenario_checks.h"

namespace coral::envs::mpe {
namespace {

std::string error_of(const core::Json& options) {
  return option_error("simple_adversary_v3", options);
}

TEST(SimpleAdversary, OptionsAreMpe2sAndErrorsNameTheOption) {
  const auto s = make_scenario("simple_adversary", core::Json::object());
  EXPECT_EQ(s->name(), "simple_adversary_v3");
  EXPECT_EQ(s->agents(), 3);
  EXPECT_EQ(s->max_cycles(), 25);
  EXPECT_FALSE(s->continuous_actions());
  const auto t = make_scenario("simple_adversary_v3", core::Json{{"N", 4},
                                                                 {"max_cycles", 9},
                                                                 {"continuous_actions", true},
                                                                 {"dynamic_rescaling", true},
                                                                 {"benchmark_data", true},
                                                                 {"num_agent_neighbors", nullptr},
                                                                 {"num_landmark_neighbors", 2}});
  EXPECT_EQ(t->agents(), 5);
  EXPECT_EQ(t->max_cycles(), 9);
  EXPECT_TRUE(t->continuous_actions());
  EXPECT_EQ(t->observation_size(1), 2 + 2 * 2 + 2 * 4);
  EXPECT_NE(error_of({{"N", 0}}).find("option N"), std::string::npos) << error_of({{"N", 0}});
  EXPECT_NE(error_of({{"num_agent_neighbors", 0}}).find("num_agent_neighbors"), std::string::npos);
  EXPECT_NE(error_of({{"num_landmark_neighbors", 1.5}}).find("num_landmark_neighbors"),
            std::string::npos);
  EXPECT_NE(error_of({{"local_ratio", 0.5}}).find("has no option local_ratio"), std::string::npos);
  EXPECT_THROW(simple_adversary({.good = 0}), core::Error);
}

TEST(SimpleAdversary, AgentsAndObservationSizesAreMpe2s) {
  const auto s = simple_adversary();
  EXPECT_EQ(s->agent_name(0), "adversary_0");
  EXPECT_EQ(s->agent_name(1), "agent_0");
  EXPECT_EQ(s->agent_name(2), "agent_1");
  EXPECT_EQ(s->observation_size(0), 8);
  EXPECT_EQ(s->observation_size(1), 10);
  EXPECT_EQ(s->observation_size(2), 10);
  EXPECT_EQ(s->observation_total(), 28);  // MPE2's state shape
  const auto& w = s->world();
  ASSERT_EQ(w.entities.size(), 5u);
  EXPECT_EQ(w.dim_c, 2);
  for (int m = 0; m < 3; ++m) {
    EXPECT_TRUE(w.entities[m].movable && w.entities[m].silent);
    EXPECT_FALSE(w.entities[m].collide);
    EXPECT_EQ(w.entities[m].size, 0.15);
    EXPECT_EQ(w.entities[m].accel, 5.0);
  }
  for (int m = 3; m < 5; ++m) {
    EXPECT_FALSE(w.entities[m].movable || w.entities[m].collide);
    EXPECT_EQ(w.entities[m].size, 0.08);
  }
  // Partial observability: the slots asked for, even beyond what there is (zero padding).
  const auto po = simple_adversary({.good = 3, .agent_neighbors = 2, .landmark_neighbors = 2});
  EXPECT_EQ(po->observation_size(0), 8);
  EXPECT_EQ(po->observation_size(3), 10);
  const auto padded = simple_adversary({.good = 2, .agent_neighbors = 3, .landmark_neighbors = 5});
  EXPECT_EQ(padded->observation_size(0), 16);
  EXPECT_EQ(padded->observation_size(1), 18);
}

TEST(SimpleAdversary, MemoryIsTheGoalAndTheResetDrawsEveryLandmark) {
  const auto s = simple_adversary({.good = 3});
  const auto fields = s->memory();
  ASSERT_EQ(fields.size(), 1u);
  EXPECT_EQ(fields[0].name, "goal");
  EXPECT_TRUE(fields[0].integer);
  EXPECT_EQ(fields[0].offset, 0);
  EXPECT_EQ(fields[0].count, 1);
  int goals[3] = {0, 0, 0};
  Worlds worlds(s->world(), 1);
  for (std::uint64_t seed = 0; seed < 90; ++seed) {
    core::Rng rng(seed);
    worlds.clear(0);
    s->reset(worlds, 0, rng);
    const int g = worlds.ints(0)[0];
    ASSERT_TRUE(g >= 0 && g < 3) << g;
    ++goals[g];
  }
  for (const int count : goals) EXPECT_GT(count, 10);
}

// The state of the hand checks: adversary at the origin, good agents at (0.75, 2) and (3.75, 5),
// landmarks (−1, 0) and the goal (0.75, 1). Distances to the goal, all exact: adversary 1.25,
// agent_0 1, agent_1 |(3, 4)| = 5. Nothing collides, so a step without actions moves no one.
StartState hand_state() {
  static const std::vector<Vec2> pos = {{0.0, 0.0}, {0.75, 2.0}, {3.75, 5.0}};
  static const std::vector<Vec2> vel = {{0, 0}, {0, 0}, {0, 0}};
  static const std::vector<Vec2> landmarks = {{-1.0, 0.0}, {0.75, 1.0}};
  static const std::vector<int> goal = {1};
  StartState s;
  s.agent_pos = pos;
  s.agent_vel = vel;
  s.other_pos = landmarks;
  s.ints = goal;
  return s;
}

// Adversary −1.25; the good agents −min(1, 5) + 1.25 = 0.25, both.
TEST(SimpleAdversary, RewardsComputedByHand) {
  Env env(simple_adversary());
  env.set_state(hand_state());
  env.step(std::vector<int>{0, 0, 0});
  EXPECT_EQ(env.rewards()[0], -1.25);
  EXPECT_EQ(env.rewards()[1], 0.25);
  EXPECT_EQ(env.rewards()[2], 0.25);
  EXPECT_EQ(env.position(2).x, 3.75);
}

TEST(SimpleAdversary, FullObservationsComputedByHand) {
  Env env(simple_adversary());
  env.set_state(hand_state());
  EXPECT_EQ(observation(env, 0), (std::vector<float>{-1, 0, 0.75f, 1, 0.75f, 2, 3.75f, 5}));
  EXPECT_EQ(observation(env, 1), (std::vector<float>{0, -1, -1.75f, -2, 0, -1, -0.75f, -2, 3, 3}));
  EXPECT_EQ(observation(env, 2),
            (std::vector<float>{-3, -4, -4.75f, -5, -3, -4, -3.75f, -5, -3, -3}));
}

// One landmark, three agent slots of two others: the nearest first, then a zero pair. agent_1
// is nearer agent_0 (|(3, 3)|) than the adversary (6.25), so it sees agent_0 first; the
// adversary's nearest landmark is landmark 0 (1 against 1.25), not the goal.
TEST(SimpleAdversary, PartialObservationsAreNearestFirstAndPadded) {
  Env env(simple_adversary({.good = 2, .agent_neighbors = 3, .landmark_neighbors = 1}));
  env.set_state(hand_state());
  EXPECT_EQ(observation(env, 0), (std::vector<float>{-1, 0, 0.75f, 2, 3.75f, 5, 0, 0}));
  EXPECT_EQ(observation(env, 1), (std::vector<float>{0, -1, 0, -1, -0.75f, -2, 3, 3, 0, 0}));
  EXPECT_EQ(observation(env, 2), (std::vector<float>{-3, -4, -3, -4, -3, -3, -3.75f, -5, 0, 0}));
}

TEST(SimpleAdversary, AGoalThatIsNoLandmarkIsRefused) {
  Env env(simple_adversary());
  StartState s = hand_state();
  const std::vector<int> goal = {2};
  s.ints = goal;
  EXPECT_THROW(env.set_state(s), core::Error);
}

}  // namespace
}  // namespace coral::envs::mpe
