// MPE simple_spread_v3 against the two episodes recorded from MPE2 (data/mpe/): from the recorded
// initial state and actions, every observation (float32), reward, collision count, truncation
// and the state after every step must be the same number, bit for bit.

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <string>

#include "core/error.h"

#include "core/json.h"
#include "core/rng.h"
#include "envs/mpe/reference.h"
#include "envs/mpe/simple_spread.h"
#include "envs/mpe/spread_env.h"
#include "envs/mpe/testing/compare_json.h"
#include "envs/mpe/world.h"
#include "rl/parallel_conformance.h"

namespace coral::envs::mpe {
namespace {

std::vector<Vec2> points(const core::Json& rows) {
  std::vector<Vec2> out;
  for (const auto& r : rows) out.push_back({r[0].get<double>(), r[1].get<double>()});
  return out;
}

template <class Get>
void expect_state(int n, Get got, const core::Json& want, const std::string& what) {
  ASSERT_EQ(static_cast<std::size_t>(n), want.size()) << what;
  for (int i = 0; i < n; ++i) {
    const Vec2 v = got(i);
    const auto& w = want[static_cast<std::size_t>(i)];
    EXPECT_EQ(v.x, w[0].get<double>()) << what << " " << i << ".x";
    EXPECT_EQ(v.y, w[1].get<double>()) << what << " " << i << ".y";
  }
}

void expect_observations(const Env& env, const core::Json& want, const std::string& what) {
  std::vector<float> obs(static_cast<std::size_t>(env.observation_size()));
  for (int i = 0; i < env.num_agents(); ++i) {
    env.observe(i, obs);
    const auto& row = want[static_cast<std::size_t>(i)];
    ASSERT_EQ(row.size(), obs.size()) << what;
    for (std::size_t k = 0; k < obs.size(); ++k)
      EXPECT_EQ(obs[k], static_cast<float>(row[k].get<double>()))
          << what << " agent " << i << " [" << k << "]";
  }
}

void replay(const std::string& file) {
  const core::Json ref = core::read_json_file(std::string(CORAL_DATA_DIR) + "/mpe/" + file);
  const auto& params = ref["params"];
  SpreadConfig config;
  config.agents = params["N"].get<int>();
  config.local_ratio = params["local_ratio"].get<double>();
  config.max_cycles = params["max_cycles"].get<int>();
  config.continuous_actions = params["continuous_actions"].get<bool>();
  Env env(simple_spread(config));
  const auto& init = ref["initial_state"];
  env.set_state(points(init["agent_pos"]), points(init["agent_vel"]), points(init["landmark_pos"]));
  expect_observations(env, ref["reset_obs"], "reset");
  ASSERT_EQ(ref["steps"].size(), 25u);
  for (const auto& step : ref["steps"]) {
    const std::string what = file + " step " + std::to_string(step["t"].get<int>());
    if (config.continuous_actions) {
      std::vector<float> actions;
      for (const auto& a : step["actions"])
        for (const auto& v : a) actions.push_back(static_cast<float>(v.get<double>()));
      env.step_continuous(actions);
    } else {
      std::vector<int> actions;
      for (const auto& a : step["actions"]) actions.push_back(a.get<int>());
      env.step(actions);
    }
    const int n = env.num_agents();
    expect_state(
        n, [&](int i) { return env.action_force(i); }, step["u"], what + " u");
    expect_observations(env, step["obs"], what);
    for (int i = 0; i < env.num_agents(); ++i) {
      const auto k = static_cast<std::size_t>(i);
      EXPECT_EQ(env.rewards()[k], step["rewards"][k].get<double>()) << what << " reward " << i;
      EXPECT_EQ(env.collisions(i), step["collisions"][k].get<int>()) << what << " collisions " << i;
      EXPECT_EQ(env.truncated(), step["truncations"][k].get<bool>()) << what << " truncation " << i;
      EXPECT_FALSE(step["terminations"][k].get<bool>());
    }
    expect_state(
        n, [&](int i) { return env.position(i); }, step["state_after"]["agent_pos"],
        what + " agent_pos");
    expect_state(
        n, [&](int i) { return env.velocity(i); }, step["state_after"]["agent_vel"],
        what + " agent_vel");
  }
  EXPECT_TRUE(env.truncated());
}

// Two agents 0.2 apart (overlapping: sizes 0.15 each), at rest, no action: one step gives each the
// contact force of MPE.md — f = ((100·delta)/d)·softplus(−(d − 0.3)/k)·k, k = 1e-3 — as velocity
// f·dt, equal and opposite, positions unchanged (integration uses the old velocity); both count
// one collision, and the rewards are global·0.5 − 1·0.5.
TEST(SimpleSpread, TwoOverlappingAgentsPushEachOtherApartByTheFormula) {
  SpreadConfig config;
  config.agents = 2;
  Env env(simple_spread(config));
  const std::vector<Vec2> pos = {{0.1, 0.0}, {-0.1, 0.0}}, vel = {{0, 0}, {0, 0}},
                          landmarks = {{0.5, 0.5}, {-0.5, -0.5}};
  env.set_state(pos, vel, landmarks);
  env.step(std::vector<int>{0, 0});
  const double d = 0.2, k = 1e-3;
  const double y = -(d - 0.3) / k;  // 100 > 0
  const double pen = (y + std::log1p(std::exp(-y))) * k;
  const double f = ((100.0 * 0.2) / d) * pen;  // delta = p_0 − p_1 = (0.2, 0)
  EXPECT_DOUBLE_EQ(pen, 0.1 + std::log1p(std::exp(-100.0)) * k);
  EXPECT_EQ(env.velocity(0).x, f * 0.1);
  EXPECT_EQ(env.velocity(1).x, (-f) * 0.1);
  EXPECT_EQ(env.velocity(0).y, 0.0);
  EXPECT_EQ(env.position(0).x, 0.1);
  EXPECT_EQ(env.position(1).x, -0.1);
  EXPECT_EQ(env.collisions(0), 1);
  EXPECT_EQ(env.collisions(1), 1);
  const double to_first = std::hypot(0.1 - 0.5, 0.0 - 0.5), to_second = std::hypot(-0.1 + 0.5, 0.5);
  const double global = -to_first - to_second;
  EXPECT_DOUBLE_EQ(env.rewards()[0], global * 0.5 - 0.5);
  EXPECT_EQ(env.rewards()[0], env.rewards()[1]);
  // A second step moves them apart with that velocity.
  env.step(std::vector<int>{0, 0});
  EXPECT_GT(env.position(0).x, 0.1);
  EXPECT_LT(env.position(1).x, -0.1);
  // Bad actions are named.
  EXPECT_THROW(env.step(std::vector<int>{0, 5}), core::Error);
  EXPECT_THROW(env.step(std::vector<int>{0}), core::Error);
}

// The contact penetration's shortcuts (exp(y) = 0 below −746; log1p(x) = x below 2^-54) give
// the bits of numpy's logaddexp(0, y) everywhere, across and at the switch points.
TEST(World, PenetrationEqualsTheFullSoftplusBitForBit) {
  auto full = [](double y) {
    const double softplus = y < 0   ? std::log1p(std::exp(y))
                            : y > 0 ? y + std::log1p(std::exp(-y))
                                    : std::log(2.0);
    return softplus * 1e-3;
  };
  core::Rng rng(5);
  std::vector<double> ys = {-746.0, -745.9, -745.13, -745.2, -38.0,   -37.9, -37.43,
                            -37.5,  0.0,    -0.0,    1e-300, -1e-300, 700.0};
  for (double edge : {-746.0, -38.0})
    for (double y = edge, k = 0; k < 50; ++k) {
      ys.push_back(y);
      ys.push_back(-y - 2 * edge);
      y = std::nextafter(y, 0.0);
    }
  for (int k = 0; k < 200000; ++k) ys.push_back(rng.uniform(-800.0, 60.0));
  for (double y : ys) {
    const double got = penetration(y, 1e-3), want = full(y);
    EXPECT_EQ(std::memcmp(&got, &want, sizeof got), 0) << "y = " << y;
  }
}

// The reward counts a collision as |p_k − p_i|² below a threshold; Scenario::collisions uses the
// square root as MPE2 does. With local_ratio 1 the reward is −collisions: the two must agree at
// every distance around 0.3, ulp by ulp.
TEST(SimpleSpread, CollisionThresholdOnSquaresEqualsTheSquareRootTest) {
  SpreadConfig config;
  config.agents = 2;
  config.local_ratio = 1.0;
  Env env(simple_spread(config));
  int colliding = 0;
  for (double gap = 0.3, k = 0; k < 400; ++k) {
    for (double x : {gap, std::nextafter(0.6, 0.0) - (0.6 - gap)}) {
      const std::vector<Vec2> pos = {{x, 0.0}, {0.0, 0.0}}, vel = {{0, 0}, {0, 0}},
                              landmarks = {{5, 5}, {-5, -5}};
      env.set_state(pos, vel, landmarks);
      env.step(std::vector<int>{0, 0});  // the first step moves nobody
      EXPECT_EQ(env.rewards()[0], -1.0 * env.collisions(0)) << "x = " << x;
      colliding += env.collisions(0);
    }
    gap = k < 200 ? std::nextafter(gap, 0.0) : std::nextafter(gap, 1.0);
    if (k == 199) gap = 0.3;
  }
  EXPECT_GT(colliding, 100);  // both sides of the threshold were tried
  EXPECT_LT(colliding, 700);
}

// MPE2's local term counts down from the integer 0, so with local_ratio 1 an agent without a
// collision gets +0.0 (global · 0 is −0.0, and −0.0 + +0.0 = +0.0); −0.0 would differ in its bits.
TEST(SimpleSpread, AZeroRewardHasMpe2sSign) {
  SpreadConfig config;
  config.agents = 1;
  config.local_ratio = 1.0;
  Env env(simple_spread(config));
  env.reset(1);
  env.step(std::vector<int>{0});
  EXPECT_EQ(env.rewards()[0], 0.0);
  EXPECT_FALSE(std::signbit(env.rewards()[0]));
}

TEST(SpreadEnv, PassesConformance) {
  auto encode = [](const std::vector<float>& obs, std::vector<double>& trace) {
    trace.insert(trace.end(), obs.begin(), obs.end());
  };
  for (int agents : {1, 3, 8}) {
    SpreadConfig config;
    config.agents = agents;
    EXPECT_TRUE(rl::check_parallel_env_conformance([&] { return SpreadEnv(config); }, encode))
        << agents << " agents";
  }
}

// `coral mpe replay`'s module on every episode recorded from MPE2 in data/mpe (data/README.md):
// simple_spread_v3 with N = 3, 5, 8, discrete and continuous actions, local_ratio 0.5, 0 and 1
// (the sign of a zero reward), a crowded start (contact forces, collisions), and simple_v3.
TEST(Replay, EveryRecordedEpisodeIsReproducedNumberForNumber) {
  const std::vector<std::string> files = {
      "spread_N3_seed0.json", "spread_N3_seed0_continuous.json", "spread_N5_seed2_lr1.json",
      "spread_N8_seed1_continuous_crowded.json", "simple_seed1.json"};
  for (const auto& file : files) {
    const core::Json ref = core::read_json_file(std::string(CORAL_DATA_DIR) + "/mpe/" + file);
    const core::Json got = replay_reference(ref, file);
    long numbers = compare_json(ref["reset_obs"], got["reset_obs"], file + " reset_obs");
    ASSERT_EQ(got["steps"].size(), ref["steps"].size()) << file;
    for (std::size_t t = 0; t < ref["steps"].size(); ++t) {
      for (const char* key : {"t", "u", "obs", "rewards", "collisions", "terminations",
                              "truncations", "agents_alive_after", "state_after"}) {
        numbers += compare_json(ref["steps"][t][key], got["steps"][t][key],
                                file + " step " + std::to_string(t) + " " + key);
      }
    }
    const long per_step = 1 + 2 * 2 * ref["agents"].size() +
                          ref["reset_obs"].size() * ref["reset_obs"][0].size() +
                          2 * ref["agents"].size() + 2 * ref["agents"].size();
    EXPECT_EQ(numbers, static_cast<long>(ref["reset_obs"].size() * ref["reset_obs"][0].size()) +
                           per_step * static_cast<long>(ref["steps"].size()))
        << file << ": every number was compared";
  }
}

TEST(Replay, BadFilesNameTheField) {
  const core::Json ref =
      core::read_json_file(std::string(CORAL_DATA_DIR) + "/mpe/simple_seed1.json");
  auto message = [](const core::Json& bad) {
    try {
      replay_reference(bad, "ep.json");
    } catch (const core::Error& error) {
      return std::string(error.what());
    }
    return std::string("accepted");
  };
  core::Json bad = ref;
  bad["env"] = "simple_tag_v3";
  EXPECT_NE(message(bad).find("ep.json.env"), std::string::npos) << message(bad);
  bad = ref;
  bad["initial_state"]["agent_pos"] = {{0.1}};
  EXPECT_NE(message(bad).find("ep.json.initial_state.agent_pos"), std::string::npos)
      << message(bad);
  bad = ref;
  bad["steps"][3]["actions"] = {7};
  EXPECT_NE(message(bad).find("ep.json.steps[3].actions[0]"), std::string::npos) << message(bad);
  bad = ref;
  bad.erase("params");
  EXPECT_NE(message(bad).find("params"), std::string::npos) << message(bad);
}

TEST(SimpleSpread, ReproducesTheRecordedDiscreteEpisodeBitForBit) {
  replay("spread_N3_seed0.json");
}

TEST(SimpleSpread, ReproducesTheRecordedContinuousEpisodeBitForBit) {
  replay("spread_N3_seed0_continuous.json");
}

}  // namespace
}  // namespace coral::envs::mpe
