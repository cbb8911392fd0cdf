// Round trips of the SC00070 codec on FIPA examples and on a message captured from JADE.

#include "acl/string_codec.h"

#include <fstream>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace coral::acl {
namespace {

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

// The ACL part of the captured HTTP MTP request: the second MIME part.
std::string jade_capture_acl() {
  std::string capture = read_file(std::string(CORAL_DATA_DIR) + "/jade_http_mtp_inform.txt");
  const std::string marker = "Content-Type: application/text\n\n";
  auto begin = capture.find(marker);
  EXPECT_NE(begin, std::string::npos);
  begin += marker.size();
  auto end = capture.find("\n--f3aae424c3aa4d0e414db3b1276d5cc--", begin);
  EXPECT_NE(end, std::string::npos);
  return capture.substr(begin, end - begin);
}

// Every message JADE's own StringACLCodec wrote and read back (data/jade_string_acl.txt, made by
// tools/jade/WriteAcl.java) coral reads with the same content, content that ends in a backslash
// (written by JADE as `"…\"`) included.
TEST(StringCodec, ReadsWhatJadeWritesAndReadsBack) {
  std::ifstream in(std::string(CORAL_DATA_DIR) + "/jade_string_acl.txt");
  ASSERT_TRUE(in) << "data/jade_string_acl.txt";
  std::string line;
  int checked = 0, backslash_ended = 0;
  while (std::getline(in, line)) {
    auto record = nlohmann::json::parse(line);
    if (!record["jade_reads_back"].get<bool>()) continue;
    const auto content = record["content"].get<std::string>();
    const auto acl = record["acl"].get<std::string>();
    try {
      AclMessage m = parse_message(acl);
      EXPECT_EQ(m.content, content) << acl;
      EXPECT_EQ(m.conversation_id, "c1") << acl;
      EXPECT_EQ(m.protocol, "fipa-request") << acl;
    } catch (const std::exception& e) {
      ADD_FAILURE() << e.what() << " in " << acl;
    }
    ++checked;
    if (!content.empty() && content.back() == '\\') ++backslash_ended;
  }
  EXPECT_GT(checked, 1000);
  EXPECT_GT(backslash_ended, 100);
}

// coral's writer stays strict: content that ends in a backslash goes byte-length encoded, and
// reads back the same.
TEST(StringCodec, WritesBackslashEndedContentStrictly) {
  AclMessage m(Performative::kInform);
  m.content = "C:\\temp\\";
  std::string text = serialize_message(m);
  EXPECT_NE(text.find("#8\""), std::string::npos) << text;
  EXPECT_EQ(parse_message(text).content, m.content);
  // The lenient reading never hides a real fault: a string with no closing quote at all fails.
  EXPECT_THROW(parse_message("(inform :content \"abc)"), ParseError);
}

TEST(StringCodec, ParsesTheJadeCapture) {
  std::string text = jade_capture_acl();
  ASSERT_EQ(text.size(), 365u) << "payload-length of the envelope";
  AclMessage m = parse_message(text);
  EXPECT_EQ(m.performative, Performative::kInform);
  ASSERT_TRUE(m.sender);
  EXPECT_EQ(m.sender->name, "ping0@TestPlatform");
  EXPECT_EQ(m.sender->local_name(), "ping0");
  EXPECT_EQ(m.sender->platform(), "TestPlatform");
  EXPECT_EQ(m.sender->addresses, std::vector<std::string>{"http://127.0.0.1:7778/acc"});
  ASSERT_EQ(m.receivers.size(), 1u);
  EXPECT_EQ(m.receivers[0].name, "cpp@Foreign");
  EXPECT_EQ(m.receivers[0].addresses, std::vector<std::string>{"http://127.0.0.1:9000/acc"});
  EXPECT_EQ(m.content, "pong");
  EXPECT_EQ(m.reply_with, "cpp@Foreign1797078901308");
  EXPECT_EQ(m.in_reply_to, "r1");
  EXPECT_EQ(m.language, "fipa-sl0");
  EXPECT_EQ(m.protocol, "fipa-request");
  EXPECT_EQ(m.conversation_id, "c1");
}

TEST(StringCodec, NormalizesTheJadeCaptureAndRoundTrips) {
  AclMessage m = parse_message(jade_capture_acl());
  std::string canonical = serialize_message(m);
  EXPECT_EQ(canonical,
            "(inform :sender (agent-identifier :name ping0@TestPlatform :addresses (sequence "
            "http://127.0.0.1:7778/acc)) :receiver (set (agent-identifier :name cpp@Foreign "
            ":addresses (sequence http://127.0.0.1:9000/acc))) :content \"pong\" :language "
            "fipa-sl0 :protocol fipa-request :conversation-id c1 :reply-with "
            "cpp@Foreign1797078901308 :in-reply-to r1)");
  EXPECT_EQ(parse_message(canonical), m);
  EXPECT_EQ(serialize_message(parse_message(canonical)), canonical);
}

// The example of SC00061 §2 / SC00070 (an inform about the weather), reformatted.
TEST(StringCodec, ParsesTheFipaSpecExample) {
  const char* text = R"acl((inform
      :sender (agent-identifier :name i)
      :receiver (set (agent-identifier :name j))
      :content "weather (today, raining)"
      :language Prolog))acl";
  AclMessage m = parse_message(text);
  EXPECT_EQ(m.performative, Performative::kInform);
  EXPECT_EQ(m.sender->name, "i");
  EXPECT_EQ(m.receivers.at(0).name, "j");
  EXPECT_EQ(m.content, "weather (today, raining)");
  EXPECT_EQ(m.language, "Prolog");
}

