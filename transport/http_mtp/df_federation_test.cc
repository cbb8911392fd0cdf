// DF federation over the HTTP MTP (platform/df_federation.h, issue 29 part 4): coral platforms
// on real sockets whose DFs hold each other as fipa-df, searched with :max-depth.
#include "platform/df_federation.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <deque>
#include <string>
#include <vector>

#include "platform/df_client.h"
#include "platform/test_util.h"
#include "transport/testing/http_platform.h"
#include "transport/testing/mosquitto_broker.h"

namespace coral::transport::http_mtp {
namespace {

using namespace std::chrono_literals;
using platform::testing::collect_into;
using platform::testing::Inbox;
using platform::testing::LambdaAgent;
using testing::HttpPlatform;

acl::AgentId df_of(HttpPlatform& p) {
  return acl::AgentId("df@" + p.platform.name(), {p.endpoint.url()});
}

// `robot` registered in `p`'s own directory as a robot service.
void register_robot(HttpPlatform& p, const std::string& robot) {
  platform::DfAgentDescription d;
  d.name = acl::AgentId(robot + "@" + p.platform.name(), {p.endpoint.url()});
  platform::ServiceDescription service;
  service.name = robot;
  service.type = "robot";
  d.services = {service};
  p.platform.df().register_agent(d);
}

// `from`'s DF passes searches on to `to`'s.
void federate(HttpPlatform& from, HttpPlatform& to) {
  from.platform.df().register_agent(platform::df_description(df_of(to)));
}

struct Answer {
  acl::Performative performative;
  std::vector<std::string> names;
  std::string content;
  std::chrono::steady_clock::duration took;
};

// A search of `p`'s DF for robots over ACL, by an agent of another platform `asker`.
Answer search(HttpPlatform& asker, HttpPlatform& p, platform::SearchConstraints constraints,
              std::chrono::milliseconds reply_by = 0ms) {
  static int n = 0;
  static std::deque<Inbox> inboxes;  // outlive the agents, which stay on their platforms
  Inbox& inbox = inboxes.emplace_back();
  const std::string name = "asker" + std::to_string(++n);
  auto agent = asker.platform.create_agent<LambdaAgent>(name, collect_into(inbox));
  platform::DfAgentDescription tpl;
  platform::ServiceDescription service;
  service.type = "robot";
  tpl.services = {service};
  auto request = platform::df_search_request(df_of(p), tpl, constraints);
  request.sender = agent->aid();
  if (reply_by.count() > 0) request.reply_by = acl::DateTime::relative(reply_by);
  const auto start = std::chrono::steady_clock::now();
  asker.platform.send(request);
  EXPECT_TRUE(inbox.wait_for(1, 20s));
  Answer a{acl::Performative::kNotUnderstood, {}, "", std::chrono::steady_clock::now() - start};
  const auto messages = inbox.messages();
  if (messages.empty()) return a;
  a.performative = messages[0].performative;
  a.content = messages[0].content;
  if (a.performative == acl::Performative::kInform) {
    for (const auto& d : platform::df_search_result(messages[0])) a.names.push_back(d.name.name);
    std::sort(a.names.begin(), a.names.end());
  }
  asker.platform.kill_agent(name);
  return a;
}

platform::SearchConstraints depth(int d, std::optional<int> max_results = std::nullopt) {
  platform::SearchConstraints c;
  c.max_depth = d;
  c.max_results = max_results;
  return c;
}

TEST(DfFederation, ASearchWithMaxDepthReachesTheFederatedDirectory) {
  HttpPlatform a("A"), b("B"), asker("Q");
  register_robot(a, "r1");
  register_robot(b, "r2");
  federate(a, b);
  EXPECT_EQ(search(asker, a, depth(0)).names, std::vector<std::string>{"r1@A"});
  EXPECT_EQ(search(asker, a, {}).names, std::vector<std::string>{"r1@A"});
  EXPECT_EQ(search(asker, a, depth(1)).names, (std::vector<std::string>{"r1@A", "r2@B"}));
  // Not federated the other way: B's DF answers for itself.
  EXPECT_EQ(search(asker, b, depth(1)).names, std::vector<std::string>{"r2@B"});
  // max-results counts the whole answer: the local one first.
  EXPECT_EQ(search(asker, a, depth(1, 1)).names, std::vector<std::string>{"r1@A"});
}

TEST(DfFederation, TwoDirectoriesFederatedBothWaysAnswerEachAgentOnceAndEndTheLoop) {
  HttpPlatform a("A"), b("B"), c("C"), asker("Q");
  register_robot(a, "r1");
  register_robot(b, "r2");
  register_robot(c, "r3");
  federate(a, b);
  federate(b, a);
  federate(b, c);
  // A → B → {A (already served: failure), C}: each robot once, and well before the timeout.
  const auto answer = search(asker, a, depth(3));
  EXPECT_EQ(answer.performative, acl::Performative::kInform) << answer.content;
  EXPECT_EQ(answer.names, (std::vector<std::string>{"r1@A", "r2@B", "r3@C"}));
  EXPECT_LT(answer.took, platform::kFederationTimeout);
}

TEST(DfFederation, ASearchIdServedBeforeIsAFailureNamingIt) {
  HttpPlatform a("A"), asker("Q");
  register_robot(a, "r1");
  platform::SearchConstraints c;
  c.search_id = "s-1";
  EXPECT_EQ(search(asker, a, c).names, std::vector<std::string>{"r1@A"});
  const auto again = search(asker, a, c);
  EXPECT_EQ(again.performative, acl::Performative::kFailure);
  EXPECT_NE(again.content.find("search-id already served"), std::string::npos) << again.content;
}

TEST(DfFederation, AFederatedDirectoryThatCannotBeReachedAddsNothing) {
  HttpPlatform a("A"), asker("Q");
  register_robot(a, "r1");
  const acl::AgentId gone("df@Gone",
                          {"http://127.0.0.1:" + std::to_string(testing::free_port()) + "/acc"});
  a.platform.df().register_agent(platform::df_description(gone));
  const auto answer = search(asker, a, depth(1), 2000ms);
  EXPECT_EQ(answer.performative, acl::Performative::kInform) << answer.content;
  EXPECT_EQ(answer.names, std::vector<std::string>{"r1@A"});
  // A DF that is silent would be waited for until the reply-by (less a margin), not longer.
  EXPECT_LT(answer.took, 2000ms);
}

}  // namespace
}  // namespace coral::transport::http_mtp
