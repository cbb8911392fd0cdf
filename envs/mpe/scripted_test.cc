// The scripted baselines (scripted.h): the lookahead by hand, the dispatch, actions in range for
// every scenario and option set, what the speaking policies say, and that each team's scripted
// policy beats random actions on its own return by a stated margin (300 episodes, the others
// random; the margins are about half of the gaps measured over 4 000 episodes). The returns of
// bench/RESULTS.md are `coral mpe play --policy scripted|scripted:ROLE|random|noop`'s.
#include "envs/mpe/scripted.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <cstdlib>
#include <iostream>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/json.h"
#include "envs/mpe/env.h"
#include "envs/mpe/play.h"
#include "envs/mpe/registry.h"

namespace coral::envs::mpe {
namespace {

std::shared_ptr<const Scenario> make(const std::string& name,
                                     const core::Json& options = core::Json::object()) {
  return make_scenario(name, options);
}

std::string role(const Scenario& s, int i) { return mpe::role(s.agent_name(i)); }

TEST(Scripted, TheLookaheadByHand) {
  const Body body;  // accel 5, mass 1, dt 0.1, damping 0.25
  // At rest, +x: the push's 0.5 shows from the second step: 0.05 + 0.0375.
  EXPECT_DOUBLE_EQ(lookahead({0, 0}, 2, body).x, 0.0875);
  EXPECT_DOUBLE_EQ(lookahead({0, 0}, 2, body).y, 0.0);
  EXPECT_DOUBLE_EQ(lookahead({0, 0}, 3, body).y, -0.0875);
  // Coasting at 2: 0.2 + 0.15 + 0.1125; clamped to 1 after the first step: 0.2 + 0.1 + 0.075.
  EXPECT_DOUBLE_EQ(coast({2, 0}, body).x, 0.4625);
  Body slow = body;
  slow.max_speed = 1.0;
  EXPECT_DOUBLE_EQ(coast({2, 0}, slow).x, 0.375);
  // Heavier and weaker (a collect_treasure deposit): 1.5 / 2.25 · 0.1 per step of push.
  Body deposit = body;
  deposit.accel = 1.5;
  deposit.mass = 2.25;
  EXPECT_DOUBLE_EQ(lookahead({0, 0}, 1, deposit).x, -(1.5 / 2.25 * 0.1) * 0.1 * 1.75);
}

TEST(Scripted, MovesTowardAPointAndStopsOnIt) {
  const Body body;
  EXPECT_EQ(move_toward({1, 0}, {0, 0}, body), 2);
  EXPECT_EQ(move_toward({-1, 0}, {0, 0}, body), 1);
  EXPECT_EQ(move_toward({0, -1}, {0, 0}, body), 3);
  EXPECT_EQ(move_toward({0.3, 0.9}, {0, 0}, body), 4);
  EXPECT_EQ(move_toward({0.005, 0}, {0, 0}, body), 0);  // within the dead zone
  // 0.2 ahead at 2 units/s: coasting ends 0.2625 past it, braking 0.175 past: it brakes.
  EXPECT_EQ(move_toward({0.2, 0}, {2, 0}, body), 1);
  // Coasting ends on the point: no push, although one would also end near it.
  EXPECT_EQ(move_toward({0.4625, 0}, {2, 0}, body), 0);
}

TEST(Scripted, ThrowsNamingAScenarioItHasNoPolicyFor) {
  class Unknown final : public Scenario {
   public:
    Unknown() { spec_.agents = 1, spec_.entities.resize(1); }
    std::string name() const override { return "simple_mystery_v9"; }
    const WorldSpec& world() const override { return spec_; }
    int max_cycles() const override { return 1; }
    bool continuous_actions() const override { return false; }
    int observation_size(int) const override { return 0; }
    void reset(Worlds&, int, core::Rng&) const override {}
    void observe(const Worlds&, int, float*) const override {}
    void reward(const Worlds&, int, double*) const override {}

   private:
    WorldSpec spec_;
  };
  try {
    scripted_policy(Unknown());
    FAIL() << "no throw";
  } catch (const core::Error& e) {
    EXPECT_NE(std::string(e.what()).find("simple_mystery_v9"), std::string::npos) << e.what();
  }
}

// Every scenario with its defaults and with other sizes: every action within its agent's
// choices, over whole episodes.
TEST(Scripted, EveryActionIsInRange) {
  const std::vector<std::pair<std::string, core::Json>> cases = {
      {"simple_v3", {}},
      {"simple_spread_v3", {}},
      {"simple_spread_v3", {{"N", 5}, {"num_agent_neighbors", 2}}},
      {"simple_speaker_listener_v4", {}},
      {"simple_reference_v3", {}},
      {"simple_crypto_v3", {}},
      {"simple_push_v3", {}},
      {"simple_adversary_v3", {}},
      {"simple_adversary_v3", {{"N", 4}, {"num_landmark_neighbors", 1}}},
      {"simple_tag_v3", {}},
      {"simple_tag_v3", {{"num_good", 3}, {"num_adversaries", 1}, {"num_obstacles", 0}}},
      {"simple_tag_v3", {{"num_adversaries", 0}}},
      {"simple_world_comm_v3", {}},
      {"simple_world_comm_v3", {{"num_adversaries", 0}}},
      {"simple_world_comm_v3", {{"num_adversaries", 1}, {"num_good", 4}, {"num_forests", 0}}},
      {"collect_treasure_v1", {}},
      {"collect_treasure_v1", {{"num_collectors", 2}, {"num_deposits", 3}, {"num_treasures", 1}}},
      {"simple_formation_v1", {}},
      {"simple_formation_v1", {{"N", 1}}},
      {"simple_line_v1", {}},
      {"simple_line_v1", {{"N", 1}}},
  };
  for (const auto& [name, options] : cases) {
    SCOPED_TRACE(name + " " + options.dump());
    const auto scenario = make(name, options.is_null() ? core::Json::object() : options);
    const DiscretePolicy scripted = scripted_policy(*scenario);
    long checked = 0;
    const DiscretePolicy checking = [&](const Env& env, std::span<int> actions) {
      std::fill(actions.begin(), actions.end(), -1);
      scripted(env, actions);
      for (int i = 0; i < env.num_agents(); ++i) {
        const int a = actions[static_cast<std::size_t>(i)];
        EXPECT_GE(a, 0) << scenario->agent_name(i);
        EXPECT_LT(a, env.world().discrete_actions(i)) << scenario->agent_name(i);
        ++checked;
      }
    };
    play_scenario(scenario, checking, 20, 7);
    EXPECT_GT(checked, 0);
  }
}

TEST(Scripted, TheSpeakersSayTheGoalAndTheListenersGoThere) {
  {  // simple_speaker_listener: the goal is landmark 2, at (0, −1) from the listener.
    Env env(make("simple_speaker_listener_v4"));
    const std::vector<Vec2> agents = {{0.5, 0.5}, {0, 0}}, still = {{0, 0}, {0, 0}},
                            landmarks = {{1, 0}, {-1, 0}, {0, -1}};
    const std::vector<int> goal = {2};
    StartState start;
    start.agent_pos = agents, start.agent_vel = still, start.other_pos = landmarks;
    start.ints = goal;
    env.set_state(start);
    const DiscretePolicy policy = scripted_policy(env.scenario());
    std::vector<int> actions(2);
    policy(env, actions);
    EXPECT_EQ(actions[0], 2);  // the word "2"
    EXPECT_EQ(actions[1], 0);  // nothing heard yet
    env.step(actions);
    policy(env, actions);
    EXPECT_EQ(actions[1], 3);  // −y, toward landmark 2
  }
  {  // simple_reference: agent 0 guides agent 1 to landmark 1, agent 1 guides agent 0 to 0.
    Env env(make("simple_reference_v3"));
    const std::vector<Vec2> agents = {{0, 0.5}, {0, 0}}, still = {{0, 0}, {0, 0}},
                            landmarks = {{0, 1}, {1, 0}, {-1, -1}};
    const std::vector<int> goals = {1, 0};
    StartState start;
    start.agent_pos = agents, start.agent_vel = still, start.other_pos = landmarks;
    start.ints = goals;
    env.set_state(start);
    const DiscretePolicy policy = scripted_policy(env.scenario());
    std::vector<int> actions(2);
    policy(env, actions);
    EXPECT_EQ(actions[0], 0 + 5 * 1);  // agent 0 says 1, does not move yet
    EXPECT_EQ(actions[1], 0 + 5 * 0);
    env.step(actions);
    policy(env, actions);
    EXPECT_EQ(actions[0], 4 + 5 * 1);  // +y to landmark 0 at (0, 1)
    EXPECT_EQ(actions[1], 2 + 5 * 0);  // +x to landmark 1 at (1, 0)
  }
  {  // simple_crypto: the goal is landmark 1.
    Env env(make("simple_crypto_v3"));
    const std::vector<Vec2> agents = {{0, 0}, {0, 0}, {0, 0}}, still = agents,
                            landmarks = {{0, 0}, {0, 0}};
    const std::vector<int> memory = {1, 0};  // goal, key (simple_crypto.h's memory())
    StartState start;
    start.agent_pos = agents, start.agent_vel = still, start.other_pos = landmarks;
    start.ints = memory;
    env.set_state(start);
    const DiscretePolicy policy = scripted_policy(env.scenario());
    std::vector<int> actions(3);
    policy(env, actions);
    EXPECT_EQ(actions[2], 1);  // alice says the goal
    EXPECT_EQ(actions[1], 0);  // bob has heard nothing
    EXPECT_EQ(actions[0], 0);  // eve's fixed word
    env.step(actions);
    policy(env, actions);
    EXPECT_EQ(actions[1], 1);  // bob repeats alice
  }
}

/// A team of roles scripted, the other agents random.
struct Team {
  std::set<std::string> roles;
  double margin = 0;  ///< the team's mean return per agent per episode must beat random's by this
};

struct Case {
  std::string name;
  std::vector<Team> teams;
};

/// The cases and their margins (per agent per episode of the team; about half the gaps measured
/// over 4 000 episodes, beside each).
const std::vector<Case>& cases() {
  static const std::vector<Case> all = {
      // gap measured over 4 000 episodes: scripted team vs random others − all random
      {"simple_v3", {{{"agent"}, 15}}},                                 // 32.2
      {"simple_spread_v3", {{{"agent"}, 9}}},                           // 18.8
      {"simple_speaker_listener_v4", {{{"speaker", "listener"}, 15}}},  // 31.4
      {"simple_reference_v3", {{{"agent"}, 9}}},                        // 19.8
      {"simple_crypto_v3", {{{"alice", "bob"}, 18}, {{"eve"}, 6}}},     // 36.6, 12.3
      {"simple_push_v3", {{{"agent"}, 10}, {{"adversary"}, 10}}},       // 20.8, 20.5
      {"simple_adversary_v3", {{{"agent"}, 7}, {{"adversary"}, 6}}},    // 15.5, 11.9
      {"simple_tag_v3", {{{"adversary"}, 30}, {{"agent"}, 7}}},         // 61.3, 15.0
      {"simple_world_comm_v3", {{{"leadadversary", "adversary"}, 28}, {{"agent"}, 20}}},  // 57, 42
      {"collect_treasure_v1", {{{"collector", "deposit"}, 1.7}}},                         // 3.5
      {"simple_formation_v1", {{{"agent"}, 7}}},                                          // 14.1
      {"simple_line_v1", {{{"agent"}, 8}}},                                               // 17.2
  };
  return all;
}

/// A team's mean return per agent per episode.
double team_return(const Scenario& s, const ScenarioPlayResult& r, const Team& team) {
  double sum = 0;
  int count = 0;
  for (int i = 0; i < s.agents(); ++i)
    if (team.roles.count(role(s, i))) sum += r.returns[static_cast<std::size_t>(i)], ++count;
  return sum / count;
}

TEST(Scripted, EveryTeamBeatsRandomActionsByItsMargin) {
  constexpr int kEpisodes = 300;
  for (const Case& c : cases()) {
    const auto scenario = make(c.name);
    core::Rng random_rng(11);
    const auto random = play_scenario(scenario, random_policy(random_rng), kEpisodes, 5);
    for (const Team& team : c.teams) {
      core::Rng rng(13);
      const auto scripted =
          play_scenario(scenario, team_policy(*scenario, team.roles, rng), kEpisodes, 5);
      const double ours = team_return(*scenario, scripted, team),
                   theirs = team_return(*scenario, random, team);
      EXPECT_GT(ours, theirs + team.margin)
          << c.name << " " << *team.roles.begin() << ": scripted " << ours << ", random " << theirs;
    }
  }
}

// A discrete policy played as one-hot continuous actions (one_hot_policy) moves and speaks the
// same: every scenario's scripted episodes give the same returns to the bit.
TEST(Scripted, OneHotContinuousActionsPlayTheDiscreteEpisodesToTheBit) {
  for (const auto& name : scenario_names()) {
    const auto discrete = make(name);
    core::Json options = core::Json::object();
    options["continuous_actions"] = true;
    const auto continuous = make(name, options);
    core::Rng a(7), b(7);  // the first agent's role scripted, the others random
    const std::set<std::string> first = {role(*discrete, 0)};
    const auto chosen = play_scenario(discrete, team_policy(*discrete, first, a), 40, 3);
    const auto one_hot = play_scenario(
        continuous, one_hot_policy(*continuous, team_policy(*continuous, first, b)), 40, 3);
    EXPECT_EQ(chosen.returns, one_hot.returns) << name;
    EXPECT_EQ(chosen.steps, one_hot.steps) << name;
    core::Rng c(7);
    EXPECT_THROW(play_scenario(discrete, random_continuous_policy(c), 1, 3), core::Error) << name;
    EXPECT_THROW(play_scenario(continuous, random_policy(c), 1, 3), core::Error) << name;
  }
}

}  // namespace
}  // namespace coral::envs::mpe
