// The rules of who may send what to which agent (platform/permissions.h, issue 33 part 3).
#include "platform/permissions.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "core/error.h"

namespace coral::platform {
namespace {

acl::AclMessage from(const std::string& sender, acl::Performative p) {
  acl::AclMessage m(p);
  m.sender = acl::AgentId(sender);
  m.conversation_id = "c1";
  return m;
}

std::string error_of(const std::string& text) {
  try {
    Permissions::parse(text, "perm.json");
  } catch (const core::Error& e) {
    return e.what();
  }
  return "";
}

TEST(Permissions, GlobsMatchRunsOfAnyCharacters) {
  EXPECT_TRUE(glob_match("robot*", "robot12"));
  EXPECT_TRUE(glob_match("*", ""));
  EXPECT_TRUE(glob_match("a*b*c", "axxbyyc"));
  EXPECT_FALSE(glob_match("a*b*c", "axxbyy"));
  EXPECT_FALSE(glob_match("robot", "robot1"));
  EXPECT_TRUE(glob_match("CN=*,O=lab", "CN=pc1,O=lab"));
}

TEST(Permissions, TheFirstMatchingRuleDecidesAndTheDefaultOtherwise) {
  auto p = Permissions::parse(R"({"default": "deny", "rules": [
      {"name": "no-cfp-from-evil", "from": ["platform:evil"], "performatives": ["*"],
       "to": ["*"], "effect": "deny"},
      {"name": "broker-drives", "from": ["platform:broker*", "agent:b@jadeplat"],
       "performatives": ["request", "cancel"], "to": ["robot*"]},
      {"name": "df-for-all", "from": ["*"], "performatives": ["*"], "to": ["df"]}]})",
                              "perm.json");
  using acl::Performative;
  EXPECT_TRUE(p.check(from("broker@broker1", Performative::kRequest), "robot0").allowed);
  EXPECT_TRUE(p.check(from("b@jadeplat", Performative::kCancel), "robot3").allowed);
  const auto cfp = p.check(from("broker@broker1", Performative::kCfp), "robot0");
  EXPECT_FALSE(cfp.allowed);
  EXPECT_EQ(cfp.rule, "default");
  EXPECT_EQ(cfp.reason, "no rule lets broker@broker1 send cfp to robot0");
  const auto evil = p.check(from("x@evil", Performative::kRequest), "df");
  EXPECT_FALSE(evil.allowed);
  EXPECT_EQ(evil.reason, "rule no-cfp-from-evil: x@evil may not send request to df");
  EXPECT_TRUE(p.check(from("x@elsewhere", Performative::kRequest), "df").allowed);
  // A subject rule never matches a message without a certificate.
  auto s = Permissions::parse(
      R"({"rules": [{"from": ["subject:CN=*"], "performatives": ["*"], "to": ["*"]}]})", "s");
  EXPECT_FALSE(s.check(from("a@b", Performative::kRequest), "robot0").allowed);
  EXPECT_TRUE(s.check(from("a@b", Performative::kRequest), "robot0", "CN=pc1").allowed);
  EXPECT_EQ(p.permitted(), 3u);
  EXPECT_EQ(p.refused(), 2u);
}

TEST(Permissions, AnswersComeInToTheConversationsTheAgentOpened) {
  auto p = Permissions::parse(R"({"default": "deny"})", "perm.json");
  using acl::Performative;
  acl::AclMessage asked(Performative::kRequest);
  asked.sender = acl::AgentId("robot0@coral");
  asked.conversation_id = "c1";
  p.opened(asked);
  const auto answer = p.check(from("df@jadeplat", Performative::kInform), "robot0");
  EXPECT_TRUE(answer.allowed);
  EXPECT_EQ(answer.rule, "answer");
  EXPECT_TRUE(p.check(from("df@jadeplat", Performative::kAgree), "robot0").allowed);
  // Not an answer, another agent, another conversation: the rules decide (deny).
  EXPECT_FALSE(p.check(from("df@jadeplat", Performative::kRequest), "robot0").allowed);
  EXPECT_FALSE(p.check(from("df@jadeplat", Performative::kInform), "robot1").allowed);
  auto other = from("df@jadeplat", Performative::kInform);
  other.conversation_id = "c2";
  EXPECT_FALSE(p.check(other, "robot0").allowed);
}

