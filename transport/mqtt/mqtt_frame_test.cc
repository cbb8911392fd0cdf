// The MQTT framing and status codec: round trips and every malformed input named.
#include "transport/mqtt/mqtt_frame.h"

#include <gtest/gtest.h>

#include "core/error.h"

namespace coral::transport::mqtt {
namespace {

TEST(MqttFrame, RoundTripKeepsMessageAndReceivers) {
  acl::AclMessage m(acl::Performative::kRequest);
  m.sender = acl::AgentId("a@P");
  m.receivers = {acl::AgentId("b@P"), acl::AgentId("c@P")};
  m.content = "ping \"quoted\"\nline";
  m.conversation_id = "c1";
  std::string payload = encode_frame(m, {"b@P"});
  EXPECT_EQ(payload.rfind("CORAL/1 b@P\n(request", 0), 0u) << payload;
  Frame frame = decode_frame(payload);
  EXPECT_EQ(frame.receivers, std::vector<std::string>{"b@P"});
  EXPECT_EQ(frame.message, m);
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
  EXPECT_NE(message_of("").find("no envelope line"), std::string::npos);
  EXPECT_NE(message_of("HELLO b@P\n(inform)").find("CORAL/1"), std::string::npos);
  EXPECT_NE(message_of("CORAL/1\n(inform)").find("no receiver"), std::string::npos);
  EXPECT_NE(message_of("CORAL/1 b@P\n(inform :content").find("ACL message"), std::string::npos);
  EXPECT_NE(message_of(std::string("CORAL/1 b@P\n\0\xff(", 16)).find("ACL"), std::string::npos);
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
  for (std::string bad : {"", "a/b", "a+", "#", "a b", "a@b"}) EXPECT_FALSE(is_topic_safe(bad)) << bad;
  EXPECT_THROW(require_topic_safe("a/b", "container name"), core::Error);
}

}  // namespace
}  // namespace coral::transport::mqtt
