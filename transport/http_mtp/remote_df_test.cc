// Registration with another platform's DF over the HTTP MTP (platform/remote_df.h, issue 29):
// two coral platforms on real sockets, the DF of one holding an agent of the other.
#include "platform/remote_df.h"

#include <gtest/gtest.h>

#include <atomic>
#include <deque>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "acl/message_template.h"
#include "platform/test_util.h"
#include "transport/testing/http_platform.h"
#include "transport/testing/mosquitto_broker.h"

namespace coral::transport::http_mtp {
namespace {

using namespace std::chrono_literals;
using platform::testing::collect_into;
using platform::testing::eventually;
using platform::testing::Inbox;
using platform::testing::LambdaAgent;

struct Events {
  std::mutex mutex;
  std::vector<std::string> lines;
  std::atomic<bool> finished{false};  // the registration ended (and its behaviour is gone)
  void add(const std::string& line) {
    std::lock_guard lock(mutex);
    lines.push_back(line);
  }
  std::size_t count() {
    std::lock_guard lock(mutex);
    return lines.size();
  }
  bool has(const std::string& text) {
    std::lock_guard lock(mutex);
    for (const auto& l : lines)
      if (l.find(text) != std::string::npos) return true;
    return false;
  }
};

// The agent `name` of `home`, kept registered with `df_platform`'s DF as a service of type robot.
platform::RemoteDfRegistration* registered_agent(platform::Platform& home, const std::string& name,
                                                 const std::string& df_url, Events& events) {
  platform::RemoteDfOptions options;
  options.df = acl::AgentId("df@B", {df_url});
  platform::ServiceDescription service;
  service.name = name;
  service.type = "robot";
  options.description.services = {service};
  options.check_every = 200ms;
  options.answer_timeout = 1s;
  std::atomic<platform::RemoteDfRegistration*> registration{nullptr};
  home.create_agent<LambdaAgent>(name, [&](platform::Agent& agent) {
    // Answers a request "pong" (and nothing else: the DF's answers are the registration's).
    agent.add_behaviour(std::make_unique<platform::LambdaCyclic>([&agent](platform::Behaviour& b) {
      auto m = agent.receive(acl::MessageTemplate::match_performative(acl::Performative::kRequest));
      if (!m) return b.block();
      acl::AclMessage pong = m->create_reply(acl::Performative::kInform);
      pong.content = "pong";
      agent.send(std::move(pong));
    }));
    auto behaviour = std::make_unique<platform::RemoteDfRegistration>(
        options, [&events](const std::string& line) { events.add(line); },
        [&events] { events.finished = true; });
    registration = behaviour.get();
    agent.add_behaviour(std::move(behaviour));
  });
  EXPECT_TRUE(eventually([&] { return registration.load() != nullptr; }));
  return registration.load();
}

std::optional<platform::DfAgentDescription> lookup(platform::Platform& p, const std::string& name) {
  platform::DfAgentDescription tpl;
  tpl.name = acl::AgentId(name);
  auto found = p.df().search(tpl, {});
  if (found.empty()) return std::nullopt;
  return found[0];
}

TEST(RemoteDf, RegistersReachablyReregistersAfterARestartAndDeregisters) {
  Events events;  // before the platforms: their agents write to it until they stop
  testing::HttpPlatform a("A");
  auto b = std::make_unique<testing::HttpPlatform>("B");
  const int b_port = b->endpoint.port;
  const std::string b_url = b->endpoint.url();
  auto* registration = registered_agent(a.platform, "robot1", b_url, events);
  ASSERT_TRUE(eventually([&] { return lookup(b->platform, "robot1@A").has_value(); }, 10s));
  // B's DF holds robot1 with A's ACC address: an agent of B reaches it from the search alone.
  const auto found = *lookup(b->platform, "robot1@A");
  ASSERT_EQ(found.name.addresses, std::vector<std::string>{a.endpoint.url()});
  EXPECT_EQ(found.services.at(0).type, "robot");
  static std::deque<Inbox> inboxes;  // outlive the agents, which stay on their platforms
  Inbox& inbox = inboxes.emplace_back();
  auto client = b->platform.create_agent<LambdaAgent>("client", collect_into(inbox));
  acl::AclMessage ping(acl::Performative::kRequest);
  ping.sender = client->aid();
  ping.receivers = {found.name};
  ping.content = "ping";
  b->platform.send(ping);
  ASSERT_TRUE(inbox.wait_for(1, 10s));
  EXPECT_EQ(inbox.messages()[0].content, "pong");
  EXPECT_TRUE(registration->registered());
  EXPECT_EQ(registration->registrations(), 1u);

  // B restarts on the same port with an empty DF: robot1 is registered again.
  b.reset();
  EXPECT_TRUE(eventually([&] { return events.has("df@B cannot be reached"); }, 10s));
  b = std::make_unique<testing::HttpPlatform>("B", b_port);
  ASSERT_TRUE(eventually([&] { return lookup(b->platform, "robot1@A").has_value(); }, 10s));
  EXPECT_TRUE(eventually([&] { return registration->registrations() == 2u; }));
  EXPECT_TRUE(events.has("no longer holds robot1@A"));

  // At exit: deregistered, and the behaviour ends (the agent then destroys it).
  a.platform.find_agent("robot1@A")->post([&] { registration->deregister(); });
  ASSERT_TRUE(eventually([&] { return events.finished.load(); }, 10s));
  EXPECT_FALSE(lookup(b->platform, "robot1@A").has_value());
  EXPECT_TRUE(events.has("deregistered from df@B"));
}

// A name still registered by an earlier run (its process died without deregistering) is taken
// over with modify: the DF then holds the new description.
TEST(RemoteDf, AnEarlierRegistrationOfTheNameIsModified) {
  Events events;
  testing::HttpPlatform a("A"), b("B");
  platform::DfAgentDescription stale;
  stale.name = acl::AgentId("robot1@A", {"http://127.0.0.1:1/acc"});
  b.platform.df().register_agent(stale);
  auto* registration = registered_agent(a.platform, "robot1", b.endpoint.url(), events);
  ASSERT_TRUE(eventually([&] { return registration->registered(); }, 10s));
  const auto found = *lookup(b.platform, "robot1@A");
  EXPECT_EQ(found.name.addresses, std::vector<std::string>{a.endpoint.url()});
  EXPECT_EQ(found.services.size(), 1u);
}

// A DF whose search answers are not SL: each is answered not-understood naming the problem; the
// registration stays and is looked up again.
TEST(RemoteDf, AnUnreadableSearchAnswerIsNotUnderstood) {
  Events events;
  Inbox told;  // what the DF hears back
  testing::HttpPlatform a("A"), b("B");
  b.platform.create_agent<LambdaAgent>("fakedf", [&told](platform::Agent& agent) {
    agent.add_behaviour(std::make_unique<platform::LambdaCyclic>([&](platform::Behaviour& self) {
      auto m = agent.receive();
      if (!m) return self.block();
      if (m->performative != acl::Performative::kRequest) return told.push(*m);
      acl::AclMessage answer = m->create_reply(acl::Performative::kInform);
      answer.content = m->content.find("(search") != std::string::npos ? "((result (oops" : "ok";
      agent.send(std::move(answer));
    }));
  });
  platform::RemoteDfOptions options;
  options.df = acl::AgentId("fakedf@B", {b.endpoint.url()});
  options.check_every = 100ms;
  a.platform.create_agent<LambdaAgent>("robot1", [&](platform::Agent& agent) {
    agent.add_behaviour(std::make_unique<platform::RemoteDfRegistration>(
        options, [&events](const std::string& line) { events.add(line); }));
  });
  ASSERT_TRUE(told.wait_for(2, 10s));
  const auto said = told.messages();
  EXPECT_EQ(said[0].performative, acl::Performative::kNotUnderstood);
  EXPECT_NE(said[0].content.find("unreadable search result: byte offset 9: unbalanced parentheses"),
            std::string::npos)
      << said[0].content;
  EXPECT_TRUE(events.has("fakedf@B answered a search unreadably"));
  EXPECT_TRUE(events.has("registered with fakedf@B"));
}

// A DF no one answers for: said once, never registered, nothing crashes; the platform stops.
TEST(RemoteDf, AnUnreachableDfIsSaidOnce) {
  Events events;
  testing::HttpPlatform a("A");
  testing::RefusingPort nobody;
  auto* registration = registered_agent(
      a.platform, "robot1", "http://127.0.0.1:" + std::to_string(nobody.port()) + "/acc", events);
  EXPECT_TRUE(eventually([&] { return registration->requests() >= 4; }, 10s));
  EXPECT_FALSE(registration->registered());
  std::lock_guard lock(events.mutex);
  ASSERT_EQ(events.lines.size(), 1u) << events.lines.back();
  EXPECT_NE(events.lines[0].find("df@B cannot be reached"), std::string::npos) << events.lines[0];
}

}  // namespace
}  // namespace coral::transport::http_mtp
