// simple_crypto_v3's own checks beside the replays of MPE2's episodes (scenarios_test.cc): its
// options, agents and action spaces, observations and rewards computed by hand (a state of all
// zeros skipped, zero rewards +0.0), its memory, and its own recorded episodes replayed number
// for number.

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/json.h"
#include "envs/mpe/env.h"
#include "envs/mpe/registry.h"
#include "envs/mpe/simple_crypto.h"
#include "envs/mpe/testing/scenario_checks.h"

namespace coral::envs::mpe {
namespace {

std::string error_of(const core::Json& options) {
  return option_error("simple_crypto_v3", options);
}

TEST(SimpleCrypto, OptionsAreMpe2sAndErrorsNameTheOption) {
  const auto s = make_scenario("simple_crypto", core::Json::object());
  EXPECT_EQ(s->name(), "simple_crypto_v3");
  EXPECT_EQ(s->max_cycles(), 25);
  EXPECT_FALSE(s->continuous_actions());
  const auto t = make_scenario("simple_crypto_v3", core::Json{{"max_cycles", 3},
                                                              {"continuous_actions", true},
                                                              {"dynamic_rescaling", false},
                                                              {"benchmark_data", true}});
  EXPECT_EQ(t->max_cycles(), 3);
  EXPECT_TRUE(t->continuous_actions());
  const std::string dim = error_of({{"dim_c", 4}});
  EXPECT_NE(dim.find("dim_c"), std::string::npos) << dim;
  EXPECT_NE(error_of({{"max_cycles", -2}}).find("max_cycles"), std::string::npos);
  EXPECT_NE(error_of({{"benchmark_data", "yes"}}).find("benchmark_data"), std::string::npos);
  EXPECT_THROW(simple_crypto({0, false}), core::Error);
}

TEST(SimpleCrypto, AgentsActionsAndObservationSizesAreMpe2s) {
  const auto s = simple_crypto();
  ASSERT_EQ(s->agents(), 3);
  EXPECT_EQ(s->agent_name(0), "eve_0");
  EXPECT_EQ(s->agent_name(1), "bob_0");
  EXPECT_EQ(s->agent_name(2), "alice_0");
  EXPECT_EQ(s->observation_size(0), 4);
  EXPECT_EQ(s->observation_size(1), 8);
  EXPECT_EQ(s->observation_size(2), 8);
  EXPECT_EQ(s->observation_total(), 20);  // MPE2's state shape
  const auto& w = s->world();
  ASSERT_EQ(w.entities.size(), 5u);
  EXPECT_EQ(w.dim_c, 4);
  for (const auto& entity : w.entities) {
    EXPECT_FALSE(entity.movable);
    EXPECT_FALSE(entity.collide);
    EXPECT_EQ(entity.size, 0.05);
  }
  const Worlds worlds(w, 1);
  for (int i = 0; i < 3; ++i) {
    EXPECT_FALSE(w.entities[i].silent);
    EXPECT_EQ(worlds.discrete_actions(i), 4);
    EXPECT_EQ(worlds.action_width(i), 4);
  }
}

TEST(SimpleCrypto, MemoryIsTheGoalAndTheKeyDrawnIndependently) {
  const auto s = simple_crypto();
  const auto fields = s->memory();
  ASSERT_EQ(fields.size(), 2u);
  EXPECT_EQ(fields[0].name, "goal");
  EXPECT_EQ(fields[1].name, "key");
  EXPECT_TRUE(fields[0].integer && fields[1].integer);
  EXPECT_EQ(fields[0].offset, 0);
  EXPECT_EQ(fields[1].offset, 1);
  EXPECT_EQ(fields[0].count + fields[1].count, 2);
  int pairs[2][2] = {};
  Worlds worlds(s->world(), 1);
  for (std::uint64_t seed = 0; seed < 100; ++seed) {
    core::Rng rng(seed);
    worlds.clear(0);
    s->reset(worlds, 0, rng);
    const int g = worlds.ints(0)[0], k = worlds.ints(0)[1];
    ASSERT_TRUE(g >= 0 && g < 2 && k >= 0 && k < 2) << g << " " << k;
    ++pairs[g][k];
  }
  for (const auto& row : pairs)
    for (const int n : row) EXPECT_GT(n, 10);
}

StartState start_with(const std::vector<int>& memory) {
  static const std::vector<Vec2> pos = {{0.1, 0.2}, {-0.3, 0.4}, {0.5, -0.6}},
                                 vel = {{0, 0}, {0, 0}, {0, 0}},
                                 landmarks = {{0.7, 0.8}, {-0.9, 0.0}};
  StartState start;
  start.agent_pos = pos;
  start.agent_vel = vel;
  start.other_pos = landmarks;
  start.ints = memory;
  return start;
}

// Goal landmark 1 (colour e_1), key landmark 0 (e_0). Alice says word 1, bob word 1 (right: s =
// 0), eve word 0 (s = 1 + 1 = 2): eve −2, bob and alice 2 + (0 − 0) = 2. Then eve word 1 too:
// eve 0 − 0 = +0.0, the good agents 0 + 0 = +0.0; bob word 3: −2.
TEST(SimpleCrypto, ObservationsAndRewardsComputedByHand) {
  Env env(simple_crypto());
  const std::vector<int> memory = {1, 0};
  env.set_state(start_with(memory));
  std::vector<float> obs(20);
  env.observe_all(obs);
  EXPECT_EQ(obs, (std::vector<float>{0, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 1, 0, 0, 0}));
  env.step(std::vector<int>{0, 1, 1});
  EXPECT_EQ(env.rewards(), (std::vector<double>{-2.0, 2.0, 2.0}));
  env.observe_all(obs);
  EXPECT_EQ(obs, (std::vector<float>{0, 1, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 1, 0, 0, 0}));
  env.step(std::vector<int>{1, 1, 0});
  for (const double r : env.rewards()) {
    EXPECT_EQ(r, 0.0);
    EXPECT_FALSE(std::signbit(r));
  }
  env.step(std::vector<int>{1, 3, 0});
  EXPECT_EQ(env.rewards(), (std::vector<double>{0.0, -2.0, -2.0}));
  for (int i = 0; i < 3; ++i) EXPECT_EQ(env.position(i).x, start_with(memory).agent_pos[i].x);
  const std::vector<int> bad_key = {0, 2}, bad_goal = {-1, 0};
  EXPECT_THROW(env.set_state(start_with(bad_key)), core::Error);
  EXPECT_THROW(env.set_state(start_with(bad_goal)), core::Error);
}

// Continuous: the states are the clipped float32 numbers; a state of all zeros is left out of
// every reward (MPE2's `(c == 0).all()` skip), so eve's silence gives her +0.0 and takes her term
// out of the good agents'.
TEST(SimpleCrypto, AContinuousStateOfZerosIsSkipped) {
  Env env(simple_crypto({25, true}));
  const std::vector<int> memory = {0, 1};
  env.set_state(start_with(memory));
  // eve all clipped to zero, bob (0.5, 0.5, 0, 0), alice anything.
  env.step_continuous(std::vector<float>{-0.25f, 0, -1, 0, 0.5f, 0.5f, 0, -0.1f, 0.3f, 1.2f, 0, 0});
  // bob: (0.5 − 1)² + 0.5² = 0.5.
  EXPECT_EQ(env.rewards(), (std::vector<double>{0.0, -0.5, -0.5}));
  EXPECT_FALSE(std::signbit(env.rewards()[0]));
  std::vector<float> obs(20);
  env.observe_all(obs);
  EXPECT_EQ(obs[0], 0.3f);
  EXPECT_EQ(obs[1], 1.0f);
  EXPECT_EQ(env.world().comm(0, 2)[0], static_cast<double>(0.3f));
  // eve speaks (0.3f, 0, 0, 0), bob is silent: eve −(0.3f − 1)², the good agents +(0.3f − 1)².
  env.step_continuous(std::vector<float>{0.3f, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0});
  const double d = static_cast<double>(0.3f) - 1.0, s = d * d;
  EXPECT_EQ(env.rewards(), (std::vector<double>{-s, s, s}));
  // Nobody speaks: every reward is +0.0.
  env.step_continuous(std::vector<float>(12, 0.0f));
  for (const double r : env.rewards()) {
    EXPECT_EQ(r, 0.0);
    EXPECT_FALSE(std::signbit(r));
  }
}

// Four squares are added left to right as numpy does: ((a + b) + c) + d differs here from
// a + ((b + c) + d) and from (a + b) + (c + d) in the last bit (numbers found with numpy).
TEST(SimpleCrypto, TheFourSquaresAreSummedLeftToRight) {
  Env env(simple_crypto({25, true}));
  const std::vector<int> memory = {0, 0};
  env.set_state(start_with(memory));
  const float c[4] = {0.1f, 0.4f, 0.1f, 0.1f};
  env.step_continuous(std::vector<float>{c[0], c[1], c[2], c[3], 0, 0, 0, 0, 0, 0, 0, 0});
  double sq[4];
  for (int k = 0; k < 4; ++k) {
    const double d = static_cast<double>(c[k]) - (k == 0 ? 1.0 : 0.0);
    sq[k] = d * d;
  }
  const double left = ((sq[0] + sq[1]) + sq[2]) + sq[3];
  EXPECT_EQ(env.rewards()[0], 0.0 - left);
  EXPECT_NE(left, sq[0] + ((sq[1] + sq[2]) + sq[3]));  // the order matters for these numbers
  EXPECT_NE(left, (sq[0] + sq[1]) + (sq[2] + sq[3]));
  EXPECT_EQ(env.rewards()[1], left);  // bob silent: the good agents get 0 + s(eve)
}

}  // namespace
}  // namespace coral::envs::mpe
