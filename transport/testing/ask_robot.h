#pragma once
/// \file
/// For the HTTP MTP's gtest tests: a request from a new agent of one testing platform to robot0
/// of another (transport/testing/http_platform.h), over the ACCs, and the first answer.

#include <gtest/gtest.h>

#include <chrono>
#include <deque>
#include <string>

#include "platform/test_util.h"
#include "transport/testing/http_platform.h"

namespace coral::transport::testing {

/// Sends "drive" as a request from a new agent `name` of `from` (its conversation-id) to
/// robot0 of `to`; the first message that comes back (expected within `timeout`), or a
/// not-understood when none did.
inline acl::AclMessage ask_robot(HttpPlatform& from, HttpPlatform& to, const std::string& name,
                                 std::chrono::milliseconds timeout = std::chrono::seconds(15)) {
  // Outlives the agent, which stays on its platform: a message may still reach it after its
  // answer (the failure of a request whose 200 the answer overtook, when the platform stops).
  static std::deque<platform::testing::Inbox> inboxes;
  auto& inbox = inboxes.emplace_back();
  auto client = from.platform.create_agent<platform::testing::LambdaAgent>(
      name, platform::testing::collect_into(inbox));
  acl::AclMessage request(acl::Performative::kRequest);
  request.sender = client->aid();
  request.receivers = {acl::AgentId("robot0@" + to.platform.name(), {to.endpoint.url()})};
  request.content = "drive";
  request.conversation_id = name;
  from.platform.send(request);
  EXPECT_TRUE(inbox.wait_for(1, timeout)) << name;
  auto messages = inbox.messages();
  return messages.empty() ? acl::AclMessage(acl::Performative::kNotUnderstood) : messages[0];
}

}  // namespace coral::transport::testing