TEST(Permissions, NoPlatformChangesWhatAnotherOwns) {
  auto p = Permissions::parse(R"({"default": "allow"})", "perm.json");
  auto request = [](const std::string& sender, const std::string& content) {
    acl::AclMessage m = from(sender, acl::Performative::kRequest);
    m.language = "fipa-sl0";
    m.ontology = "FIPA-Agent-Management";
    m.content = content;
    return m;
  };
  const std::string own =
      "((action (agent-identifier :name df@coral) (register (df-agent-description :name "
      "(agent-identifier :name probe@jadeplat)))))";
  const std::string hijack =
      "((action (agent-identifier :name df@coral) (deregister (df-agent-description :name "
      "(agent-identifier :name robot0@coral)))))";
  EXPECT_TRUE(p.check(request("probe@jadeplat", own), "df").allowed);
  const auto d = p.check(request("probe@jadeplat", hijack), "df");
  EXPECT_FALSE(d.allowed);
  EXPECT_EQ(d.rule, "ownership");
  EXPECT_EQ(d.reason,
            "rule ownership: probe@jadeplat may not deregister robot0@coral in the df: an agent of "
            "another platform");
  const auto kill = p.check(
      request("probe@jadeplat",
              "((action (agent-identifier :name ams@coral) (kill-agent :agent (agent-identifier "
              ":name robot0@coral))))"),
      "ams");
  EXPECT_FALSE(kill.allowed);
  EXPECT_EQ(kill.reason,
            "rule ownership: probe@jadeplat may not kill-agent in the ams: its agents are this "
            "platform's own");
  // Searches stay open; an unreadable content is left to the DF, which answers not-understood.
  EXPECT_TRUE(p.check(request("probe@jadeplat",
                              "((action (agent-identifier :name df@coral) (search "
                              "(df-agent-description) (search-constraints))))"),
                      "df")
                  .allowed);
  EXPECT_TRUE(p.check(request("probe@jadeplat", "((unbalanced"), "df").allowed);
}

TEST(Permissions, PermittedMessagesToAuditedAgentsAreWrittenToTheAuditFile) {
  const auto file = std::filesystem::temp_directory_path() /
                    ("coral_audit_" + std::to_string(::getpid()) + ".jsonl");
  std::filesystem::remove(file);
  auto p = Permissions::parse(
      R"({"default": "allow", "audit": {"file": ")" + file.string() + R"(", "to": ["robot*"]}})",
      "perm.json");
  p.check(from("broker@B", acl::Performative::kRequest), "robot1");
  p.check(from("broker@B", acl::Performative::kRequest), "df");  // not audited
  std::ifstream in(file);
  std::string line;
  ASSERT_TRUE(std::getline(in, line));
  const auto j = nlohmann::json::parse(line);
  EXPECT_EQ(j["sender"], "broker@B");
  EXPECT_EQ(j["platform"], "B");
  EXPECT_EQ(j["performative"], "request");
  EXPECT_EQ(j["receiver"], "robot1");
  EXPECT_EQ(j["conversation_id"], "c1");
  EXPECT_EQ(j["rule"], "default");
  EXPECT_FALSE(j["time"].get<std::string>().empty());
  EXPECT_FALSE(std::getline(in, line));
  std::filesystem::remove(file);
}

TEST(Permissions, AWrongFileIsAnErrorNamingTheField) {
  EXPECT_NE(error_of("{").find("perm.json is not JSON"), std::string::npos);
  EXPECT_NE(error_of(R"({"default": "maybe"})").find("perm.json: default is maybe"),
            std::string::npos);
  EXPECT_NE(error_of(R"({"rules": [{"from": ["host:x"], "performatives": ["*"], "to": ["*"]}]})")
                .find("rules[0].from holds \"host:x\""),
            std::string::npos);
  EXPECT_NE(error_of(R"({"rules": [{"from": ["*"], "performatives": ["order"], "to": ["*"]}]})")
                .find("rules[0].performatives holds \"order\""),
            std::string::npos);
  EXPECT_NE(error_of(R"({"rules": [{"from": ["*"], "performatives": ["*"]}]})")
                .find("rules[0] has no to"),
            std::string::npos);
  EXPECT_NE(error_of(R"({"rules": [{"from": ["*"], "performatives": ["*"], "to": ["*"],
                        "effect": "maybe"}]})")
                .find("rules[0].effect is maybe"),
            std::string::npos);
  EXPECT_NE(error_of(R"({"rulez": []})").find("unknown field \"rulez\""), std::string::npos);
  EXPECT_NE(error_of(R"({"rules": [{"from": [], "performatives": ["*"], "to": ["*"]}]})")
                .find("rules[0].from is not a list of texts"),
            std::string::npos);
  try {
    Permissions::read_file("/nonexistent/perm.json");
    FAIL();
  } catch (const core::Error& e) {
    EXPECT_NE(std::string(e.what()).find("cannot read the permissions file /nonexistent/perm.json"),
              std::string::npos);
  }
}

TEST(Permissions, TheRefusalComesFromTheReceiverAndNamesTheRule) {
  acl::AclMessage m = from("evil@E", acl::Performative::kRequest);
  m.reply_with = "r1";
  const Permissions::Decision d{false, "x", "rule x: evil@E may not send request to robot0"};
  const auto r = refusal(m, acl::AgentId("robot0@coral"), d);
  EXPECT_EQ(r.performative, acl::Performative::kRefuse);
  EXPECT_EQ(r.sender->name, "robot0@coral");
  ASSERT_EQ(r.receivers.size(), 1u);
  EXPECT_EQ(r.receivers[0].name, "evil@E");
  EXPECT_EQ(r.in_reply_to, "r1");
  EXPECT_EQ(r.conversation_id, "c1");
  EXPECT_EQ(r.content, "((unauthorised \"rule x: evil@E may not send request to robot0\"))");
}

}  // namespace
}  // namespace coral::platform
