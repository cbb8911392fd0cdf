// AMS and DF over ACL (FIPA-Agent-Management in fipa-sl) and through the typed API.

#include <gtest/gtest.h>

#include "acl/sl_expression.h"
#include "acl/string_codec.h"
#include "core/error.h"
#include "platform/agent_management.h"
#include "platform/ams_agent.h"
#include "platform/ams_orders.h"
#include "platform/df_client.h"
#include "platform/platform.h"
#include "platform/test_util.h"

namespace coral::platform {
namespace {

using namespace std::chrono_literals;
using acl::AclMessage;
using acl::Performative;
using acl::SlExpression;
using testing::Inbox;
using testing::LambdaAgent;

DfAgentDescription robot(const std::string& name, const std::string& type,
                         const std::string& colour) {
  DfAgentDescription d;
  d.name = acl::AgentId(name);
  ServiceDescription s;
  s.name = "drive";
  s.type = type;
  s.protocols = {"fipa-request"};
  s.properties = {{"colour", colour}};
  d.services = {s};
  d.languages = {"fipa-sl"};
  return d;
}

TEST(DfDirectory, RegisterSearchModifyDeregister) {
  DfDirectory df;
  df.register_agent(robot("r1@p", "sphero", "red"));
  df.register_agent(robot("r2@p", "sphero", "blue"));
  df.register_agent(robot("c1@p", "camera", "none"));
  EXPECT_THROW(df.register_agent(robot("r1@p", "sphero", "red")), DfError);
  DfAgentDescription tpl;
  tpl.services.push_back({});
  tpl.services[0].type = "sphero";
  EXPECT_EQ(df.search(tpl).size(), 2u);
  tpl.services[0].properties = {{"colour", "blue"}};
  auto found = df.search(tpl);
  ASSERT_EQ(found.size(), 1u);
  EXPECT_EQ(found[0].name.name, "r2@p");
  SearchConstraints one;
  one.max_results = 1;
  EXPECT_EQ(df.search(DfAgentDescription{}, one).size(), 1u);
  EXPECT_EQ(df.search(DfAgentDescription{}).size(), 3u);
  df.modify(robot("r2@p", "sphero", "green"));
  EXPECT_TRUE(df.search(tpl).empty());
  df.deregister(acl::AgentId("r2@p"));
  try {
    df.deregister(acl::AgentId("r2@p"));
    FAIL();
  } catch (const DfError& e) {
    EXPECT_EQ(e.proposition(), "not-registered");
  }
  EXPECT_EQ(df.size(), 2u);
}

TEST(DfDirectory, LeasesExpire) {
  DfDirectory df;
  auto d = robot("r1@p", "sphero", "red");
  d.lease_time = acl::DateTime::relative(std::chrono::milliseconds(1000));
  df.register_agent(d);
  EXPECT_EQ(df.size(), 1u);
  EXPECT_EQ(df.expire(std::chrono::system_clock::now() + 500ms), 0u);
  EXPECT_EQ(df.expire(std::chrono::system_clock::now() + 2s), 1u);
  EXPECT_EQ(df.size(), 0u);
  df.register_agent(d);  // A lapsed name may register again.
}

TEST(DfDirectory, SubscriptionsHearOfMatchingRegistrations) {
  DfDirectory df;
  DfAgentDescription tpl;
  tpl.services.push_back({});
  tpl.services[0].type = "camera";
  std::vector<std::string> heard;
  auto id = df.subscribe(tpl, [&](const DfAgentDescription& d) { heard.push_back(d.name.name); });
  df.register_agent(robot("r1@p", "sphero", "red"));
  df.register_agent(robot("c1@p", "camera", "none"));
  df.modify(robot("c1@p", "camera", "grey"));
  EXPECT_EQ(heard, (std::vector<std::string>{"c1@p", "c1@p"}));
  EXPECT_TRUE(df.unsubscribe(id));
  df.register_agent(robot("c2@p", "camera", "none"));
  EXPECT_EQ(heard.size(), 2u);
}

TEST(AgentManagement, DescriptionsRoundTripThroughSl) {
  auto d = robot("r1@p", "sphero", "red tape");
  d.lease_time = acl::DateTime::relative(std::chrono::milliseconds(60000));
  d.ontologies = {"sphero"};
  SlExpression sl = to_sl(d);
  EXPECT_EQ(df_description_from_sl(acl::parse_sl(sl.to_string())), d);
  SearchConstraints c;
  c.max_results = 5;
  c.max_depth = 1;
  auto back = search_constraints_from_sl(acl::parse_sl(to_sl(c).to_string()));
  EXPECT_EQ(back.max_results, 5);
  EXPECT_EQ(back.max_depth, 1);
  EXPECT_THROW(df_description_from_sl(acl::parse_sl("(df-agent-description :services red)")),
               core::Error);
  EXPECT_THROW(search_constraints_from_sl(acl::parse_sl("(search-constraints :max-results many)")),
               core::Error);
}

// An agent that sends `messages` at setup and collects everything it receives.
std::shared_ptr<Agent> client(Platform& platform, const std::string& name, Inbox& inbox,
                              std::vector<AclMessage> messages) {
  return platform.create_agent<LambdaAgent>(name, [&inbox, messages](Agent& a) {
    testing::collect_into(inbox)(a);
    for (auto m : messages) a.send(m);
  });
}

AclMessage management_request(Platform& platform, const acl::AgentId& to, const SlExpression& act,
                              Performative p = Performative::kRequest) {
  AclMessage m(p);
  m.receivers = {to};
  m.language = kSlLanguage;
  m.ontology = kAgentManagementOntology;
  m.protocol = "fipa-request";
  m.content = action_content(to, act);
  m.conversation_id = "conv-" + std::string(acl::to_string(p));
  (void)platform;
  return m;
}

TEST(DfAgent, RegisterSearchAndSubscribeOverAcl) {
  Inbox subscriber_inbox;
  Inbox inbox;
  Platform platform(testing::options("p", 2));
  acl::AgentId df = platform.df_aid();
  // A subscriber for cameras.
  DfAgentDescription camera_tpl;
  camera_tpl.services.push_back({});
  camera_tpl.services[0].type = "camera";
  SlExpression search = SlExpression::list(
      {SlExpression::word("search"), to_sl(camera_tpl), to_sl(SearchConstraints{})});
  client(platform, "watcher", subscriber_inbox,
         {management_request(platform, df, search, Performative::kSubscribe)});
  ASSERT_TRUE(subscriber_inbox.wait_for(1));
  EXPECT_EQ(subscriber_inbox.messages()[0].performative, Performative::kAgree);

  auto camera = robot("cam@p", "camera", "none");
  SlExpression reg = SlExpression::list({SlExpression::word("register"), to_sl(camera)});
  SlExpression reg_robot =
      SlExpression::list({SlExpression::word("register"), to_sl(robot("r1@p", "sphero", "red"))});
  SearchConstraints constraints;
  constraints.max_results = 10;
  SlExpression find =
      SlExpression::list({SlExpression::word("search"), to_sl(camera_tpl), to_sl(constraints)});
  client(platform, "registrar", inbox,
         {management_request(platform, df, reg_robot), management_request(platform, df, reg),
          management_request(platform, df, reg), management_request(platform, df, find)});
  ASSERT_TRUE(inbox.wait_for(4));
  auto replies = inbox.messages();
  EXPECT_EQ(replies[0].performative, Performative::kInform);
  EXPECT_EQ(acl::parse_sl(replies[0].content).items.at(0).head(), "done");
  EXPECT_EQ(replies[1].performative, Performative::kInform);
  EXPECT_EQ(replies[2].performative, Performative::kFailure);
  EXPECT_NE(replies[2].content.find("already-registered"), std::string::npos);
  ASSERT_EQ(replies[3].performative, Performative::kInform);
  // ((result (action …) (sequence (df-agent-description …))))
  SlExpression result = acl::parse_sl(replies[3].content).items.at(0);
  EXPECT_EQ(result.head(), "result");
  const SlExpression& sequence = result.items.at(2);
  ASSERT_EQ(sequence.items.size(), 2u);
  EXPECT_EQ(df_description_from_sl(sequence.items[1]).name.name, "cam@p");

  // The subscriber heard of the camera, not the robot.
  ASSERT_TRUE(subscriber_inbox.wait_for(2));
  AclMessage note = subscriber_inbox.messages()[1];
  EXPECT_EQ(note.performative, Performative::kInform);
  EXPECT_EQ(note.conversation_id, "conv-subscribe");
  SlExpression noted = acl::parse_sl(note.content).items.at(0).items.at(2);
  ASSERT_EQ(noted.items.size(), 2u);
  EXPECT_EQ(df_description_from_sl(noted.items[1]).name.name, "cam@p");
  EXPECT_EQ(platform.df().size(), 2u);
}

TEST(DfClient, ASearchForAServiceAsksForEveryResult) {
  // A FIPA DF (JADE's) answers one result to a search without max-results (SC00023 §6.1.4).
  const auto request = df_search_request(acl::AgentId("df@jadeplat"), "robot", 1);
  const auto parsed = parse_management_action(request);
  ASSERT_EQ(parsed.verb, "search");
  const auto& search = parsed.act();
  const auto constraints = search_constraints_from_sl(search.items.at(2));
  EXPECT_EQ(constraints.max_results, -1);
  EXPECT_EQ(constraints.max_depth, 1);
  EXPECT_EQ(request.language, kSlLanguage);
  EXPECT_EQ(request.ontology, kAgentManagementOntology);
}

TEST(DfAgent, MalformedContentIsNotUnderstood) {
  Inbox inbox;
  Platform platform(testing::options("p", 2));
  AclMessage bad(Performative::kRequest);
  bad.receivers = {platform.df_aid()};
  bad.content = "((action (agent-identifier :name df@p) (register (df-agent-description)";
  AclMessage unknown = management_request(
      platform, platform.df_aid(),
      SlExpression::list({SlExpression::word("dance"),
                          SlExpression::list({SlExpression::word("df-agent-description")})}));
  client(platform, "confused", inbox, {bad, unknown});
  ASSERT_TRUE(inbox.wait_for(2));
  EXPECT_EQ(inbox.messages()[0].performative, Performative::kNotUnderstood);
  EXPECT_NE(inbox.messages()[0].content.find("unbalanced parentheses"), std::string::npos)
      << inbox.messages()[0].content;
  EXPECT_EQ(inbox.messages()[1].performative, Performative::kRefuse);
  EXPECT_NE(inbox.messages()[1].content.find("unsupported-act"), std::string::npos);
}

TEST(AmsAgent, SearchDescribeSuspendAndKillOverAcl) {
  Inbox inbox;
  Inbox second;
  Platform platform(testing::options("p", 2));
  acl::AgentId ams = platform.ams_aid();
  auto target = platform.create_agent<LambdaAgent>("target", nullptr);
  ASSERT_TRUE(target->wait_for_state(AgentState::kWaiting, 5s));
  SlExpression search =
      SlExpression::list({SlExpression::word("search"),
                          SlExpression::list({SlExpression::word("ams-agent-description")})});
  SlExpression describe = SlExpression::list({SlExpression::word("get-description")});
  SlExpression suspend = SlExpression::list(
      {SlExpression::word("modify"),
       SlExpression::list({SlExpression::word("ams-agent-description"), SlExpression::word(":name"),
                           acl::agent_id_to_sl(target->aid()), SlExpression::word(":state"),
                           SlExpression::word("suspended")})});
  SlExpression kill =
      SlExpression::list({SlExpression::word("kill-agent"), SlExpression::word(":agent"),
                          acl::agent_id_to_sl(target->aid())});
  SlExpression kill_ghost =
      SlExpression::list({SlExpression::word("kill-agent"), SlExpression::word(":agent"),
                          acl::agent_id_to_sl(acl::AgentId("ghost@p"))});
  client(platform, "admin", inbox,
         {management_request(platform, ams, search), management_request(platform, ams, describe),
          management_request(platform, ams, suspend)});
  ASSERT_TRUE(inbox.wait_for(3));
  auto replies = inbox.messages();
  ASSERT_EQ(replies[0].performative, Performative::kInform);
  SlExpression found = acl::parse_sl(replies[0].content).items.at(0).items.at(2);
  EXPECT_EQ(found.items.size(), 5u);  // sequence + ams, df, target, admin
  ASSERT_EQ(replies[1].performative, Performative::kInform);
  EXPECT_NE(replies[1].content.find("(platform-description :name p"), std::string::npos)
      << replies[1].content;
  EXPECT_EQ(replies[2].performative, Performative::kInform);
  ASSERT_TRUE(target->wait_for_state(AgentState::kSuspended, 5s));
  client(platform, "admin2", second,
         {management_request(platform, ams, kill), management_request(platform, ams, kill_ghost)});
  ASSERT_TRUE(second.wait_for(2));
  EXPECT_EQ(second.messages()[0].performative, Performative::kInform);
  EXPECT_EQ(second.messages()[1].performative, Performative::kFailure);
  EXPECT_NE(second.messages()[1].content.find("not-registered"), std::string::npos);
  ASSERT_TRUE(target->wait_for_state(AgentState::kDeleted, 5s));
}

TEST(AmsAgent, DeadAgentSubscribersHearOfEveryAgentThatLeavesUntilTheyCancel) {
  Inbox inbox;
  Platform platform(testing::options("p", 2));
  auto subscribe = [&](const std::string& content, const std::string& conversation) {
    AclMessage m(Performative::kSubscribe);
    m.receivers = {platform.ams_aid()};
    m.protocol = "fipa-subscribe";
    m.language = kSlLanguage;
    m.content = content;
    m.conversation_id = conversation;
    return m;
  };
  auto first = platform.create_agent<LambdaAgent>("first", nullptr);
  auto second = platform.create_agent<LambdaAgent>("second", nullptr);
  auto watcher = client(platform, "watcher", inbox,
                        {subscribe(dead_agent_subscription_content(), "dead"),
                         subscribe("((iota ?x (born-agent ?x)))", "other"),
                         subscribe("((iota ?x (dead-agent", "broken")});
  ASSERT_TRUE(inbox.wait_for(3));
  auto by_conversation = [&](const std::string& c) {
    std::vector<AclMessage> out;
    for (const auto& m : inbox.messages())
      if (m.conversation_id == c) out.push_back(m);
    return out;
  };
  ASSERT_EQ(by_conversation("dead").size(), 1u);
  EXPECT_EQ(by_conversation("dead")[0].performative, Performative::kAgree);
  ASSERT_EQ(by_conversation("other").size(), 1u);
  EXPECT_EQ(by_conversation("other")[0].performative, Performative::kRefuse);
  EXPECT_NE(by_conversation("other")[0].content.find("unsupported-value"), std::string::npos);
  ASSERT_EQ(by_conversation("broken").size(), 1u);
  EXPECT_EQ(by_conversation("broken")[0].performative, Performative::kNotUnderstood);

  // Killed over the typed API: the subscriber is told, naming the agent.
  ASSERT_TRUE(platform.kill_agent("first"));
  ASSERT_TRUE(inbox.wait_for(4));
  const auto told = by_conversation("dead");
  ASSERT_EQ(told.size(), 2u);
  EXPECT_EQ(told[1].performative, Performative::kInform);
  EXPECT_EQ(dead_agent_from_inform(told[1]).name, "first@p");
  EXPECT_THROW(dead_agent_from_inform(by_conversation("other")[0]), core::Error);

  // After a cancel, nothing more.
  AclMessage cancel(Performative::kCancel);
  cancel.receivers = {platform.ams_aid()};
  cancel.conversation_id = "dead";
  cancel.protocol = "fipa-subscribe";
  cancel.sender = watcher->aid();
  platform.send(cancel);
  Inbox probe;
  auto third =
      client(platform, "third", probe, {subscribe(dead_agent_subscription_content(), "x")});
  ASSERT_TRUE(probe.wait_for(1));  // the AMS has handled the cancel before this subscription
  ASSERT_TRUE(platform.kill_agent("second"));
  ASSERT_TRUE(probe.wait_for(2));  // the third subscriber hears of it …
  EXPECT_EQ(dead_agent_from_inform(probe.messages()[1]).name, "second@p");
  EXPECT_EQ(by_conversation("dead").size(), 2u);  // … the watcher, who cancelled, does not
}

TEST(Platform, DeliverEncodedParsesOrThrows) {
  Inbox inbox;
  Platform platform(testing::options("p", 1));
  auto receiver = client(platform, "in", inbox, {});
  platform.deliver_encoded(
      "(INFORM :sender (agent-identifier :name x@remote) :receiver (set (agent-identifier :name "
      "in@p)) :content \"hi\")");
  ASSERT_TRUE(inbox.wait_for(1));
  EXPECT_EQ(inbox.messages()[0].content, "hi");
  EXPECT_THROW(platform.deliver_encoded("(inform :receiver (set"), acl::ParseError);
}

// The AMS's orders for an agent another container hosts: written as the SC00023 request, read
// back, carried out on the hosting platform; a bad order is named.
TEST(AmsOrders, RoundTripAndCarryOut) {
  Platform platform(testing::options("p", 2));
  Inbox inbox;
  auto agent = platform.create_agent<LambdaAgent>("worker", testing::collect_into(inbox));
  for (AmsOrder order : {AmsOrder::kKill, AmsOrder::kSuspend, AmsOrder::kResume}) {
    const AclMessage request = ams_order_request(platform, order, agent->aid().name);
    EXPECT_EQ(request.sender->name, "ams@p");
    EXPECT_EQ(request.protocol, "fipa-request");
    EXPECT_EQ(request.ontology, kAgentManagementOntology);
    // Through the string codec, as a transport carries it.
    const AclMessage carried = acl::parse_message(acl::serialize_message(request));
    const ParsedAmsOrder parsed = parse_ams_order(platform, carried);
    EXPECT_EQ(parsed.order, order) << to_string(order);
    EXPECT_EQ(parsed.agent, "worker@p");
  }
  EXPECT_EQ(
      carry_out_ams_order(platform, ams_order_request(platform, AmsOrder::kSuspend, "worker@p")),
      "the AMS ordered suspend for worker@p");
  EXPECT_TRUE(agent->wait_for_state(AgentState::kSuspended, 5s));
  carry_out_ams_order(platform, ams_order_request(platform, AmsOrder::kResume, "worker@p"));
  EXPECT_TRUE(agent->wait_for_state(AgentState::kWaiting, 5s));
  try {
    carry_out_ams_order(platform, ams_order_request(platform, AmsOrder::kKill, "ghost@p"));
    ADD_FAILURE() << "an order for an agent not hosted here was carried out";
  } catch (const core::Error& e) {
    EXPECT_NE(std::string(e.what()).find("ghost@p"), std::string::npos) << e.what();
  }
  AclMessage odd = ams_order_request(platform, AmsOrder::kSuspend, "worker@p");
  odd.content.replace(odd.content.find("suspended"), 9, "dancing");
  try {
    parse_ams_order(platform, odd);
    ADD_FAILURE() << "a modify to the state dancing was accepted";
  } catch (const core::Error& e) {
    EXPECT_NE(std::string(e.what()).find("dancing"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace coral::platform
