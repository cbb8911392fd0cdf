#include "acl/message_template.h"

#include <gtest/gtest.h>

namespace coral::acl {
namespace {

AclMessage sample() {
  AclMessage m(Performative::kInform);
  m.sender = AgentId("a@p");
  m.conversation_id = "c1";
  m.in_reply_to = "r1";
  m.reply_with = "w1";
  m.protocol = "fipa-request";
  m.ontology = "weather";
  m.language = "fipa-sl";
  return m;
}

TEST(MessageTemplate, EachFieldMatcherMatchesOnlyItsValue) {
  AclMessage m = sample();
  using T = MessageTemplate;
  EXPECT_TRUE(T().match(m));
  EXPECT_TRUE(T::match_performative(Performative::kInform).match(m));
  EXPECT_FALSE(T::match_performative(Performative::kAgree).match(m));
  EXPECT_TRUE(T::match_sender(AgentId("a@p", {"http://x"})).match(m));
  EXPECT_FALSE(T::match_sender(AgentId("b@p")).match(m));
  EXPECT_FALSE(T::match_sender(AgentId("a@p")).match(AclMessage(Performative::kInform)));
  EXPECT_TRUE(T::match_conversation_id("c1").match(m));
  EXPECT_FALSE(T::match_conversation_id("c2").match(m));
  EXPECT_TRUE(T::match_in_reply_to("r1").match(m));
  EXPECT_FALSE(T::match_in_reply_to("w1").match(m));
  EXPECT_TRUE(T::match_reply_with("w1").match(m));
  EXPECT_TRUE(T::match_protocol("fipa-request").match(m));
  EXPECT_FALSE(T::match_protocol("fipa-contract-net").match(m));
  EXPECT_TRUE(T::match_ontology("weather").match(m));
  EXPECT_FALSE(T::match_ontology("Weather").match(m));
  EXPECT_TRUE(T::match_language("fipa-sl").match(m));
  EXPECT_FALSE(T::match_language("fipa-sl0").match(m));
}

TEST(MessageTemplate, CombinesWithAndOrNot) {
  AclMessage m = sample();
  using T = MessageTemplate;
  auto inform = T::match_performative(Performative::kInform);
  auto agree = T::match_performative(Performative::kAgree);
  auto conv = T::match_conversation_id("c1");
  EXPECT_TRUE((inform && conv).match(m));
  EXPECT_FALSE((agree && conv).match(m));
  EXPECT_TRUE((agree || conv).match(m));
  EXPECT_FALSE((agree || !conv).match(m));
  EXPECT_TRUE((!agree).match(m));
  EXPECT_FALSE(T::negation(T()).match(m));
  auto custom = T::match_custom([](const AclMessage& x) { return x.content.empty(); }, "empty");
  EXPECT_TRUE((inform && custom).match(m));
  EXPECT_EQ((inform && (!agree || custom)).to_string(),
            "(and (performative inform) (or (not (performative agree)) (empty)))");
}

}  // namespace
}  // namespace coral::acl
