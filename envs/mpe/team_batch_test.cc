// TeamBatch (team_batch.h): the learners' interface over some roles while an opponent plays the
// others. It conforms (rl/batch_conformance.h); its learners' numbers are an Env's, stepped with
// the same seeds and the same joint actions (discrete and continuous); bad roles and actions are
// named.

#include "envs/mpe/team_batch.h"

#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/json.h"
#include "envs/mpe/registry.h"
#include "envs/mpe/scripted.h"
#include "rl/batch_conformance.h"

namespace coral::envs::mpe {
namespace {

std::shared_ptr<const Scenario> tag(bool continuous) {
  core::Json options = core::Json::object();
  options["continuous_actions"] = continuous;
  options["num_good"] = 2;
  return make_scenario("simple_tag_v3", options);
}

Opponent scripted_opponent(const std::shared_ptr<const Scenario>& scenario) {
  return {[scenario] { return scripted_policy(*scenario); }, {}};
}

TEST(TeamBatch, ConformsToTheLearnersInterface) {
  for (const bool continuous : {false, true}) {
    SCOPED_TRACE(continuous ? "continuous" : "discrete");
    const auto scenario = tag(continuous);
    rl::check_batch_conformance([&](std::uint64_t seed, int envs, int) {
      return std::make_unique<TeamBatch>(scenario, std::set<std::string>{"adversary"},
                                         scripted_opponent(scenario), envs, seed);
    });
    TeamBatch prey(scenario, {"agent"}, scripted_opponent(scenario), 2, 0);
    ASSERT_EQ(prey.spec().groups.size(), 1u);
    EXPECT_EQ(prey.spec().groups[0].name, "agent");
    EXPECT_EQ(prey.spec().groups[0].team, 0);
    EXPECT_EQ(prey.spec().groups[0].agents, (std::vector<int>{0, 1}));
    EXPECT_EQ(prey.learners(), (std::vector<int>{3, 4}));
    EXPECT_EQ(prey.spec().state_size, scenario->observation_total());
  }
}

// Learners that always take action `mine` (continuous: the numbers `mine`), opponents that never
// move, against an Env reset from the batch's seeds with the same joint actions.
TEST(TeamBatch, TheLearnersNumbersAreAnEnvsWithTheSameActions) {
  for (const bool continuous : {false, true}) {
    SCOPED_TRACE(continuous ? "continuous" : "discrete");
    const auto scenario = tag(continuous);
    const Opponent still{[] { return noop_policy(); },
                         [] {
                           return ContinuousPolicy([](const Env&, std::span<float> actions) {
                             std::fill(actions.begin(), actions.end(), 0.0f);
                           });
                         }};
    const int envs = 2;
    TeamBatch batch(scenario, {"agent"}, still, envs, 9);
    const rl::BatchSpec& spec = batch.spec();
    rl::BatchBuffers out(spec);
    batch.reset(out.observations);
    std::vector<int> chosen(static_cast<std::size_t>(envs * spec.agents), 2);
    std::vector<float> numbers(static_cast<std::size_t>(envs * spec.action_total()), 0.0f);
    for (std::size_t k = 0; k < numbers.size(); k += 5) numbers[k + 3] = 0.7f;  // +x
    std::vector<Env> reference;
    std::vector<core::Rng> seeds;
    for (int e = 0; e < envs; ++e) {
      reference.emplace_back(scenario);
      seeds.push_back(core::Rng::stream(9, "mpe.team", static_cast<std::uint64_t>(e)));
      reference.back().reset(seeds.back().next());
    }
    std::vector<int> joint(5, 0);
    std::vector<float> joint_numbers(25, 0.0f);
    for (const int i : {3, 4}) {
      joint[static_cast<std::size_t>(i)] = 2;
      joint_numbers[static_cast<std::size_t>(5 * i + 3)] = 0.7f;
    }
    std::vector<float> all(static_cast<std::size_t>(scenario->observation_total()));
    for (int t = 0; t < 60; ++t) {  // past two episode ends
      if (continuous) {
        batch.step_continuous(numbers, out.output());
      } else {
        batch.step(chosen, out.output());
      }
      for (int e = 0; e < envs; ++e) {
        Env& env = reference[static_cast<std::size_t>(e)];
        if (continuous) {
          env.step_continuous(joint_numbers);
        } else {
          env.step(joint);
        }
        for (int j = 0; j < 2; ++j)
          EXPECT_EQ(out.rewards[static_cast<std::size_t>(e * 2 + j)],
                    env.rewards()[static_cast<std::size_t>(3 + j)]);
        EXPECT_EQ(out.truncations[static_cast<std::size_t>(e * 2)], env.truncated() ? 1 : 0);
        if (env.done()) {
          env.observe_all(all);
          EXPECT_EQ(out.final_states[static_cast<std::size_t>(e) * all.size()], all[0]);
          env.reset(seeds[static_cast<std::size_t>(e)].next());
        }
        env.observe_all(all);
        const auto mine = static_cast<std::size_t>(scenario->observation_offset(3));
        const std::vector<float> expected(all.begin() + static_cast<std::ptrdiff_t>(mine),
                                          all.end());
        const std::vector<float> got(out.observations.begin() + e * spec.observation_total(),
                                     out.observations.begin() + (e + 1) * spec.observation_total());
        EXPECT_EQ(got, expected) << "t " << t << ", environment " << e;
      }
    }
  }
}

TEST(TeamBatch, BadRolesAndActionsAreNamed) {
  const auto scenario = tag(false);
  auto message = [&](const std::set<std::string>& learning) {
    try {
      TeamBatch batch(scenario, learning, scripted_opponent(scenario), 1, 0);
    } catch (const core::Error& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_NE(message({"prey"}).find("no role prey"), std::string::npos) << message({"prey"});
  EXPECT_NE(message({"adversary", "agent"}).find("2 of"), std::string::npos);
  EXPECT_NE(message({}).find("0 of"), std::string::npos);
  TeamBatch batch(scenario, {"adversary"}, scripted_opponent(scenario), 2, 0);
  rl::BatchBuffers out(batch.spec());
  batch.reset(out.observations);
  std::vector<int> actions(6, 1);
  actions[4] = 7;
  try {
    batch.step(actions, out.output());
    ADD_FAILURE() << "an action out of range was taken";
  } catch (const core::Error& e) {
    EXPECT_NE(std::string(e.what()).find("environment 1, adversary_1: action 7"), std::string::npos)
        << e.what();
  }
  std::vector<float> numbers(30, 0.5f);
  EXPECT_THROW(batch.step_continuous(numbers, out.output()), core::Error);
}

}  // namespace
}  // namespace coral::envs::mpe
