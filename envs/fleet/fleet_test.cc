// The fleet arena: observations by hand, moves and walls, collisions and successes ending an
// episode with the thesis' rewards, the assigned goals the optimal assignment, drawn layouts that
// keep their spacing, shaping that telescopes, and errors naming what was wrong.

#include "envs/fleet/fleet.h"
#include "envs/fleet/fleet_agents.h"
#include "rl/batch_conformance.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <tuple>
#include <utility>
#include <vector>

#include "core/error.h"
#include "core/rng.h"

namespace coral::envs::fleet {
namespace {

struct Buffers {
  std::vector<float> obs, rewards;
  std::vector<std::uint8_t> ends;
  std::vector<Outcome> outcomes;
  std::vector<int> lengths;
  explicit Buffers(const FleetBatch& b)
      : obs(static_cast<std::size_t>(b.envs() * b.robots() * b.observation_size())),
        rewards(static_cast<std::size_t>(b.envs() * b.robots())),
        ends(static_cast<std::size_t>(b.envs())),
        outcomes(static_cast<std::size_t>(b.envs())),
        lengths(static_cast<std::size_t>(b.envs())) {}
  FleetStep out() { return {obs, rewards, ends, outcomes, lengths}; }
};

FleetConfig small(Task task, int robots) {
  FleetConfig c;
  c.task = task;
  c.robots = robots;
  c.neighbours = 2;
  c.neighbour_scale = 0;  // every length ÷ the side: the hand values below
  return c;
}

TEST(Fleet, TeamFeaturesSummarizeTheTeamWhateverItsOrder) {
  FleetConfig c = small(Task::kAny, 3);
  c.max_steps = 100;
  FleetBatch batch(c, 1, 1);
  Buffers b(batch);
  batch.reset(b.obs);
  // Robots at (100,100), (115,100), (300,300); goals at (100,102), (200,100), (300,200).
  // Nearest robot of each goal: 2, 85, 100 → goal 0 covered, mean 62.33; closest pair 15, and
  // robots 0 and 1 are within 2 × 10 of each other.
  const std::vector<int> xs = {100, 115, 300}, ys = {100, 100, 300};
  const std::vector<int> gxs = {100, 200, 300}, gys = {102, 100, 200};
  batch.set_layout(0, xs, ys, gxs, gys, b.obs);
  std::vector<float> f(FleetBatch::kTeamFeatures);
  batch.team_features(0, f);
  const std::vector<float> expected = {0.0f, 1.0f / 3, static_cast<float>(187.0 / 3 / 400),
                                       15.0f / 400, 2.0f / 3};
  for (int k = 0; k < FleetBatch::kTeamFeatures; ++k)
    EXPECT_FLOAT_EQ(f[static_cast<std::size_t>(k)], expected[static_cast<std::size_t>(k)]) << k;
  // The robots in another order: the same numbers.
  batch.set_layout(0, std::vector{300, 115, 100}, std::vector{300, 100, 100}, gxs, gys, b.obs);
  std::vector<float> g(FleetBatch::kTeamFeatures);
  batch.team_features(0, g);
  EXPECT_EQ(f, g);
  // One step of staying: the elapsed fraction is 1/100.
  batch.step(std::vector<int>(3, 4), b.out());
  batch.team_features(0, g);
  EXPECT_FLOAT_EQ(g[0], 0.01f);
}

TEST(Fleet, ObservationsAreTheNearestGoalsAndRobotsRelativeNearestFirst) {
  FleetBatch batch(small(Task::kAny, 3), 1, 1);
  Buffers b(batch);
  batch.reset(b.obs);
  // Robots at (100,100), (140,100), (100,300); goals at (200,100), (100,120), (300,300).
  batch.set_layout(0, std::vector{100, 140, 100}, std::vector{100, 100, 300},
                   std::vector{200, 100, 300}, std::vector{100, 120, 300}, b.obs);
  const int size = batch.observation_size();
  ASSERT_EQ(size, 2 + 6 + 6);
  const float* o = b.obs.data();  // robot 0
  const float s = 1.0f / 400;
  const std::vector<float> expected = {100 * s, 100 * s,
                                       // goals: (100,120) at 20, (200,100) at 100
                                       0, 20 * s, 1, 100 * s, 0, 1,
                                       // robots: robot 1 at 40, robot 2 at 200
                                       40 * s, 0, 1, 0, 200 * s, 1};
  for (int k = 0; k < size; ++k) EXPECT_FLOAT_EQ(o[k], expected[static_cast<std::size_t>(k)]) << k;
  // A robot with fewer than k others: one robot, k = 2 → the second triple is zeros.
  FleetBatch one(small(Task::kAssigned, 1), 1, 1);
  Buffers b1(one);
  one.reset(b1.obs);
  ASSERT_EQ(one.observation_size(), 2 + 2 + 6);
  EXPECT_EQ(b1.obs[4], 0.0f);
  EXPECT_EQ(b1.obs[6], 0.0f);
  EXPECT_EQ(b1.obs[9], 0.0f);
}

TEST(Fleet, OtherRobotsAreSeenWithinAFewMovesByDefault) {
  FleetConfig c = small(Task::kAssigned, 3);
  c.neighbour_scale = 40;  // the default
  FleetBatch batch(c, 1, 1);
  Buffers b(batch);
  batch.reset(b.obs);
  // Robot 0 at (100,100) sees robot 1 at (+20, −12) and robot 2 at (+300, +60): ÷ 40, clipped.
  batch.set_layout(0, std::vector{100, 120, 400}, std::vector{100, 88, 160},
                   std::vector{200, 20, 300}, std::vector{100, 20, 300}, b.obs);
  const float s = 1.0f / 400;
  const float* o = b.obs.data();
  // Its goal, ÷ the side: (20,20), the optimal assignment's (robot 1 takes (200,100)).
  const std::vector<float> expected = {100 * s, 100 * s, -80 * s, -80 * s, 0.5f, -0.3f, 1, 1, 1, 1};
  ASSERT_EQ(batch.observation_size(), static_cast<int>(expected.size()));
  for (std::size_t k = 0; k < expected.size(); ++k) EXPECT_FLOAT_EQ(o[k], expected[k]) << k;
  c.neighbour_scale = -1;
  EXPECT_THROW(c.validate(), core::Error);
}

TEST(Fleet, TheShieldHoldsAMoveThatCouldTouchAndRandomRobotsNeverCollide) {
  FleetConfig c = small(Task::kAssigned, 2);
  c.shield = true;
  FleetBatch batch(c, 1, 1);
  Buffers b(batch);
  batch.reset(b.obs);
  // 17 apart on x: a move of robot 0 toward robot 1 would end 13 < 10 + 4 from it: held; robot 1
  // moving away is made (it ends 21 from robot 0's place).
  batch.set_layout(0, std::vector{100, 117}, std::vector{100, 100}, std::vector{300, 300},
                   std::vector{300, 200}, b.obs);
  batch.step(std::vector{0, 0}, b.out());
  EXPECT_EQ(batch.robot_x(0)[0], 100);
  EXPECT_EQ(batch.robot_x(0)[1], 121);
  batch.step(std::vector{0, 4}, b.out());  // now 21 apart: the move ends 17 away, made
  EXPECT_EQ(batch.robot_x(0)[0], 104);
  // 64 robots moving at random in 4 arenas for 1000 steps: never a collision (without the
  // shield the same actions collide at once).
  for (bool shield : {true, false}) {
    FleetConfig many;
    many.task = Task::kAssigned;
    many.robots = 64;
    many.shield = shield;
    FleetBatch fleet(many, 4, 5);
    Buffers m(fleet);
    fleet.reset(m.obs);
    core::Rng rng(11);
    std::vector<int> actions(4 * 64);
    int collisions = 0;
    for (int t = 0; t < 1000; ++t) {
      for (int& a : actions) a = static_cast<int>(rng.below(5));
      fleet.step(actions, m.out());
      for (auto o : m.outcomes) collisions += o == Outcome::kCollision;
    }
    if (shield) {
      EXPECT_EQ(collisions, 0);
    } else {
      EXPECT_GT(collisions, 50);
    }
  }
  c.goal_spacing = 20;  // robots on neighbouring goals could bar each other's last move
  EXPECT_THROW(c.validate(), core::Error);
}

TEST(Fleet, TheConfigRoundTripsThroughJsonAndAMissingFieldIsNamed) {
  FleetConfig c = small(Task::kAssigned, 12);
  c.shield = true;
  c.shaping_scale = 10;
  c.max_steps = 77;
  const core::Json json = c.to_json();
  EXPECT_EQ(FleetConfig::from_json(json, "p.json").to_json(), json);
  core::Json missing = json;
  missing.erase("side");
  try {
    FleetConfig::from_json(missing, "p.json");
    FAIL() << "a config without its side was read";
  } catch (const core::Error& error) {
    EXPECT_NE(std::string(error.what()).find("p.json"), std::string::npos) << error.what();
    EXPECT_NE(std::string(error.what()).find("\"side\""), std::string::npos) << error.what();
  }
  core::Json bad = json;
  bad["robots"] = 0;
  EXPECT_THROW(FleetConfig::from_json(bad, "p.json"), core::Error);
}

TEST(Fleet, WithFreeGoalsAGoalAnotherRobotClaimsIsLeftOut) {
  FleetConfig c = small(Task::kAny, 3);
  c.free_goals = true;
  FleetBatch batch(c, 1, 1);
  Buffers b(batch);
  batch.reset(b.obs);
  // Robots at (100,100), (140,100), (300,300); goals at (102,100) — robot 0 holds it —,
  // (200,100), (300,200).
  batch.set_layout(0, std::vector{100, 140, 300}, std::vector{100, 100, 300},
                   std::vector{102, 200, 300}, std::vector{100, 100, 200}, b.obs);
  const int size = batch.observation_size();
  const float s = 1.0f / 400;
  // Robot 0 sees the goal it holds first (2 away), then (200,100) at 100.
  const float* o = b.obs.data();
  EXPECT_FLOAT_EQ(o[2], 2 * s);
  EXPECT_FLOAT_EQ(o[5], 100 * s);
  // Robot 1 (140,100): (102,100), 38 away, is held by robot 0 and left out: (200,100) at 60,
  // then (300,200).
  o = b.obs.data() + size;
  EXPECT_FLOAT_EQ(o[2], 60 * s);
  EXPECT_FLOAT_EQ(o[3], 0);
  EXPECT_FLOAT_EQ(o[5], 160 * s);
  EXPECT_FLOAT_EQ(o[6], 100 * s);
  // Without the option robot 1 sees the held goal first.
  FleetBatch all(small(Task::kAny, 3), 1, 1);
  Buffers a(all);
  all.reset(a.obs);
  all.set_layout(0, std::vector{100, 140, 300}, std::vector{100, 100, 300},
                 std::vector{102, 200, 300}, std::vector{100, 100, 200}, a.obs);
  EXPECT_FLOAT_EQ(a.obs[static_cast<std::size_t>(size) + 2], -38 * s);
  // Robots 0 and 1 on y = 100 at x0 and x1 (robot 2 at (300,300)), goals at (102,100),
  // (goal_x,100), (300,200): the x of the first goal robots 0 and 1 see, relative.
  auto first_goals = [&](int x0, int x1, int goal_x = 200) {
    batch.set_layout(0, std::vector{x0, x1, 300}, std::vector{100, 100, 300},
                     std::vector{102, goal_x, 300}, std::vector{100, 100, 200}, b.obs);
    return std::pair{b.obs[2], b.obs[static_cast<std::size_t>(size) + 2]};
  };
  // Two robots on one goal: the nearer (robot 1, 1 away) keeps it, robot 0 (2 away) turns to
  // (200,100).
  auto [zero, one] = first_goals(100, 103);
  EXPECT_FLOAT_EQ(zero, 100 * s);
  EXPECT_FLOAT_EQ(one, -1 * s);
  // Two robots held 14 apart by the shield, 7 from the goal on either side: the tie goes to
  // robot 0; robot 1 sees (200,100) first. Beyond 2 × 10 nobody claims: both see it.
  std::tie(zero, one) = first_goals(95, 109);
  EXPECT_FLOAT_EQ(zero, 7 * s);
  EXPECT_FLOAT_EQ(one, 91 * s);
  std::tie(zero, one) = first_goals(60, 150);
  EXPECT_FLOAT_EQ(zero, 42 * s);
  EXPECT_FLOAT_EQ(one, -48 * s);
  // A robot claims one goal at most, its nearest: robot 0 at (106,100) holds (102,100) and is
  // 18 from (124,100), which robot 1 at (150,100), 26 away, still sees first.
  std::tie(zero, one) = first_goals(106, 150, 124);
  EXPECT_FLOAT_EQ(zero, -4 * s);
  EXPECT_FLOAT_EQ(one, -26 * s);
  // The option is in the config's JSON and read back; files without it read it as off.
  core::Json json = c.to_json();
  EXPECT_TRUE(FleetConfig::from_json(json, "p.json").free_goals);
  json.erase("free_goals");
  EXPECT_FALSE(FleetConfig::from_json(json, "p.json").free_goals);
}

TEST(Fleet, GoalsCanAlsoBeSeenWithinAFewUnits) {
  FleetConfig c = small(Task::kAny, 2);
  c.goal_scale = 8;
  FleetBatch batch(c, 1, 1);
  Buffers b(batch);
  batch.reset(b.obs);
  ASSERT_EQ(batch.observation_size(), 2 + 5 * 2 + 3 * 2);
  // Robot 0 at (100,100): goals at (102,97) and (300,100) → (2,−3) ÷ 8 and (200,0) ÷ 8 clipped.
  batch.set_layout(0, std::vector{100, 200}, std::vector{100, 300}, std::vector{102, 300},
                   std::vector{97, 100}, b.obs);
  const float s = 1.0f / 400;
  const std::vector<float> expected = {100 * s, 100 * s, 2 * s, -3 * s, 1,    0.25f,
                                       -0.375f, 200 * s, 0,     1,      1.0f, 0};
  for (std::size_t k = 0; k < expected.size(); ++k) EXPECT_FLOAT_EQ(b.obs[k], expected[k]) << k;
  FleetConfig a = small(Task::kAssigned, 2);
  a.goal_scale = 8;
  EXPECT_EQ(a.observation_size(), 2 + 4 + 3 * 2);
}

TEST(Fleet, MovesAreFourUnitsWallsHoldAndStayStays) {
  FleetBatch batch(small(Task::kAssigned, 2), 1, 3);
  Buffers b(batch);
  batch.reset(b.obs);
  batch.set_layout(0, std::vector{398, 50}, std::vector{200, 50}, std::vector{300, 100},
                   std::vector{300, 300}, b.obs);
  batch.step(std::vector{0, 1}, b.out());  // robot 0 would leave (402 > 400); robot 1 goes +y
  EXPECT_EQ(batch.robot_x(0)[0], 398);
  EXPECT_EQ(batch.robot_y(0)[1], 54);
  batch.step(std::vector{2, 4}, b.out());  // −x; stay
  EXPECT_EQ(batch.robot_x(0)[0], 394);
  EXPECT_EQ(batch.robot_x(0)[1], 50);
  EXPECT_EQ(batch.robot_y(0)[1], 54);
  EXPECT_EQ(b.rewards[0], -0.1f);
  EXPECT_EQ(b.ends[0], 0);
  EXPECT_EQ(batch.steps(0), 2);
}

TEST(Fleet, ACollisionEndsTheEpisodeAndCostsTheRobotsInvolved) {
  FleetBatch batch(small(Task::kAny, 3), 1, 4);
  Buffers b(batch);
  batch.reset(b.obs);
  // Robots 0 and 1 twelve apart on x; both step toward each other: 4 apart.
  batch.set_layout(0, std::vector{100, 112, 300}, std::vector{100, 100, 300},
                   std::vector{200, 200, 50}, std::vector{200, 300, 50}, b.obs);
  batch.step(std::vector{0, 2, 4}, b.out());
  EXPECT_EQ(b.ends[0], 1);
  EXPECT_EQ(b.outcomes[0], Outcome::kCollision);
  EXPECT_EQ(b.lengths[0], 1);
  EXPECT_FLOAT_EQ(b.rewards[0], -1000.1f);
  EXPECT_FLOAT_EQ(b.rewards[1], -1000.1f);
  EXPECT_FLOAT_EQ(b.rewards[2], -0.1f);
  EXPECT_EQ(batch.steps(0), 0);  // a new episode began in the same step
}

TEST(Fleet, SuccessNeedsEveryGoalCoveredOrEveryRobotOnItsOwn) {
  for (Task task : {Task::kAny, Task::kAssigned}) {
    FleetBatch batch(small(task, 2), 1, 5);
    Buffers b(batch);
    batch.reset(b.obs);
    // Goal 0 at (104,100) next to robot 0 after +x; goal 1 at (300,304) next to robot 1 after +y.
    batch.set_layout(0, std::vector{100, 300}, std::vector{100, 296}, std::vector{104, 300},
                     std::vector{100, 304}, b.obs);
    EXPECT_EQ(batch.goal_of(0)[0], task == Task::kAssigned ? 0 : -1);
    batch.step(std::vector{0, 4}, b.out());  // only robot 0 arrives
    EXPECT_EQ(b.ends[0], 0) << task_name(task);
    batch.step(std::vector{4, 1}, b.out());
    EXPECT_EQ(b.outcomes[0], Outcome::kSuccess) << task_name(task);
    EXPECT_FLOAT_EQ(b.rewards[0], 99.9f);
    EXPECT_EQ(b.lengths[0], 2);
  }
}

TEST(Fleet, AssignedGoalsAreTheLeastTotalDistance) {
  auto c = small(Task::kAssigned, 5);
  FleetBatch batch(c, 8, 6);
  Buffers b(batch);
  batch.reset(b.obs);
  for (int e = 0; e < 8; ++e) {
    auto x = batch.robot_x(e), y = batch.robot_y(e), gx = batch.goal_x(e), gy = batch.goal_y(e);
    auto total = [&](const std::vector<int>& goal_of) {
      double t = 0;
      for (int i = 0; i < 5; ++i) {
        const int j = goal_of[static_cast<std::size_t>(i)];
        t += std::hypot(x[i] - gx[j], y[i] - gy[j]);
      }
      return t;
    };
    std::vector<int> perm(5);
    std::iota(perm.begin(), perm.end(), 0);
    double best = 1e300;
    do best = std::min(best, total(perm));
    while (std::next_permutation(perm.begin(), perm.end()));
    const std::vector<int> chosen(batch.goal_of(e).begin(), batch.goal_of(e).end());
    EXPECT_NEAR(total(chosen), best, 1e-9) << e;
  }
}

TEST(Fleet, DrawnLayoutsKeepTheirSpacingAndFollowTheSeed) {
  auto c = small(Task::kAny, 64);
  FleetBatch batch(c, 4, 7), again(c, 4, 7), other(c, 4, 8);
  Buffers b(batch), b2(again), b3(other);
  batch.reset(b.obs);
  again.reset(b2.obs);
  other.reset(b3.obs);
  EXPECT_EQ(b.obs, b2.obs);
  EXPECT_NE(b.obs, b3.obs);
  for (int e = 0; e < 4; ++e) {
    auto x = batch.robot_x(e), y = batch.robot_y(e), gx = batch.goal_x(e), gy = batch.goal_y(e);
    for (int i = 0; i < 64; ++i) {
      EXPECT_GE(std::min({x[i], y[i], gx[i], gy[i]}), 10);
      EXPECT_LE(std::max({x[i], y[i], gx[i], gy[i]}), 390);
      for (int q = 0; q < i; ++q) {
        EXPECT_GE(std::hypot(x[i] - x[q], y[i] - y[q]), 20.0);
        EXPECT_GE(std::hypot(gx[i] - gx[q], gy[i] - gy[q]), 20.0);
      }
      for (int j = 0; j < 64; ++j) EXPECT_GE(std::hypot(x[i] - gx[j], y[i] - gy[j]), 5.0);
    }
  }
  EXPECT_NE(std::vector<int>(batch.robot_x(0).begin(), batch.robot_x(0).end()),
            std::vector<int>(batch.robot_x(1).begin(), batch.robot_x(1).end()));
}

TEST(Fleet, ShapingTelescopesToTheStartPotential) {
  for (Task task : {Task::kAny, Task::kAssigned}) {
    auto c = small(task, 2);
    c.shaping = true;
    c.shaping_gamma = 1.0;
    FleetBatch batch(c, 1, 9);
    Buffers b(batch);
    batch.reset(b.obs);
    // Robot 0 is 20 from goal 0 on x; robot 1 sits 20 from goal 1 on y. Five moves each.
    batch.set_layout(0, std::vector{100, 300}, std::vector{100, 280}, std::vector{120, 300},
                     std::vector{100, 300}, b.obs);
    double total = 0;
    int steps = 0;
    for (int t = 0; t < 5 && !b.ends[0]; ++t) {
      batch.step(std::vector{0, 1}, b.out());
      total += b.rewards[0] - (-0.1);
      ++steps;
    }
    ASSERT_EQ(b.outcomes[0], Outcome::kSuccess) << task_name(task);
    // Σ F = Φ(end) − Φ(start) = 0 − Φ(start); Φ(start) = −(0.1/4)·20 for robot 0's own goal
    // (assigned) or the team's mean nearest distance (20 for both goals).
    EXPECT_NEAR(total - 100.0, 0.1 / 4 * 20, 1e-5) << task_name(task) << " steps " << steps;
  }
}

TEST(Fleet, BadActionsAndCrowdedArenasAreRefusedWithTheReason) {
  FleetBatch batch(small(Task::kAny, 2), 2, 1);
  Buffers b(batch);
  batch.reset(b.obs);
  try {
    batch.step(std::vector{0, 1, 7, 0}, b.out());
    FAIL();
  } catch (const core::Error& e) {
    EXPECT_NE(std::string(e.what()).find("robot 0 in environment 1"), std::string::npos)
        << e.what();
  }
  auto crowded = small(Task::kAny, 400);
  EXPECT_THROW(FleetBatch(crowded, 1, 1), core::Error);
  EXPECT_THROW(task_from_name("some"), core::Error);
}

}  // namespace
}  // namespace coral::envs::fleet