TEST(StringCodec, AllThirteenParametersAndUserDefinedOnesRoundTrip) {
  AclMessage m(Performative::kRequestWhenever);
  m.sender = AgentId("a@p", {"http://h:7778/acc", "mqtt://h:1883"});
  m.sender->resolvers.push_back(AgentId("ams@p"));
  m.sender->user_defined.emplace_back("X-role", "leader");
  m.receivers = {AgentId("b@p"), AgentId("c@q")};
  m.reply_to = {AgentId("d@p")};
  m.content = "(move \"north\") \\ back";
  m.language = "fipa-sl";
  m.encoding = "utf-8";
  m.ontology = "FIPA-Agent-Management";
  m.protocol = "fipa-request";
  m.conversation_id = "conv 1";
  m.reply_with = "r-1";
  m.in_reply_to = "q7";
  m.reply_by = DateTime::parse("20261212T123501308Z");
  m.set_user_parameter("X-JADE-Encoding", "Base64");
  std::string text = serialize_message(m);
  EXPECT_NE(text.find(":conversation-id \"conv 1\""), std::string::npos) << text;
  EXPECT_NE(text.find(":content \"(move \\\"north\\\") \\ back\""), std::string::npos) << text;
  EXPECT_NE(text.find(":reply-by 20261212T123501308Z"), std::string::npos) << text;
  AclMessage back = parse_message(text);
  EXPECT_EQ(back, m);
  EXPECT_EQ(back.user_parameter("x-jade-encoding").value_or(""), "Base64");
}

TEST(StringCodec, EveryPerformativeRoundTripsAndParsesInAnyCase) {
  for (Performative p : all_performatives()) {
    AclMessage m(p);
    std::string text = serialize_message(m);
    EXPECT_EQ(text, "(" + std::string(to_string(p)) + ")");
    EXPECT_EQ(parse_message(text).performative, p);
    std::string upper = text;
    for (char& c : upper) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    EXPECT_EQ(parse_message(upper).performative, p) << upper;
  }
}

TEST(StringCodec, ByteLengthStringsHoldAnyBytes) {
  std::string binary("a\0b\"\\\xff)", 7);
  std::string text = "(inform :content #7\"" + binary + " :language x)";
  AclMessage m = parse_message(text);
  EXPECT_EQ(m.content, binary);
  EXPECT_EQ(m.language, "x");
  std::string out = serialize_message(m);
  EXPECT_NE(out.find(":content #7\""), std::string::npos);
  EXPECT_EQ(parse_message(out), m);
}

