// coral's broker with the robots of another platform's directory (robots/agents/broker_agent.h,
// remote_df; issue 29 part 3): two coral platforms on real sockets over the HTTP MTP. Platform J
// stands for the JADE platform: its DF holds two robot agents that answer as the thesis' JADE
// robots do (agree to any request, inform "Job is done!" a little later, refuse while busy).
#include <gtest/gtest.h>

#include <cmath>
#include <future>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "platform/df_client.h"
#include "platform/protocols/contract_net.h"
#include "platform/test_util.h"
#include "robots/agents/broker_agent.h"
#include "robots/agents/fleet_broker_agent.h"
#include "robots/agents/fleet_content.h"
#include "robots/agents/mission_content.h"
#include "robots/agents/robot_agent.h"
#include "transport/testing/http_platform.h"

namespace coral::apps {
namespace {

using namespace std::chrono_literals;
using platform::testing::eventually;
using platform::testing::LambdaAgent;
using transport::testing::HttpPlatform;

// A robot agent as the thesis' JADE robots are: registered in its platform's DF as a robot,
// agreeing to any request, informing "Job is done!" `job` later, refusing while busy.
void thesis_like_robot(platform::Platform& home, const std::string& name,
                       std::chrono::milliseconds job) {
  home.create_agent<LambdaAgent>(name, [job](platform::Agent& agent) {
    platform::DfAgentDescription d;
    d.name = agent.aid();
    platform::ServiceDescription service;
    service.name = agent.local_name();
    service.type = robots::agents::kRobotService;
    d.services = {service};
    agent.send(platform::df_register_request(agent.platform().df_aid(), d));
    auto busy = std::make_shared<bool>(false);
    agent.add_behaviour(std::make_unique<platform::LambdaCyclic>([&agent, busy,
                                                                  job](platform::Behaviour& b) {
      auto m = agent.receive(acl::MessageTemplate::match_performative(acl::Performative::kRequest));
      if (!m) return b.block();
      if (*busy) return agent.send(m->create_reply(acl::Performative::kRefuse));
      *busy = true;
      agent.send(m->create_reply(acl::Performative::kAgree));
      struct Done : platform::WakerBehaviour {
        platform::Agent& agent;
        acl::AclMessage request;
        std::shared_ptr<bool> busy;
        Done(platform::Agent& a, acl::AclMessage r, std::shared_ptr<bool> b,
             std::chrono::milliseconds after)
            : WakerBehaviour(after), agent(a), request(std::move(r)), busy(std::move(b)) {}
        void on_wake() override {
          auto inform = request.create_reply(acl::Performative::kInform);
          inform.content = "Job is done!";
          *busy = false;
          agent.send(std::move(inform));
        }
      };
      agent.add_behaviour(std::make_unique<Done>(agent, *m, busy, job));
    }));
  });
}

// A fleet robot as tools/jade/CnpResponder.java is one: registered in its platform's DF as a robot
// speaking fipa-contract-net at (x, y); proposes its distance to each goal of a cfp, and informs
// `job` after an acceptance.
void contract_net_robot(platform::Platform& home, const std::string& name, double x, double y,
                        std::chrono::milliseconds job) {
  home.create_agent<LambdaAgent>(name, [x, y, job](platform::Agent& agent) {
    auto d = robots::agents::robot_service_description(agent.local_name(), 0,
                                                       platform::kFipaContractNet);
    d.name = agent.aid();
    agent.send(platform::df_register_request(agent.platform().df_aid(), d));
    agent.add_behaviour(std::make_unique<platform::LambdaCyclic>([&agent, x, y,
                                                                  job](platform::Behaviour& b) {
      auto m = agent.receive(acl::MessageTemplate::match_protocol(platform::kFipaContractNet));
      if (!m) return b.block();
      if (m->performative == acl::Performative::kCfp) {
        std::vector<robots::agents::GoalCost> costs;
        for (const auto& g : robots::agents::parse_cfp(*m))
          costs.push_back({g.id, std::hypot(g.x - x, g.y - y)});
        auto propose = m->create_reply(acl::Performative::kPropose);
        propose.content = robots::agents::costs_content(costs);
        return agent.send(std::move(propose));
      }
      if (m->performative != acl::Performative::kAcceptProposal) return;
      struct Done : platform::WakerBehaviour {
        platform::Agent& agent;
        acl::AclMessage accept;
        Done(platform::Agent& a, acl::AclMessage m, std::chrono::milliseconds after)
            : WakerBehaviour(after), agent(a), accept(std::move(m)) {}
        void on_wake() override {
          auto inform = accept.create_reply(acl::Performative::kInform);
          inform.content = robots::agents::goal_done_content(robots::agents::parse_accept(accept));
          agent.send(std::move(inform));
        }
      };
      agent.add_behaviour(std::make_unique<Done>(agent, *m, job));
    }));
  });
}

struct Timeline {
  std::mutex mutex;
  std::vector<std::string> lines;
  void add(const std::string& line) {
    std::lock_guard lock(mutex);
    lines.push_back(line);
  }
  int count(const std::string& text) {
    std::lock_guard lock(mutex);
    int n = 0;
    for (const auto& l : lines) n += l.find(text) != std::string::npos;
    return n;
  }
};

// The broker `B` of `config` started on `p`; the future holds the mission's outcome.
template <class B, class Config>
std::future<robots::agents::MissionOutcome> start_broker(platform::Platform& p, Config config) {
  auto ended = std::make_shared<std::promise<robots::agents::MissionOutcome>>();
  p.create_agent<B>("broker", std::move(config),
                    [ended](const robots::agents::MissionOutcome& o) { ended->set_value(o); });
  return ended->get_future();
}

std::size_t brokers_in(platform::Platform& p) {
  platform::DfAgentDescription tpl;
  platform::ServiceDescription service;
  service.type = robots::agents::kBrokerService;
  tpl.services = {service};
  return p.df().search(tpl, {}).size();
}

TEST(RemoteBroker, RunsTheMissionWithTheRobotsOfAnotherPlatformsDirectory) {
  Timeline timeline;  // before the platforms: their agents write to it
  HttpPlatform jade("J"), coral("coral");
  thesis_like_robot(jade.platform, "r1", 200ms);
  thesis_like_robot(jade.platform, "r2", 300ms);
  robots::agents::BrokerConfig config;
  config.remote_df = acl::AgentId("df@J", {jade.endpoint.url()});
  config.search_deadline = 10s;
  config.on_event = [&timeline](const std::string& line) { timeline.add(line); };
  auto future = start_broker<robots::agents::BrokerAgent>(coral.platform, config);
  ASSERT_EQ(future.wait_for(20s), std::future_status::ready);
  const auto outcome = future.get();
  EXPECT_TRUE(outcome.success) << outcome.detail;
  EXPECT_EQ(outcome.robots, (std::vector<std::string>{"r1@J", "r2@J"}));
  EXPECT_EQ(timeline.count("found 2 robots in df@J: r1@J, r2@J"), 1);
  EXPECT_EQ(timeline.count("registered with df@J"), 1);
  for (const char* task : {"landmarks: ", "stations: "}) {
    for (const char* robot : {"r1@J", "r2@J"}) {
      EXPECT_EQ(timeline.count(std::string(task) + robot + " agree"), 1) << task << robot;
      EXPECT_EQ(timeline.count(std::string(task) + robot + " inform Job is done!"), 1);
    }
  }
  // The end is reported once the broker has left J's directory.
  EXPECT_EQ(brokers_in(jade.platform), 0u);
}

TEST(RemoteBroker, TheFleetBrokerAllocatesByContractNetToTheRobotsOfAnotherPlatformsDirectory) {
  Timeline timeline;
  HttpPlatform jade("J"), coral("coral");
  // Three robots for two goals: the two nearest win, at the least total distance.
  contract_net_robot(jade.platform, "r1", 0, 0, 200ms);
  contract_net_robot(jade.platform, "r2", 100, 0, 200ms);
  contract_net_robot(jade.platform, "r3", 500, 500, 200ms);
  robots::agents::FleetBrokerConfig config;
  config.goals = {{0, 90, 0}, {1, 10, 0}};
  config.robots = 3;
  config.remote_df = acl::AgentId("df@J", {jade.endpoint.url()});
  config.on_event = [&timeline](const std::string& line) { timeline.add(line); };
  std::vector<robots::agents::AllocationRound> rounds;  // written on the broker's thread
  std::mutex rounds_mutex;
  config.on_round = [&](const robots::agents::AllocationRound& r) {
    std::lock_guard lock(rounds_mutex);
    rounds.push_back(r);
  };
  auto future = start_broker<robots::agents::FleetBrokerAgent>(coral.platform, config);
  ASSERT_EQ(future.wait_for(20s), std::future_status::ready);
  const auto outcome = future.get();
  EXPECT_TRUE(outcome.success) << outcome.detail;
  EXPECT_EQ(outcome.detail, "every goal reached: 2 goals, 1 allocation round");
  std::lock_guard lock(rounds_mutex);
  ASSERT_EQ(rounds.size(), 1u);
  EXPECT_EQ(rounds[0].proposed.size(), 3u);
  ASSERT_EQ(rounds[0].awards.size(), 2u);
  for (const auto& award : rounds[0].awards) {
    EXPECT_EQ(award.goal, award.robot == "r1" ? 1 : 0) << award.robot;
    EXPECT_NE(award.robot, "r3");
    EXPECT_DOUBLE_EQ(award.cost, 10.0);
  }
  EXPECT_EQ(timeline.count("registered with df@J"), 1);
  EXPECT_EQ(brokers_in(jade.platform), 0u);
}

TEST(RemoteBroker, StaysRegisteredWhileItWaitsAndFailsWhenTooFewRobotsCome) {
  Timeline timeline;
  HttpPlatform jade("J"), coral("coral");
  thesis_like_robot(jade.platform, "r1", 200ms);
  robots::agents::BrokerConfig config;
  config.remote_df = acl::AgentId("df@J", {jade.endpoint.url()});
  config.search_deadline = 1500ms;
  config.on_event = [&timeline](const std::string& line) { timeline.add(line); };
  auto future = start_broker<robots::agents::BrokerAgent>(coral.platform, config);
  EXPECT_TRUE(eventually([&] { return brokers_in(jade.platform) == 1; }, 10s));
  ASSERT_EQ(future.wait_for(20s), std::future_status::ready);
  const auto outcome = future.get();
  EXPECT_FALSE(outcome.success);
  EXPECT_EQ(outcome.detail, "found 1 of 2 robots in df@J within 1.5 s");
  EXPECT_EQ(brokers_in(jade.platform), 0u);
}

TEST(RemoteBroker, AnUnreachableDirectoryEndsTheMissionAtItsSearchDeadline) {
  Timeline timeline;
  HttpPlatform coral("coral");
  robots::agents::BrokerConfig config;
  config.remote_df = acl::AgentId(
      "df@J", {"http://127.0.0.1:" + std::to_string(transport::testing::free_port()) + "/acc"});
  config.search_deadline = 1s;
  config.on_event = [&timeline](const std::string& line) { timeline.add(line); };
  auto future = start_broker<robots::agents::BrokerAgent>(coral.platform, config);
  ASSERT_EQ(future.wait_for(30s), std::future_status::ready);
  const auto outcome = future.get();
  EXPECT_FALSE(outcome.success);
  EXPECT_EQ(outcome.detail, "found 0 of 2 robots in df@J within 1 s");
  EXPECT_GE(timeline.count("df@J cannot be reached"), 1);
}

}  // namespace
}  // namespace coral::apps