namespace coral::envs::fleet {
namespace {

// The learners' interface (rl/multi_agent_batch.h): rl/batch_conformance.h's checks on both
// tasks, with and without the shield; the final observation is the ended episode's last.
TEST(FleetAgents, ConformsToTheLearnersInterface) {
  for (const Task task : {Task::kAny, Task::kAssigned}) {
    for (const bool shield : {false, true}) {
      FleetConfig c = small(task, 3);
      c.max_steps = 12;
      c.shield = shield;
      rl::check_batch_conformance([&](std::uint64_t seed, int envs, int) {
        return std::make_unique<FleetAgents>(c, envs, seed);
      });
    }
  }
  FleetConfig c = small(Task::kAssigned, 2);
  c.max_steps = 3;
  FleetAgents agents(c, 1, 5);
  rl::BatchBuffers buffers(agents.spec());
  agents.reset(buffers.observations);
  const std::vector<int> stay(2, 4);
  for (int t = 0; t < 2; ++t) agents.step(stay, buffers.output());
  const std::vector<float> before = buffers.observations;  // staying: the last observation
  agents.step(stay, buffers.output());
  EXPECT_EQ(buffers.final_observations, before);
  EXPECT_EQ(buffers.truncations, (std::vector<std::uint8_t>{1, 1}));
  EXPECT_EQ(agents.outcomes()[0], Outcome::kTimeout);
  EXPECT_EQ(agents.spec().groups[0].name, "robot");
  EXPECT_EQ(agents.spec().state_size, FleetBatch::kTeamFeatures);
  EXPECT_THROW(agents.step_continuous(std::vector<float>(10), buffers.output()), core::Error);
}

}  // namespace
}  // namespace coral::envs::fleet
