// simple_speaker_listener_v4's own checks beside the replays of MPE2's episodes
// (scenarios_test.cc): its options, agents and action spaces, an observation and a reward
// computed by hand, its memory, and its own recorded episodes replayed number for number.

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "core/error.h"
#include "core/json.h"
#include "envs/mpe/env.h"
#include "envs/mpe/registry.h"
#include "envs/mpe/simple_speaker_listener.h"
#include "envs/mpe/testing/scenario_checks.h"

namespace coral::envs::mpe {
namespace {

std::string error_of(const core::Json& options) {
  return option_error("simple_speaker_listener_v4", options);
}

TEST(SimpleSpeakerListener, OptionsAreMpe2sAndErrorsNameTheOption) {
  const auto s = make_scenario("simple_speaker_listener", core::Json::object());
  EXPECT_EQ(s->name(), "simple_speaker_listener_v4");
  EXPECT_EQ(s->max_cycles(), 25);
  EXPECT_FALSE(s->continuous_actions());
  const auto t =
      make_scenario("simple_speaker_listener_v4", core::Json{{"max_cycles", 9},
                                                             {"continuous_actions", true},
                                                             {"dynamic_rescaling", true},
                                                             {"benchmark_data", true}});
  EXPECT_EQ(t->max_cycles(), 9);
  EXPECT_TRUE(t->continuous_actions());
  const std::string local = error_of({{"local_ratio", 0.5}});
  EXPECT_NE(local.find("local_ratio"), std::string::npos) << local;
  EXPECT_NE(error_of({{"max_cycles", 0}}).find("max_cycles"), std::string::npos);
  EXPECT_NE(error_of({{"continuous_actions", 1}}).find("continuous_actions"), std::string::npos);
  EXPECT_THROW(simple_speaker_listener({0, false}), core::Error);
}

TEST(SimpleSpeakerListener, AgentsActionsAndObservationSizesAreMpe2s) {
  const auto s = simple_speaker_listener();
  ASSERT_EQ(s->agents(), 2);
  EXPECT_EQ(s->agent_name(0), "speaker_0");
  EXPECT_EQ(s->agent_name(1), "listener_0");
  EXPECT_EQ(s->observation_size(0), 3);
  EXPECT_EQ(s->observation_size(1), 11);
  EXPECT_EQ(s->observation_offset(1), 3);
  EXPECT_EQ(s->observation_total(), 14);  // MPE2's state shape
  EXPECT_THROW(s->observation_size(), core::Error);
  const auto& w = s->world();
  ASSERT_EQ(w.entities.size(), 5u);
  EXPECT_EQ(w.dim_c, 3);
  EXPECT_FALSE(w.entities[0].movable);
  EXPECT_FALSE(w.entities[0].silent);
  EXPECT_TRUE(w.entities[1].movable);
  EXPECT_TRUE(w.entities[1].silent);
  for (int m = 0; m < 2; ++m) EXPECT_EQ(w.entities[m].size, 0.075);
  for (int m = 2; m < 5; ++m) EXPECT_EQ(w.entities[m].size, 0.04);
  for (const auto& entity : w.entities) EXPECT_FALSE(entity.collide);
  const Worlds worlds(w, 1);
  EXPECT_EQ(worlds.discrete_actions(0), 3);  // a word
  EXPECT_EQ(worlds.discrete_actions(1), 5);  // a movement
  EXPECT_EQ(worlds.action_width(0), 3);
  EXPECT_EQ(worlds.action_width(1), 5);
}

TEST(SimpleSpeakerListener, MemoryIsTheGoalAndTheResetDrawsEveryLandmark) {
  const auto s = simple_speaker_listener();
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
    for (int m = 0; m < 5; ++m) {
      EXPECT_GE(worlds.position(0, m).x, -1.0);
      EXPECT_LT(worlds.position(0, m).y, 1.0);
    }
  }
  for (const int n : goals) EXPECT_GT(n, 10);
}

// Speaker at the origin, listener at (0.75, 2), landmarks (1, 0), (0, 1), (−1, 0), the goal
// landmark 1. The speaker says word 2, the listener moves +x: positions integrate the old (zero)
// velocity, so the reward is −(0.75² + 1²) = −1.5625 for both; the listener's velocity becomes
// 5 · 0.1 = 0.5 and it hears (0, 0, 1).
TEST(SimpleSpeakerListener, ObservationsAndRewardComputedByHand) {
  Env env(simple_speaker_listener());
  const std::vector<Vec2> pos = {{0.0, 0.0}, {0.75, 2.0}}, vel = {{0, 0}, {0, 0}},
                          landmarks = {{1.0, 0.0}, {0.0, 1.0}, {-1.0, 0.0}};
  const std::vector<int> goal = {1};
  StartState start;
  start.agent_pos = pos;
  start.agent_vel = vel;
  start.other_pos = landmarks;
  start.ints = goal;
  env.set_state(start);
  std::vector<float> speaker(3), listener(11);
  env.observe(1, listener);
  EXPECT_EQ(listener[8] + listener[9] + listener[10], 0.0f);  // nothing said yet
  env.step(std::vector<int>{2, 2});
  EXPECT_EQ(env.rewards()[0], -1.5625);
  EXPECT_EQ(env.rewards()[1], -1.5625);
  env.observe(0, speaker);
  EXPECT_EQ(speaker, (std::vector<float>{0.15f, 0.65f, 0.15f}));
  env.observe(1, listener);
  const std::vector<float> want = {0.5f, 0, 0.25f, -2, -0.75f, -1, -1.75f, -2, 0, 0, 1};
  EXPECT_EQ(listener, want);
  EXPECT_EQ(env.position(0).x, 0.0);  // the speaker never moves
  // Goal 2 shows the third colour; a goal that is no landmark is refused.
  const std::vector<int> goal2 = {2}, goal3 = {3};
  start.ints = goal2;
  env.set_state(start);
  env.observe(0, speaker);
  EXPECT_EQ(speaker, (std::vector<float>{0.15f, 0.15f, 0.65f}));
  start.ints = goal3;
  EXPECT_THROW(env.set_state(start), core::Error);
}

// The continuous speaker's word is its clipped numbers, as they are (float32).
TEST(SimpleSpeakerListener, AContinuousWordIsHeardAsItsNumbers) {
  Env env(simple_speaker_listener({25, true}));
  const std::vector<Vec2> pos = {{0.0, 0.0}, {0.5, 0.5}}, vel = {{0, 0}, {0, 0}},
                          landmarks = {{1.0, 0.0}, {0.0, 1.0}, {-1.0, 0.0}};
  env.set_state(pos, vel, landmarks);
  env.step_continuous(std::vector<float>{0.3f, 1.7f, -0.2f, 0, 0, 1, 0, 0});
  std::vector<float> listener(11);
  env.observe(1, listener);
  EXPECT_EQ(listener[8], 0.3f);
  EXPECT_EQ(listener[9], 1.0f);
  EXPECT_EQ(listener[10], 0.0f);
  EXPECT_EQ(env.world().comm(0, 0)[0], static_cast<double>(0.3f));
  EXPECT_EQ(env.velocity(1).x, 0.5);
  EXPECT_EQ(env.rewards()[0], -(0.25 + 0.25));  // goal 0 (the memory's zero) at (1, 0)
}

}  // namespace
}  // namespace coral::envs::mpe
