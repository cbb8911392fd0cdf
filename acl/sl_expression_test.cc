#include "acl/sl_expression.h"

#include <gtest/gtest.h>

namespace coral::acl {
namespace {

TEST(SlExpression, ParsesAFipaAgentManagementContent) {
  auto content = parse_sl_sequence(
      "((action (agent-identifier :name df@p :addresses (sequence http://h:7778/acc)) "
      "(search (df-agent-description :services (set (service-description :type \"robot\"))) "
      "(search-constraints :max-results 5))))");
  ASSERT_EQ(content.size(), 1u);
  const SlExpression& action = content[0].items.at(0);
  EXPECT_EQ(action.head(), "action");
  AgentId actor = agent_id_from_sl(action.items.at(1));
  EXPECT_EQ(actor.name, "df@p");
  EXPECT_EQ(actor.addresses.at(0), "http://h:7778/acc");
  const SlExpression& search = action.items.at(2);
  EXPECT_EQ(search.head(), "search");
  const SlExpression* services = search.items.at(1).slot("services");
  ASSERT_NE(services, nullptr);
  EXPECT_EQ(services->items.at(1).slot("type")->text, "robot");
  EXPECT_EQ(services->items.at(1).slot("type")->kind, SlExpression::kString);
  EXPECT_EQ(search.items.at(2).slot("MAX-RESULTS")->text, "5");
  EXPECT_EQ(search.items.at(2).slot("max-depth"), nullptr);
}

TEST(SlExpression, RoundTripsThroughText) {
  std::string text = "(a :b \"c d\" (e (f #3\"g)h)) -1.5 20261212T000000000)";
  SlExpression e = parse_sl(text);
  EXPECT_EQ(e.to_string(), "(a :b \"c d\" (e (f \"g)h\")) -1.5 20261212T000000000)");
  EXPECT_EQ(parse_sl(e.to_string()), e);
  AgentId aid("x@y", {"http://a", "http://b"});
  aid.resolvers.push_back(AgentId("r@y"));
  EXPECT_EQ(agent_id_from_sl(parse_sl(agent_id_to_sl(aid).to_string())), aid);
}

TEST(SlExpression, ErrorsNameTheOffset) {
  EXPECT_THROW(parse_sl("(a (b)"), ParseError);
  EXPECT_THROW(parse_sl("(a))"), ParseError);
  EXPECT_THROW(parse_sl(""), ParseError);
  EXPECT_THROW(parse_sl_sequence(")"), ParseError);
  EXPECT_THROW(agent_id_from_sl(parse_sl("(agent-identifier :addresses (sequence a))")),
               core::Error);
  EXPECT_THROW(agent_id_from_sl(parse_sl("(set)")), core::Error);
  try {
    parse_sl("(a \"b)");
    FAIL();
  } catch (const ParseError& e) {
    EXPECT_EQ(e.offset(), 3u);
  }
}

}  // namespace
}  // namespace coral::acl
