// The JSON view of ACL messages read back: message_from_json(to_json(m)) == m, and errors that
// name the key.

#include "acl/acl_json.h"

#include <fstream>

#include <gtest/gtest.h>

#include "acl/string_codec.h"
#include "core/error.h"

namespace coral::acl {
namespace {

// Every UTF-8 message JADE's StringACLCodec wrote (data/jade_string_acl.txt) survives the trip.
TEST(AclJson, EveryJadeMessageRoundTrips) {
  std::ifstream in(std::string(CORAL_DATA_DIR) + "/jade_string_acl.txt");
  ASSERT_TRUE(in) << "data/jade_string_acl.txt";
  std::string line;
  int checked = 0;
  while (std::getline(in, line)) {
    const auto record = nlohmann::json::parse(line);
    const AclMessage m = parse_message(record["acl"].get<std::string>());
    if (!is_valid_utf8(m.content)) continue;
    EXPECT_EQ(message_from_json(to_json(m), "message"), m) << line;
    ++checked;
  }
  EXPECT_GT(checked, 1000);
}

TEST(AclJson, EveryFieldRoundTrips) {
  AclMessage m;
  m.performative = Performative::kCfp;
  m.sender = AgentId("broker@coral", {"http://127.0.0.1:7778/acc"});
  m.sender->resolvers.push_back(AgentId("ams@coral"));
  m.sender->user_defined.emplace_back("X-team", "blue");
  m.receivers = {AgentId("robot1@coral"), AgentId("robot2@coral")};
  m.reply_to = {AgentId("log@coral")};
  m.content = "(go (landmark 1))";
  m.language = "fipa-sl0";
  m.encoding = "utf-8";
  m.ontology = "arena";
  m.protocol = "fipa-contract-net";
  m.conversation_id = "c7";
  m.reply_with = "r1";
  m.in_reply_to = "r0";
  m.reply_by = DateTime::parse("20240131T235959000Z");
  m.user_defined.emplace_back("X-seq", "3");
  EXPECT_EQ(message_from_json(to_json(m), "message"), m);
}

TEST(AclJson, ErrorsNameTheKey) {
  const auto error_of = [](const char* text) {
    try {
      message_from_json(nlohmann::json::parse(text), "message");
    } catch (const core::Error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(error_of(R"({"content": "x"})").find("no \"performative\""), std::string::npos);
  EXPECT_NE(error_of(R"({"performative": "shout"})").find("\"shout\" is not a FIPA"),
            std::string::npos);
  EXPECT_NE(
      error_of(R"({"performative": "inform", "contnet": "x"})").find("unknown key \"contnet\""),
      std::string::npos);
  EXPECT_NE(error_of(R"({"performative": "inform", "receivers": [{"addresses": []}]})")
                .find("message.receivers[0] has no \"name\""),
            std::string::npos);
  EXPECT_NE(error_of(R"({"performative": "inform", "reply_by": "tomorrow"})").find("reply_by"),
            std::string::npos);
}

}  // namespace
}  // namespace coral::acl