TEST(StringCodec, TextThatQuotesCannotHoldIsByteLengthEncoded) {
  for (std::string content :
       {std::string("ends in \\"), std::string("a \\\" b"), std::string("\xc3\x28")}) {
    AclMessage m(Performative::kInform);
    m.content = content;
    std::string out = serialize_message(m);
    EXPECT_NE(out.find(":content #"), std::string::npos) << out;
    EXPECT_EQ(parse_message(out).content, content);
  }
}

TEST(StringCodec, OnlyBackslashQuoteIsAnEscape) {
  AclMessage m = parse_message(R"((inform :content "a\nb\"c\\d"))");
  EXPECT_EQ(m.content, "a\\nb\"c\\\\d");
}

TEST(StringCodec, ExpressionsNumbersAndNestedValues) {
  AclMessage m = parse_message(
      "(query-ref :content ((iota ?x (p ?x))) :reply-with (r \"1)\" 2) :X-count 42 "
      ":conversation-id -12.5e3)");
  EXPECT_EQ(m.content, "((iota ?x (p ?x)))");
  EXPECT_EQ(m.reply_with, "(r \"1)\" 2)");
  EXPECT_EQ(m.user_parameter("X-count").value_or(""), "42");
  EXPECT_EQ(m.conversation_id, "-12.5e3");
  EXPECT_EQ(parse_message(serialize_message(m)), m);
}

TEST(StringCodec, AcceptsJadesZDateSeparatorAndWritesT) {
  AclMessage m = parse_message("(request :reply-by 20261212Z123501308)");
  ASSERT_TRUE(m.reply_by);
  EXPECT_EQ(m.reply_by->hour, 12);
  EXPECT_EQ(m.reply_by->millisecond, 308);
  EXPECT_EQ(serialize_message(m), "(request :reply-by 20261212T123501308)");
}

TEST(StringCodec, ReaderReadsMessagesOneAfterAnother) {
  std::string input = "(inform :content \"1\")\n  (AGREE)(cfp :content #2\")))\n\n";
  MessageReader reader(input);
  std::vector<AclMessage> got;
  while (!reader.at_end()) got.push_back(reader.next());
  ASSERT_EQ(got.size(), 3u);
  EXPECT_EQ(got[0].content, "1");
  EXPECT_EQ(got[1].performative, Performative::kAgree);
  EXPECT_EQ(got[2].content, "))");
}

TEST(StringCodec, ReplyKeepsTheConversation) {
  AclMessage request(Performative::kRequest);
  request.sender = AgentId("a@p");
  request.receivers = {AgentId("b@p")};
  request.conversation_id = "c1";
  request.reply_with = "r1";
  request.protocol = "fipa-request";
  request.language = "fipa-sl";
  AclMessage reply = request.create_reply(Performative::kAgree);
  EXPECT_EQ(reply.receivers, std::vector<AgentId>{AgentId("a@p")});
  EXPECT_EQ(reply.in_reply_to, "r1");
  EXPECT_EQ(reply.conversation_id, "c1");
  EXPECT_EQ(reply.protocol, "fipa-request");
  request.reply_to = {AgentId("z@p")};
  EXPECT_EQ(request.create_reply(Performative::kInform).receivers[0].name, "z@p");
}

TEST(StringCodec, ParsesAnAgentIdentifierAlone) {
  AgentId aid = parse_agent_id(
      "(agent-identifier :name x@y :resolvers (sequence (agent-identifier :name ams@y)) "
      ":X-kind robot)");
  EXPECT_EQ(aid.name, "x@y");
  ASSERT_EQ(aid.resolvers.size(), 1u);
  EXPECT_EQ(aid.resolvers[0].name, "ams@y");
  EXPECT_EQ(parse_agent_id(serialize_agent_id(aid)), aid);
}

}  // namespace
}  // namespace coral::acl
