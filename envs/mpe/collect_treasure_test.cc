// collect_treasure_v1's own checks beside the replays of MPE2's episodes (scenarios_test.cc): its
// options, agents and sizes, its memory, a pickup, respawn and delivery with the draws in MPE2's
// order, rewards and an observation computed by hand.

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/json.h"
#include "envs/mpe/collect_treasure.h"
#include "envs/mpe/env.h"
#include "envs/mpe/registry.h"
#include "envs/mpe/testing/scenario_checks.h"

namespace coral::envs::mpe {
namespace {

std::string error_of(const core::Json& options) {
  return option_error("collect_treasure_v1", options);
}

// Hands out fixed numbers and logs what was asked for.
class ScriptedDraws final : public Draws {
 public:
  explicit ScriptedDraws(std::vector<double> numbers) : numbers_(std::move(numbers)) {}
  double uniform(double lo, double hi) override {
    asked.push_back("uniform(" + std::to_string(lo) + "," + std::to_string(hi) + ")");
    return numbers_.at(used_++);
  }
  int integer(int n) override {
    asked.push_back("integer(" + std::to_string(n) + ")");
    return static_cast<int>(numbers_.at(used_++));
  }
  std::vector<std::string> asked;

 private:
  std::vector<double> numbers_;
  std::size_t used_ = 0;
};

// A start state with its own storage.
struct Start {
  std::vector<Vec2> pos, vel, others;
  std::vector<int> ints;
  void set(Env& env) const {
    StartState s;
    s.agent_pos = pos;
    s.agent_vel = vel;
    s.other_pos = others;
    s.ints = ints;
    env.set_state(s);
  }
};

TEST(CollectTreasure, OptionsAreMpe2sAndErrorsNameTheOption) {
  const auto s = make_scenario("collect_treasure", core::Json::object());
  EXPECT_EQ(s->name(), "collect_treasure_v1");
  EXPECT_EQ(s->agents(), 8);
  EXPECT_EQ(s->world().entities.size(), 14u);
  EXPECT_EQ(s->max_cycles(), 25);
  EXPECT_FALSE(s->continuous_actions());
  const auto t = make_scenario("collect_treasure_v1", core::Json{{"num_collectors", 3},
                                                                 {"num_deposits", 3},
                                                                 {"num_treasures", 4},
                                                                 {"max_cycles", 60},
                                                                 {"continuous_actions", true},
                                                                 {"dynamic_rescaling", true},
                                                                 {"benchmark_data", true}});
  EXPECT_EQ(t->agents(), 6);
  EXPECT_EQ(t->world().entities.size(), 10u);
  EXPECT_EQ(t->max_cycles(), 60);
  EXPECT_TRUE(t->continuous_actions());
  EXPECT_NE(error_of({{"num_deposits", 7}}).find("num_deposits"), std::string::npos);
  EXPECT_NE(error_of({{"num_deposits", 0}}).find("num_deposits"), std::string::npos);
  EXPECT_NE(error_of({{"num_collectors", 0}}).find("num_collectors"), std::string::npos);
  EXPECT_NE(error_of({{"num_treasures", 1.5}}).find("num_treasures"), std::string::npos);
  EXPECT_NE(error_of({{"N", 3}}).find("has no option N"), std::string::npos)
      << error_of({{"N", 3}});
  EXPECT_THROW(CollectTreasureScenario({.deposits = 7}), core::Error);
}

TEST(CollectTreasure, AgentsSizesAndMemoryAreMpe2s) {
  const auto s = collect_treasure();
  EXPECT_EQ(s->agent_name(0), "collector_0");
  EXPECT_EQ(s->agent_name(5), "collector_5");
  EXPECT_EQ(s->agent_name(6), "deposit_0");
  EXPECT_EQ(s->agent_name(7), "deposit_1");
  EXPECT_EQ(s->observation_size(0), 86);  // MPE2's docs: 86 for collectors, 84 for deposits
  EXPECT_EQ(s->observation_size(7), 84);
  EXPECT_EQ(s->observation_total(), 6 * 86 + 2 * 84);  // MPE2's state shape 684
  EXPECT_THROW(s->observation_size(), core::Error);
  const auto& w = s->world();
  EXPECT_EQ(w.dim_c, 2);
  EXPECT_EQ(w.entities[0].size, 0.05);
  EXPECT_EQ(w.entities[0].mass, 1.0);
  EXPECT_EQ(w.entities[6].size, 0.075);
  EXPECT_EQ(w.entities[6].mass, 2.25);
  for (int i = 0; i < 8; ++i) {
    EXPECT_EQ(w.entities[i].accel, 1.5);
    EXPECT_EQ(w.entities[i].max_speed, 1.0);
    EXPECT_TRUE(w.entities[i].movable && w.entities[i].silent && !w.entities[i].collide);
  }
  EXPECT_EQ(w.entities[8].size, 0.025);
  EXPECT_FALSE(w.entities[8].movable || w.entities[8].collide);
  const auto fields = s->memory();
  ASSERT_EQ(fields.size(), 3u);
  EXPECT_EQ(fields[0].name, "holding");
  EXPECT_EQ(fields[0].offset, 0);
  EXPECT_EQ(fields[0].count, 6);
  EXPECT_EQ(fields[1].name, "type");
  EXPECT_EQ(fields[1].offset, 6);
  EXPECT_EQ(fields[1].count, 6);
  EXPECT_EQ(fields[2].name, "alive");
  EXPECT_EQ(fields[2].offset, 12);
  EXPECT_EQ(fields[2].count, 6);
  EXPECT_EQ(w.memory_ints, 18);
  Worlds worlds(w, 1);
  int types[2] = {0, 0};
  for (std::uint64_t seed = 0; seed < 32; ++seed) {
    core::Rng rng(seed);
    worlds.clear(0);
    s->reset(worlds, 0, rng);
    for (int c = 0; c < 6; ++c) EXPECT_EQ(worlds.ints(0)[c], -1);
    for (int t = 0; t < 6; ++t) {
      ++types[worlds.ints(0)[6 + t]];
      EXPECT_EQ(worlds.ints(0)[12 + t], 1);
      EXPECT_LT(std::abs(worlds.position(0, 8 + t).x), 0.95);
    }
  }
  EXPECT_GT(types[0], 40);
  EXPECT_GT(types[1], 40);
}

// One collector, one deposit, one treasure. The collector stands on the treasure: the step picks
// it up (the treasure goes to (−999, −999)); the next step respawns it with the draws in MPE2's
// order; with the collector then on the deposit it delivers.
TEST(CollectTreasure, PickupRespawnAndDeliveryDrawInMpe2sOrder) {
  auto s = collect_treasure({.collectors = 1, .deposits = 1, .treasures = 1});
  Env env(s);
  Start start;
  start.pos = {{0.5, 0.0}, {-0.5, 0.0}};
  start.vel = {{0, 0}, {0, 0}};
  start.others = {{0.5, 0.0625}};  // |d| = 0.0625 < 0.075
  start.ints = {-1, 0, 1};
  start.set(env);
  ScriptedDraws none({});
  env.set_draws(&none);
  env.step(std::vector<int>{0, 0});
  EXPECT_TRUE(none.asked.empty());
  EXPECT_EQ(env.world().ints(0)[0], 0);  // holding type 0
  EXPECT_EQ(env.world().ints(0)[2], 0);  // dead
  EXPECT_EQ(env.position(2).x, -999.0);
  EXPECT_EQ(env.position(2).y, -999.0);
  // Collector: −0.1·|deposit − collector| = −0.1·1 (no live treasure, no touch). Deposit: the
  // collector holds its type: the same −0.1.
  EXPECT_EQ(env.rewards()[0], 0.0 - 0.1 * 1.0);
  EXPECT_EQ(env.rewards()[1], 0.0 - 0.1 * 1.0);
  std::vector<float> obs(static_cast<std::size_t>(s->observation_size(0)));
  env.observe(0, obs);
  // pos, vel, holding one-hot, the deposit (rel, vel, [1, 0]), the dead treasure (zeros).
  EXPECT_EQ(obs, (std::vector<float>{0.5f, 0, 0, 0, 1, -1, 0, 0, 0, 1, 0, 0, 0, 0}));

  // Respawn: uniform() ≤ 1, x, y, type.
  ScriptedDraws respawn({0.25, 0.125, -0.5, 0});
  env.set_draws(&respawn);
  env.step(std::vector<int>{0, 0});
  EXPECT_EQ(respawn.asked,
            (std::vector<std::string>{"uniform(0.000000,1.000000)", "uniform(-0.950000,0.950000)",
                                      "uniform(-0.950000,0.950000)", "integer(1)"}));
  EXPECT_EQ(env.world().ints(0)[2], 1);
  EXPECT_EQ(env.position(2).x, 0.125);
  EXPECT_EQ(env.position(2).y, -0.5);
  EXPECT_EQ(env.world().ints(0)[0], 0);  // still holding: not on the deposit
  env.set_draws(nullptr);

  // Now on the deposit: delivered; nothing left to touch, so no +5 (MPE2's deposit bonus needs
  // a collector still holding the type after the delivery).
  Start on;
  on.pos = {{-0.5, 0.1}, {-0.5, 0.0}};  // |d| = 0.1 < 0.125
  on.vel = {{0, 0}, {0, 0}};
  on.others = {{0.7, 0.1}};
  on.ints = {0, 0, 1};
  on.set(env);
  env.set_draws(&none);
  env.step(std::vector<int>{0, 0});
  EXPECT_EQ(env.world().ints(0)[0], -1);
  // Collector: nearest live treasure 1.2 away. Deposit: nobody holds type 0: the centroid
  // (the one collector) 0.1 away.
  EXPECT_EQ(env.rewards()[0], 0.0 - 0.1 * std::sqrt(1.2 * 1.2 + 0.0 * 0.0));
  EXPECT_EQ(env.rewards()[1], 0.0 - 0.1 * std::sqrt(0.0 * 0.0 + 0.1 * 0.1));
  env.set_draws(nullptr);
}

// Two collectors touching each other, both on treasure 0: the first in order picks it up, and
// the dead treasure then counts for no one's +5 (MPE2 computes the bonus after post_step).
TEST(CollectTreasure, RewardsComputedByHand) {
  auto s = collect_treasure({.collectors = 2, .deposits = 1, .treasures = 2});
  Env env(s);
  Start start;
  start.pos = {{0.0, 0.0}, {0.0, 0.0625}, {0.0, -1.0}};  // |c0 − c1| = 0.0625 < 0.1
  start.vel = {{0, 0}, {0, 0}, {0, 0}};
  start.others = {{0.0, 0.03125}, {0.75, 0.0}};
  start.ints = {-1, -1, 0, 0, 1, 1};
  start.set(env);
  env.step(std::vector<int>{0, 0, 0});
  EXPECT_EQ(env.world().ints(0)[0], 0);  // collector 0 holds type 0
  EXPECT_EQ(env.world().ints(0)[1], -1);
  EXPECT_EQ(env.world().ints(0)[4], 0);  // treasure 0 died
  // Collector 0: −5 for collector 1, −0.1·|deposit − c0| = −0.1·1; the global term is 0.
  EXPECT_EQ(env.rewards()[0], (0.0 - 5.0) - 0.1 * 1.0);
  // Collector 1: −5, then the nearest live treasure, (0.75, 0).
  EXPECT_EQ(env.rewards()[1], (0.0 - 5.0) - 0.1 * std::sqrt(0.75 * 0.75 + 0.0625 * 0.0625));
  // The deposit: collector 0 holds its type, 1 away.
  EXPECT_EQ(env.rewards()[2], 0.0 - 0.1 * 1.0);
}

// A collector holding type 0 on the deposit and on a live treasure: post_step skips the pickup
// (it holds something), then it delivers; holding nothing now and touching the live treasure, it
// earns everyone the global +5. The deposit, with no collector holding its type, is shaped
// toward the collectors' centroid.
TEST(CollectTreasure, TheGlobalBonusCountsAfterTheDelivery) {
  auto s = collect_treasure({.collectors = 1, .deposits = 1, .treasures = 1});
  Env env(s);
  Start start;
  start.pos = {{0.0, 0.0}, {0.0, 0.1}};  // |c − d| = 0.1 < 0.125
  start.vel = {{0, 0}, {0, 0}};
  start.others = {{0.0625, 0.0}};  // 0.0625 < 0.075
  start.ints = {0, 0, 1};
  start.set(env);
  env.step(std::vector<int>{0, 0});
  EXPECT_EQ(env.world().ints(0)[0], -1);  // delivered
  EXPECT_EQ(env.world().ints(0)[2], 1);   // the treasure still lives
  EXPECT_EQ(env.rewards()[0], (0.0 - 0.1 * 0.0625) + 5.0);
  EXPECT_EQ(env.rewards()[1], (0.0 - 0.1 * std::sqrt(0.0 * 0.0 + 0.1 * 0.1)) + 5.0);
}

TEST(CollectTreasure, ObservationSortsByDistanceStablyAndPadsDeadTreasures) {
  auto s = collect_treasure({.collectors = 2, .deposits = 2, .treasures = 3});
  ASSERT_EQ(s->observation_size(0), 42);
  ASSERT_EQ(s->observation_size(2), 40);
  Env env(s);
  Start start;
  // Collector 0 at the origin; deposit 0 0.25 away, collector 1 and deposit 1 both 0.5 away (a
  // tie: agent order). Treasures: 0 type 0 at (0.75, 0.75), 1 dead, 2 type 1 at (−0.5, 0).
  start.pos = {{0.0, 0.0}, {0.5, 0.0}, {0.0, -0.25}, {0.0, 0.5}};
  start.vel = {{0, 0}, {0.125, 0}, {0, 0}, {0, 0}};
  start.others = {{0.75, 0.75}, {-999.0, -999.0}, {-0.5, 0.0}};
  start.ints = {-1, 1, 0, 1, 1, 1, 0, 1};
  start.set(env);
  std::vector<float> obs(42);
  env.observe(0, obs);
  const std::vector<float> want = {
      0,     0,      0,      0,              // position, velocity
      0,     0,                              // holding nothing
      0,     -0.25f, 0,      0, 1, 0, 0, 0,  // deposit 0: [its type | nothing held]
      0.5f,  0,      0.125f, 0, 0, 0, 0, 1,  // collector 1: [no type | holds type 1]
      0,     0.5f,   0,      0, 0, 1, 0, 0,  // deposit 1
      -0.5f, 0,      0,      1,              // treasure 2, type 1
      0.75f, 0.75f,  1,      0,              // treasure 0, type 0
      0,     0,      0,      0};             // treasure 1, dead: zeros
  EXPECT_EQ(obs, want);
  std::vector<float> all(static_cast<std::size_t>(s->observation_total()));
  env.observe_all(all);
  EXPECT_EQ(std::vector<float>(all.begin(), all.begin() + 42), want);
  std::vector<float> dep(40);
  env.observe(3, dep);  // deposit 1: no holding one-hot; its position first
  EXPECT_EQ(dep[0], 0.0f);
  EXPECT_EQ(dep[1], 0.5f);
  EXPECT_EQ(std::vector<float>(all.begin() + 42 + 42 + 40, all.end()), dep);
}

// More entities than the observation sorts on the stack (64), and ties across the merge sort's
// runs: 69 collectors and the deposit at the same distance from collector 0 come in agent order.
TEST(CollectTreasure, ManyEqualDistancesKeepTheAgentOrder) {
  const int nc = 70;
  auto s = collect_treasure({.collectors = nc, .deposits = 1, .treasures = 3});
  Env env(s);
  Start start;
  start.pos.assign(nc + 1, {0.5, 0.0});
  start.pos[0] = {0.0, 0.0};
  for (int i = 0; i <= nc; ++i) start.vel.push_back({0.0, i / 1024.0});
  start.others = {{0.0, 0.75}, {0.0, -0.5}, {0.0, 0.75}};  // treasures 0 and 2 tie
  start.ints.assign(nc, -1);
  start.ints.insert(start.ints.end(), {0, 0, 0, 1, 1, 1});
  start.set(env);
  const int size = s->observation_size(0);
  ASSERT_EQ(size, 4 + 1 + nc * 6 + 3 * 3);
  std::vector<float> obs(static_cast<std::size_t>(size));
  env.observe(0, obs);
  for (int k = 0; k < nc; ++k) {  // the others: agents 1 … 70 in order (the velocity tells)
    EXPECT_EQ(obs[static_cast<std::size_t>(5 + 6 * k)], 0.5f);
    EXPECT_EQ(obs[static_cast<std::size_t>(5 + 6 * k + 3)], static_cast<float>((k + 1) / 1024.0))
        << k;
  }
  const std::size_t t = 5 + 6 * nc;
  EXPECT_EQ(obs[t + 1], -0.5f);  // treasure 1 (0.5 away), then 0 and 2 (0.75, in order)
  EXPECT_EQ(obs[t + 4], 0.75f);
  EXPECT_EQ(obs[t + 7], 0.75f);
}

TEST(CollectTreasure, AGivenStartMustNameTypesThatExist) {
  Env env(collect_treasure({.collectors = 1, .deposits = 2, .treasures = 1}));
  Start start;
  start.pos = {{0, 0}, {0, 0}, {0, 0}};
  start.vel = {{0, 0}, {0, 0}, {0, 0}};
  start.others = {{0, 0}};
  start.ints = {2, 0, 1};
  try {
    start.set(env);
    ADD_FAILURE() << "holding 2 of 2 types accepted";
  } catch (const core::Error& e) {
    EXPECT_NE(std::string(e.what()).find("memory.holding[0] is 2"), std::string::npos) << e.what();
  }
  start.ints = {-1, 0, 2};
  EXPECT_THROW(start.set(env), core::Error);
}

}  // namespace
}  // namespace coral::envs::mpe
