// The fleet (issue 16): the Contract Net's contents; the broker's allocation against brute force
// on hand-made cost tables, with robots that refuse or never answer left out (real agents and
// ACL messages on a platform in virtual time); and whole missions with the shared goal-assigned
// policy (data/policies/fleet_assigned.json): a killed robot's goal taken over, and 64 robots on
// 64 goals without a contact.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <optional>

#include "core/assignment.h"
#include "core/error.h"
#include "platform/platform.h"
#include "platform/protocols/contract_net.h"
#include "platform/protocols/request_responder.h"
#include "platform/test_util.h"
#include "policy/policy_file.h"
#include "robots/agents/fleet_broker_agent.h"
#include "robots/agents/fleet_content.h"
#include "robots/agents/mission.h"
#include "robots/agents/mission_content.h"
#include "robots/agents/mission_test_util.h"
#include "robots/agents/robot_agent.h"

namespace coral::robots::agents {
namespace {

using acl::AclMessage;
using acl::Performative;
using platform::testing::LambdaAgent;

TEST(FleetContent, RoundTripsAndNamedErrors) {
  const std::vector<FleetGoal> goals = {{0, 120, 40}, {3, 10.5, 399}};
  AclMessage cfp(Performative::kCfp);
  cfp.content = cfp_content(goals);
  EXPECT_EQ(cfp.content,
            "((reach :goals (sequence (goal :id 0 :x 120 :y 40) (goal :id 3 :x 10.5 :y 399))))");
  EXPECT_EQ(parse_cfp(cfp), goals);
  AclMessage propose(Performative::kPropose);
  propose.content = costs_content({{0, 95.25}, {3, 1e-3}});
  const auto costs = parse_costs(propose);
  ASSERT_EQ(costs.size(), 2u);
  EXPECT_EQ(costs[1].goal, 3);
  EXPECT_DOUBLE_EQ(costs[0].value, 95.25);
  AclMessage accept(Performative::kAcceptProposal);
  accept.content = accept_content(goals[1]);
  EXPECT_EQ(parse_accept(accept), goals[1]);
  AclMessage inform(Performative::kInform);
  inform.content = goal_done_content(goals[1]);
  EXPECT_EQ(parse_goal_result(inform), goals[1]);
  AclMessage failure(Performative::kFailure);
  failure.content = goal_failure_content(goals[0], "collision", "hit robot3");
  EXPECT_EQ(parse_goal_result(failure), goals[0]);

  auto error = [](auto parse, const std::string& content) {
    AclMessage m(Performative::kCfp);
    m.content = content;
    try {
      parse(m);
    } catch (const platform::NotUnderstood& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  auto cfp_error = [&](const std::string& c) { return error(parse_cfp, c); };
  EXPECT_NE(cfp_error("((reach :goals (sequence (goal :id 0 :x 1 :y").find("not SL"),
            std::string::npos);
  EXPECT_NE(cfp_error("((navigate :task landmarks))").find("expected (reach"), std::string::npos);
  EXPECT_NE(
      cfp_error("((reach :goals (sequence (goal :id 0 :x nan :y 1))))").find("cfp: goal 0 :x"),
      std::string::npos);
  EXPECT_NE(cfp_error("((reach :goals (sequence (goal :id 1 :x 1 :y 1) (goal :id 1 :x 2 :y 2))))")
                .find("goal id 1 appears twice"),
            std::string::npos);
  EXPECT_NE(cfp_error("((reach :goals (sequence)))").find("no goal"), std::string::npos);
  EXPECT_NE(cfp_error("((reach :goals (sequence (goal :id -2 :x 1 :y 1))))").find(":id"),
            std::string::npos);
  EXPECT_NE(error(parse_costs, "((costs (sequence (cost :goal 0))))").find("cost 0 :value"),
            std::string::npos);
  EXPECT_NE(error(parse_accept, "((reach :goals (sequence)))").find("without :goal"),
            std::string::npos);
}

// A scripted robot: registers as a robot, answers each cfp from its row of costs (or refuses,
// or stays silent) and, accepted, informs at once that it holds the goal.
enum class Answer { kPropose, kRefuse, kSilent };
std::shared_ptr<LambdaAgent> scripted_robot(platform::Platform& platform, const std::string& name,
                                            int index, std::vector<double> costs, Answer answer,
                                            std::vector<int>& accepted, std::mutex& mutex) {
  return platform.create_agent<LambdaAgent>(name, [=, &accepted, &mutex](platform::Agent& a) {
    register_robot_service(a, index, platform::kFipaContractNet);
    a.add_behaviour(std::make_unique<platform::LambdaCyclic>(
        [=, &a, &accepted, &mutex](platform::Behaviour& b) {
          auto m = a.receive(acl::MessageTemplate::match_protocol(platform::kFipaContractNet));
          if (!m) return b.block();
          if (m->performative == Performative::kCfp) {
            if (answer == Answer::kSilent) return;
            AclMessage reply = m->create_reply(answer == Answer::kPropose ? Performative::kPropose
                                                                          : Performative::kRefuse);
            if (answer == Answer::kPropose) {
              std::vector<GoalCost> row;
              for (const auto& g : parse_cfp(*m))
                row.push_back({g.id, costs[static_cast<std::size_t>(g.id)]});
              reply.content = costs_content(row);
            } else {
              reply.content = refuse_content("busy", "scripted");
            }
            a.send(reply);
          } else if (m->performative == Performative::kAcceptProposal) {
            const FleetGoal g = parse_accept(*m);
            {
              std::lock_guard lock(mutex);
              accepted[static_cast<std::size_t>(index)] = g.id;
            }
            AclMessage done = m->create_reply(Performative::kInform);
            done.content = goal_done_content(g);
            a.send(done);
          }
        }));
  });
}

// The least total cost over every assignment of goals to distinct proposers (brute force).
double brute_force(const std::vector<std::vector<double>>& costs, const std::vector<int>& proposers,
                   int goals) {
  std::vector<int> order(proposers);
  std::sort(order.begin(), order.end());
  double best = INFINITY;
  do {
    double total = 0;
    for (int g = 0; g < goals; ++g)
      total += costs[static_cast<std::size_t>(order[static_cast<std::size_t>(g)])]
                    [static_cast<std::size_t>(g)];
    best = std::min(best, total);
  } while (std::next_permutation(order.begin(), order.end()));
  return best;
}

struct TableRun {
  MissionOutcome outcome;
  std::vector<AllocationRound> rounds;
  std::vector<int> accepted;
};

// `fleet` robots expected (0: one per row of costs).
TableRun run_table(const std::vector<std::vector<double>>& costs,
                   const std::vector<Answer>& answers, int goals, int fleet = 0) {
  platform::PlatformOptions options;
  options.clock = platform::make_clock(0);  // virtual time: a silent robot's deadline is instant
  TableRun run;
  run.accepted.assign(costs.size(), -1);
  std::mutex mutex;
  platform::testing::Counter finished;
  {
    std::optional<platform::ClockHold> hold(std::in_place, *options.clock);
    platform::Platform platform(options);
    std::vector<std::shared_ptr<LambdaAgent>> robots;
    for (std::size_t r = 0; r < costs.size(); ++r)
      robots.push_back(scripted_robot(platform, "robot" + std::to_string(r), static_cast<int>(r),
                                      costs[r], answers[r], run.accepted, mutex));
    FleetBrokerConfig config;
    config.robots = fleet > 0 ? fleet : static_cast<int>(costs.size());
    for (int g = 0; g < goals; ++g) config.goals.push_back({g, 10.0 * g, 20.0});
    config.max_empty_rounds = 0;
    config.on_round = [&](const AllocationRound& r) { run.rounds.push_back(r); };
    platform.create_agent<FleetBrokerAgent>("broker", config, [&](const MissionOutcome& o) {
      run.outcome = o;
      finished.add();
    });
    hold.reset();  // every agent is in place: virtual time may run
    EXPECT_TRUE(finished.wait_for(1, std::chrono::seconds(20)));
  }
  return run;
}

TEST(FleetBroker, TheAllocationIsTheOptimalAssignmentOfHandMadeCostTables) {
  // Rows: robots; columns: goals. Greedy (each goal to its cheapest robot in turn) would miss
  // the optimum in each.
  const std::vector<std::vector<std::vector<double>>> tables = {
      {{1, 2, 9}, {2, 9, 9}, {9, 3, 1}, {4, 4, 4}},
      {{10, 11}, {11, 30}, {12, 12}, {50, 1}, {1, 2}},
      {{4, 1, 3, 7}, {2, 0, 5, 8}, {3, 2, 2, 9}, {5, 6, 1, 2}},
  };
  for (const auto& table : tables) {
    const int goals = static_cast<int>(table[0].size());
    const auto run = run_table(table, std::vector<Answer>(table.size(), Answer::kPropose), goals);
    ASSERT_TRUE(run.outcome.success) << run.outcome.detail;
    ASSERT_EQ(run.rounds.size(), 1u);
    std::vector<int> proposers(table.size());
    std::iota(proposers.begin(), proposers.end(), 0);
    EXPECT_DOUBLE_EQ(run.rounds[0].total_cost, brute_force(table, proposers, goals));
    // Every goal went to exactly one robot, and the robots were told the goal they were awarded.
    std::vector<int> count(static_cast<std::size_t>(goals), 0);
    double total = 0;
    for (std::size_t r = 0; r < table.size(); ++r) {
      if (run.accepted[r] < 0) continue;
      ++count[static_cast<std::size_t>(run.accepted[r])];
      total += table[r][static_cast<std::size_t>(run.accepted[r])];
    }
    EXPECT_EQ(count, std::vector<int>(static_cast<std::size_t>(goals), 1));
    EXPECT_DOUBLE_EQ(total, run.rounds[0].total_cost);
  }
}

TEST(FleetBroker, RobotsThatRefuseOrNeverAnswerAreLeftOut) {
  // Robot 0 would be the cheapest for both goals, but refuses; robot 2 never answers.
  const std::vector<std::vector<double>> table = {{0, 0}, {5, 1}, {0, 0}, {1, 5}};
  const auto run =
      run_table(table, {Answer::kRefuse, Answer::kPropose, Answer::kSilent, Answer::kPropose}, 2);
  ASSERT_TRUE(run.outcome.success) << run.outcome.detail;
  ASSERT_EQ(run.rounds.size(), 1u);
  const auto& round = run.rounds[0];
  EXPECT_EQ(round.refused, std::vector<std::string>{"robot0"});
  EXPECT_EQ(round.silent, std::vector<std::string>{"robot2"});
  EXPECT_EQ(round.proposed, (std::vector<std::string>{"robot1", "robot3"}));
  EXPECT_GE(round.seconds, 5.0);  // it waited for the silent robot until the reply-by
  EXPECT_DOUBLE_EQ(round.total_cost, 2.0);
  EXPECT_EQ(run.accepted, (std::vector<int>{-1, 1, -1, 0}));
}

TEST(FleetBroker, TooFewRobotsInTheDfFailsAfterTheSearchDeadline) {
  // Three goals for a fleet of four, of which one robot ever registers: after the search limit
  // it is still fewer than the goals, and after the search deadline the mission fails.
  const auto run = run_table({{1, 2, 3}}, {Answer::kPropose}, 3, 4);
  EXPECT_FALSE(run.outcome.success);
  EXPECT_NE(
      run.outcome.detail.find("only 1 robots registered with the DF within 60 s, for 3 goals"),
      std::string::npos)
      << run.outcome.detail;
  EXPECT_TRUE(run.rounds.empty());
}

TEST(FleetBroker, MoreGoalsThanRobotsWillingFailsNamingThem) {
  const std::vector<std::vector<double>> table = {{1, 2, 3}, {1, 2, 3}, {1, 2, 3}};
  const auto run = run_table(table, {Answer::kPropose, Answer::kRefuse, Answer::kRefuse}, 3);
  EXPECT_FALSE(run.outcome.success);
  EXPECT_NE(run.outcome.detail.find("2 goals cannot be allocated"), std::string::npos)
      << run.outcome.detail;
}

// The built-in goal-assigned policy (data/policies/fleet_assigned.json).
std::shared_ptr<const policy::FleetPolicy> fleet_policy() {
  static const auto policy = std::make_shared<policy::FleetPolicy>(policy::read_fleet_policy(
      policy::read_policy_file(std::string(CORAL_DATA_DIR) + "/policies/fleet_assigned.json")));
  return policy;
}

MissionConfig fleet_mission(int robots, int goals, std::uint64_t seed) {
  MissionConfig config;
  config.robots = robots;
  config.speed = 0;  // virtual time
  config.seed = seed;
  const auto layout = draw_fleet_layout(robots, goals, seed);
  FleetTask task;
  task.goals = layout.goals;
  task.policy = fleet_policy();
  config.starts = layout.starts;
  config.fleet = task;
  return config;
}

// Every goal is held at the end by a robot alive, within the success distance.
void expect_goals_held(const MissionResult& result, const std::vector<int>& killed = {}) {
  for (std::size_t g = 0; g < result.landmarks.size(); ++g) {
    bool held = false;
    for (std::size_t r = 0; r < result.trajectories.size(); ++r) {
      if (std::find(killed.begin(), killed.end(), static_cast<int>(r)) != killed.end()) continue;
      const auto& end = result.trajectories[r].back();
      held = held || std::hypot(end.x - result.landmarks[g].x, end.y - result.landmarks[g].y) < 5;
    }
    EXPECT_TRUE(held) << "goal " << g;
  }
}

TEST(FleetMission, AKilledRobotsGoalIsTakenOverAndTheMissionSucceeds) {
  auto config = fleet_mission(6, 4, 3);
  // The robot the first round gives the farthest goal (by the optimal assignment of the travel
  // distances) is killed after a second, long before it could get there.
  std::vector<double> costs;
  for (const auto& g : config.fleet->goals)
    for (const auto& s : config.starts) costs.push_back(std::hypot(s.x - g.x, s.y - g.y));
  const auto assignment = core::solve_assignment(costs, 4, 6);
  int goal = 0;
  for (int g = 1; g < 4; ++g)
    if (costs[g * 6 + assignment.column_of_row[g]] >
        costs[goal * 6 + assignment.column_of_row[goal]])
      goal = g;
  const int victim = assignment.column_of_row[static_cast<std::size_t>(goal)];
  ASSERT_GT(costs[goal * 6 + victim], 60.0);  // more than a second's drive
  config.fleet->kills = {{victim, 1.0}};
  const auto result = Mission(config).run();
  EXPECT_TRUE(result.success) << result.outcome.detail;
  EXPECT_TRUE(result.contacts.empty());
  ASSERT_GE(result.rounds.size(), 2u);
  const auto& first = result.rounds[0];
  EXPECT_EQ(first.goals.size(), 4u);
  EXPECT_EQ(first.awards.size(), 4u);
  EXPECT_NEAR(first.total_cost, assignment.cost, 1.0);  // the camera's fixes, not the starts
  // The second round offers that goal alone to the robots left, and a spare robot takes it.
  const auto& second = result.rounds[1];
  EXPECT_EQ(second.goals, std::vector<int>{goal});
  ASSERT_EQ(second.awards.size(), 1u);
  EXPECT_NE(second.awards[0].robot, "robot" + std::to_string(victim));
  EXPECT_EQ(
      std::count(second.proposed.begin(), second.proposed.end(), "robot" + std::to_string(victim)),
      0);
  EXPECT_EQ(second.proposed.size(), 2u);  // the two spares; the three busy robots refused
  EXPECT_EQ(second.refused.size(), 3u);
  expect_goals_held(result, {victim});
  // The timeline shows the kill and the two rounds.
  int kills = 0, rounds = 0;
  for (const auto& e : result.timeline) {
    kills += e.text.find("KILLED") != std::string::npos;
    rounds += e.kind == "round";
  }
  EXPECT_EQ(kills, 1);
  EXPECT_EQ(rounds, 2);
}

TEST(FleetMission, SixtyFourRobotsOnSixtyFourGoalsInVirtualTimeWithoutAContact) {
  const auto result = Mission(fleet_mission(64, 64, 1)).run();
  EXPECT_TRUE(result.success) << result.outcome.detail;
  EXPECT_TRUE(result.contacts.empty()) << result.contacts.size() << " contacts";
  ASSERT_EQ(result.rounds.size(), 1u);
  EXPECT_EQ(result.rounds[0].awards.size(), 64u);
  expect_goals_held(result);
  std::size_t shielded = 0;
  for (const auto& s : result.robot_statistics) shielded += s.shielded;
  EXPECT_GT(shielded, 0u);  // the shield was needed, and held
}

TEST(FleetMission, ADeadRobotOnItsGoalIsNamedAndTheMissionFailsAtOnce) {
  // Robot 5 dies a second in, a few units from its goal: the robot given the goal next can come
  // no closer than the shield's clearance, reports the goal blocked, and the mission ends.
  auto config = fleet_mission(64, 60, 1);
  config.fleet->kills = {{5, 1.0}};
  const auto result = Mission(config).run();
  EXPECT_FALSE(result.success);
  EXPECT_NE(result.outcome.detail.find("goal-blocked \"robot5 stands on goal"), std::string::npos)
      << result.outcome.detail;
  EXPECT_LT(result.sim_seconds, 30.0);  // not the result deadline's 300 s
  EXPECT_TRUE(result.contacts.empty());
}

TEST(FleetMission, BadConfigurationsAreNamed) {
  const auto message = testing::mission_error;
  auto config = fleet_mission(4, 4, 1);
  config.fleet->kills = {{7, 1.0}};
  EXPECT_NE(message(config).find("kill of robot 7, the fleet has 4 robots"), std::string::npos);
  config = fleet_mission(4, 4, 1);
  config.fleet->goals.push_back({1, 1});
  EXPECT_NE(message(config).find("5 goals for 4 robots"), std::string::npos);
  config = fleet_mission(4, 4, 1);
  config.starts.pop_back();
  EXPECT_NE(message(config).find("3 starts for 4 robots"), std::string::npos) << message(config);
  EXPECT_THROW(draw_fleet_layout(64, 64, 1, 200), core::Error);
}

}  // namespace
}  // namespace coral::robots::agents
