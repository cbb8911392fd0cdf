// The MQTT framing and status codec: round trips and every malformed input named.
#include "transport/mqtt/mqtt_frame.h"

#include <gtest/gtest.h>

#include "acl/string_codec.h"
#include "core/error.h"

namespace coral::transport::mqtt {
namespace {

acl::AclMessage sample(std::string content) {
  acl::AclMessage m(acl::Performative::kRequest);
  m.sender = acl::AgentId("a@P");
  m.receivers = {acl::AgentId("b@P"), acl::AgentId("c@P")};
  m.content = std::move(content);
  m.conversation_id = "c1";
  return m;
}

TEST(MqttFrame, RoundTripKeepsMessageAndReceivers) {
  acl::AclMessage m = sample("ping \"quoted\"\nline");
  std::string payload = encode_frame(m, {"b@P"});
  std::string body = acl::serialize_message(m);
  EXPECT_EQ(payload, "CORAL/2 " + std::to_string(body.size()) + " b@P\n" + body);
  Frame frame = decode_frame(payload);
  EXPECT_EQ(frame.receivers, std::vector<std::string>{"b@P"});
  EXPECT_EQ(frame.message, m);
}

TEST(MqttFrame, BatchDecodesInOrder) {
  std::string payload;
  for (int i = 0; i < 5; ++i)
    append_frame(sample("n" + std::to_string(i)), {"b@P", "c@P"}, payload);
  DecodedPayload decoded = decode_payload(payload);
  EXPECT_TRUE(decoded.errors.empty());
  ASSERT_EQ(decoded.frames.size(), 5u);
  for (int i = 0; i < 5; ++i) {
    EXPECT_EQ(decoded.frames[i].message.content, "n" + std::to_string(i));
    EXPECT_EQ(decoded.frames[i].receivers, (std::vector<std::string>{"b@P", "c@P"}));
  }
  EXPECT_THROW(decode_frame(payload), core::Error);  // Five frames where one is expected.
}

TEST(MqttFrame, BadMessageInBatchIsSkippedBrokenEnvelopeEndsIt) {
  std::string payload = encode_frame(sample("first"), {"b@P"});
  payload += "CORAL/2 9 b@P\n(inform :";  // A delimited but unparsable message: skipped.
  payload += encode_frame(sample("third"), {"b@P"});
  payload += "CORAL/2 999 b@P\n(inform)";  // A length past the end: the rest is lost.
  DecodedPayload decoded = decode_payload(payload);
  ASSERT_EQ(decoded.frames.size(), 2u);
  EXPECT_EQ(decoded.frames[0].message.content, "first");
  EXPECT_EQ(decoded.frames[1].message.content, "third");
  ASSERT_EQ(decoded.errors.size(), 2u);
  EXPECT_NE(decoded.errors[0].find("MQTT frame 2"), std::string::npos) << decoded.errors[0];
  EXPECT_NE(decoded.errors[0].find("ACL message"), std::string::npos) << decoded.errors[0];
  EXPECT_NE(decoded.errors[1].find("runs past the payload's end"), std::string::npos)
      << decoded.errors[1];
}

TEST(MqttFrame, MalformedFramesAreNamed) {
  auto message_of = [](std::string_view payload) {
    try {
      decode_frame(payload);
    } catch (const core::Error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message_of("").find("empty"), std::string::npos);
  EXPECT_NE(message_of("CORAL/2 8 b@P").find("no envelope line"), std::string::npos);
  EXPECT_NE(message_of("HELLO 8 b@P\n(inform)").find("CORAL/2"), std::string::npos);
  EXPECT_NE(message_of("CORAL/1 b@P\n(inform)").find("CORAL/2"), std::string::npos);
  EXPECT_NE(message_of("CORAL/2 b@P\n(inform)").find("no message length"), std::string::npos);
  EXPECT_NE(message_of("CORAL/2 -1 b@P\n(inform)").find("no message length"), std::string::npos);
  EXPECT_NE(message_of("CORAL/2 8\n(inform)").find("no receiver"), std::string::npos);
  EXPECT_NE(message_of("CORAL/2 15 b@P\n(inform :content").find("ACL message"), std::string::npos);
  EXPECT_NE(message_of(std::string("CORAL/2 3 b@P\n\0\xff(", 17)).find("ACL"), std::string::npos);
}

TEST(MqttStatus, RoundTripAndErrors) {
  ContainerStatus s{true, 42, {"a@P", "b@P"}};
  EXPECT_EQ(encode_status(s), "online 42 a@P b@P");
  auto back = decode_status(encode_status(s));
  EXPECT_TRUE(back.online);
  EXPECT_EQ(back.incarnation, 42u);
  EXPECT_EQ(back.agents, s.agents);
  EXPECT_FALSE(decode_status("offline 42").online);
  EXPECT_THROW(decode_status("maybe 1"), core::Error);
  EXPECT_THROW(decode_status("online x1"), core::Error);
  EXPECT_THROW(decode_status("online"), core::Error);
}

TEST(MqttTopics, LayoutAndSafety) {
  EXPECT_EQ(inbox_topic("P", "c1", "Main-Container"), "coral/P/inbox/c1/Main-Container");
  EXPECT_EQ(inbox_filter("P", "c1"), "coral/P/inbox/c1/+");
  EXPECT_EQ(status_topic("P", "c1"), "coral/P/status/c1");
  EXPECT_EQ(last_level("coral/P/status/c1"), "c1");
  EXPECT_TRUE(is_topic_safe("robot-1.a_b"));
  for (std::string bad : {"", "a/b", "a+", "#", "a b", "a@b"})
    EXPECT_FALSE(is_topic_safe(bad)) << bad;
  EXPECT_THROW(require_topic_safe("a/b", "container name"), core::Error);
}

}  // namespace
}  // namespace coral::transport::mqtt
