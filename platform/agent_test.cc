// Agents, containers, the MTS and the AMS's typed API.

#include <atomic>

#include <gtest/gtest.h>

#include "acl/sl_expression.h"
#include "platform/platform.h"
#include "platform/test_util.h"

namespace coral::platform {
namespace {

using acl::AclMessage;
using acl::Performative;
using testing::Counter;
using testing::Inbox;
using testing::LambdaAgent;

AclMessage message_to(const acl::AgentId& receiver, Performative p, std::string content = "") {
  AclMessage m(p);
  m.receivers = {receiver};
  m.content = std::move(content);
  return m;
}

TEST(Agent, SetupRunsAndMessagesArrive) {
  Inbox inbox;
  Platform platform(testing::options("test", 2));
  auto receiver = platform.create_agent<LambdaAgent>("receiver", testing::collect_into(inbox));
  EXPECT_EQ(receiver->aid().name, "receiver@test");
  auto sender = platform.create_agent<LambdaAgent>("sender", [](Agent& a) {
    a.send(message_to(a.platform().make_aid("receiver"), Performative::kInform, "hello"));
  });
  ASSERT_TRUE(inbox.wait_for(1));
  auto got = inbox.messages().at(0);
  EXPECT_EQ(got.content, "hello");
  ASSERT_TRUE(got.sender);
  EXPECT_EQ(got.sender->name, "sender@test");
  EXPECT_TRUE(receiver->wait_for_state(AgentState::kWaiting, std::chrono::seconds(5)));
}

TEST(Platform, ARemovedMessageObserverIsNotCalledAgain) {
  Inbox inbox;
  Platform platform(testing::options("test", 2));
  auto receiver = platform.create_agent<LambdaAgent>("receiver", testing::collect_into(inbox));
  std::atomic<int> first{0}, second{0};
  const auto a = platform.add_message_observer([&](const AclMessage&) { ++first; });
  platform.add_message_observer([&](const AclMessage&) { ++second; });
  platform.send(message_to(receiver->aid(), Performative::kInform, "one"));
  platform.remove_message_observer(a);
  platform.send(message_to(receiver->aid(), Performative::kInform, "two"));
  ASSERT_TRUE(inbox.wait_for(2));
  EXPECT_EQ(first.load(), 1);
  EXPECT_EQ(second.load(), 2);
  platform.remove_message_observer(a);  // again: ignored
}

TEST(Agent, NamesAreUnique) {
  Platform platform(testing::options("test", 1));
  platform.create_agent<LambdaAgent>("a", nullptr);
  EXPECT_THROW(platform.create_agent<LambdaAgent>("a", nullptr), core::Error);
  EXPECT_THROW(platform.create_agent<LambdaAgent>("ams", nullptr), core::Error);
  EXPECT_THROW(platform.create_agent<LambdaAgent>("bad name", nullptr), core::Error);
  EXPECT_THROW(platform.create_agent<LambdaAgent>("x@y", nullptr), core::Error);
}

TEST(Agent, ReceiveMatchesTemplatesAndLeavesTheRest) {
  Inbox informs;
  Counter all_sent;
  Counter checked;
  Platform platform(testing::options("test", 2));
  auto agent = platform.create_agent<LambdaAgent>("picky", [&](Agent& a) {
    a.add_behaviour(std::make_unique<LambdaCyclic>([&, &a = a](Behaviour& self) {
      auto m = a.receive(acl::MessageTemplate::match_performative(Performative::kInform) &&
                         acl::MessageTemplate::match_conversation_id("keep"));
      if (!m) {
        self.block();
        return;
      }
      informs.push(*m);
    }));
  });
  auto id = agent->aid();
  platform.create_agent<LambdaAgent>("talker", [&, id](Agent& a) {
    AclMessage other = message_to(id, Performative::kAgree);
    other.conversation_id = "keep";
    a.send(other);
    AclMessage wrong = message_to(id, Performative::kInform);
    wrong.conversation_id = "drop";
    a.send(wrong);
    AclMessage right = message_to(id, Performative::kInform, "yes");
    right.conversation_id = "keep";
    a.send(right);
    all_sent.add();
  });
  ASSERT_TRUE(informs.wait_for(1));
  ASSERT_TRUE(all_sent.wait_for(1));
  EXPECT_EQ(informs.messages().at(0).content, "yes");
  // The two messages that did not match stay queued.
  agent->post([&] {
    EXPECT_EQ(agent->queue_size(), 2u);
    checked.add();
  });
  EXPECT_TRUE(checked.wait_for(1));
}

TEST(Agent, UnknownReceiverGetsTheAmsFailure) {
  Inbox inbox;
  Platform platform(testing::options("test", 2));
  auto sender = platform.create_agent<LambdaAgent>("lonely", [&](Agent& a) {
    testing::collect_into(inbox)(a);
    AclMessage m = message_to(acl::AgentId("nobody@test"), Performative::kRequest, "hi");
    m.conversation_id = "c9";
    m.reply_with = "r9";
    m.protocol = "fipa-request";
    a.send(m);
  });
  ASSERT_TRUE(inbox.wait_for(1));
  AclMessage failure = inbox.messages().at(0);
  EXPECT_EQ(failure.performative, Performative::kFailure);
  EXPECT_EQ(failure.sender->name, "ams@test");
  EXPECT_EQ(failure.conversation_id, "c9");
  EXPECT_EQ(failure.in_reply_to, "r9");
  EXPECT_EQ(failure.ontology, "FIPA-Agent-Management");
  EXPECT_EQ(failure.language, "fipa-sl");
  auto content = acl::parse_sl(failure.content);
  ASSERT_EQ(content.items.size(), 2u);
  EXPECT_EQ(content.items[0].head(), "action");
  EXPECT_EQ(acl::agent_id_from_sl(content.items[0].items[1]).name, "lonely@test");
  EXPECT_EQ(content.items[0].items[2].head(), "aclmessage");
  EXPECT_EQ(content.items[1].head(), "mts-error");
  EXPECT_EQ(acl::agent_id_from_sl(content.items[1].items[1]).name, "nobody@test");
  EXPECT_EQ(content.items[1].items[2].head(), "internal-error");
  EXPECT_NE(content.items[1].items[2].items[1].text.find("nobody@test"), std::string::npos);
}

TEST(Agent, LifeCycleSuspendResumeDelete) {
  Inbox inbox;
  Counter taken_down;
  Platform platform(testing::options("test", 2));
  auto agent = platform.create_agent<LambdaAgent>("cycler", testing::collect_into(inbox),
                                                  [&](Agent&) { taken_down.add(); });
  ASSERT_TRUE(agent->wait_for_state(AgentState::kWaiting, std::chrono::seconds(5)));
  ASSERT_TRUE(platform.suspend_agent("cycler"));
  ASSERT_TRUE(agent->wait_for_state(AgentState::kSuspended, std::chrono::seconds(5)));
  auto described = platform.search_agents(std::string("cycler@test"));
  ASSERT_EQ(described.size(), 1u);
  EXPECT_EQ(described[0].state, AgentState::kSuspended);
  platform.send(message_to(agent->aid(), Performative::kInform, "while suspended"));
  // A suspended agent queues messages but handles none.
  EXPECT_FALSE(inbox.wait_for(1, std::chrono::milliseconds(50)));
  EXPECT_EQ(agent->queue_size(), 1u);
  ASSERT_TRUE(platform.resume_agent("cycler"));
  ASSERT_TRUE(inbox.wait_for(1));
  EXPECT_EQ(inbox.messages()[0].content, "while suspended");
  ASSERT_TRUE(platform.kill_agent("cycler"));
  ASSERT_TRUE(agent->wait_for_state(AgentState::kDeleted, std::chrono::seconds(5)));
  EXPECT_EQ(taken_down.value(), 1);
  EXPECT_EQ(platform.find_agent("cycler"), nullptr);
  EXPECT_FALSE(platform.kill_agent("cycler"));
}

TEST(Agent, DescriptionAndAgentTypes) {
  Counter started;
  Platform platform(testing::options("desc", 1, {"http://localhost:7778/acc"}));
  PlatformDescription d = platform.description();
  EXPECT_EQ(d.name, "desc");
  EXPECT_EQ(d.agent_count, 2u);  // ams and df
  EXPECT_EQ(platform.ams_aid().addresses.at(0), "http://localhost:7778/acc");
  platform.register_agent_type(
      "counter", [&] { return std::make_shared<LambdaAgent>([&](Agent&) { started.add(); }); });
  platform.create_agent_of_type("c1", "counter");
  EXPECT_TRUE(started.wait_for(1));
  EXPECT_THROW(platform.create_agent_of_type("c2", "nope"), core::Error);
  Container& robots = platform.create_container("robots", {1});
  robots.create_agent<LambdaAgent>("r1", [&](Agent&) { started.add(); });
  EXPECT_TRUE(started.wait_for(2));
  EXPECT_EQ(platform.find_agent("r1")->container().name(), "robots");
  EXPECT_THROW(platform.create_container("robots"), core::Error);
}

// Each of N agents sends one message to the next; every message must arrive.
TEST(Agent, TenThousandAgentsExchangeMessages) {
  Counter received;
  Counter ready;
  Platform platform(testing::options("big", 2));
  const int n = 10000;
  std::vector<std::shared_ptr<Agent>> agents;
  agents.reserve(n);
  for (int i = 0; i < n; ++i) {
    agents.push_back(platform.create_agent<LambdaAgent>("a" + std::to_string(i), [&, i](Agent& a) {
      a.add_behaviour(std::make_unique<LambdaCyclic>([&, &a = a, i](Behaviour& self) {
        if (auto m = a.receive()) {
          EXPECT_EQ(m->content, std::to_string((i + n - 1) % n));
          received.add();
          return;
        }
        self.block();
      }));
      ready.add();
    }));
  }
  ASSERT_TRUE(ready.wait_for(n, std::chrono::seconds(30)));
  for (int i = 0; i < n; ++i) {
    agents[i]->post([&, i] {
      agents[i]->send(message_to(platform.make_aid("a" + std::to_string((i + 1) % n)),
                                 Performative::kInform, std::to_string(i)));
    });
  }
  ASSERT_TRUE(received.wait_for(n, std::chrono::seconds(30)));
  EXPECT_EQ(received.value(), n);
  EXPECT_EQ(platform.main_container().agent_count(), static_cast<size_t>(n) + 2);
}

}  // namespace
}  // namespace coral::platform
