// The ACC's permissions over real sockets (platform/permissions.h, issue 33 part 3): a platform
// whose robot only the broker's platform may command.
#include <gtest/gtest.h>

#include <memory>
#include <string>

#include "platform/permissions.h"
#include "platform/test_util.h"
#include "transport/testing/ask_robot.h"
#include "transport/testing/http_platform.h"

namespace coral::transport::http_mtp {
namespace {

using platform::testing::Counter;
using platform::testing::LambdaAgent;
using testing::ask_robot;
using testing::HttpPlatform;

TEST(AccPermissions, OnlyThePermittedPlatformCommandsTheRobot) {
  HttpMtpOptions options;
  options.permissions = std::make_shared<platform::Permissions>(platform::Permissions::parse(
      R"({"default": "deny", "rules": [{"name": "broker-drives", "from": ["platform:B"],
          "performatives": ["request"], "to": ["robot*"]}]})",
      "test"));
  HttpPlatform robots("R", 0, options), broker("B"), stranger("S");
  Counter heard;
  robots.platform.create_agent<LambdaAgent>("robot0", [&heard](platform::Agent& agent) {
    agent.add_behaviour(std::make_unique<platform::LambdaCyclic>([&](platform::Behaviour& b) {
      auto m = agent.receive();
      if (!m) return b.block();
      heard.add();
      agent.send(m->create_reply(acl::Performative::kInform));
    }));
  });
  const auto allowed = ask_robot(broker, robots, "b1");
  EXPECT_EQ(allowed.performative, acl::Performative::kInform);
  const auto refused = ask_robot(stranger, robots, "s1");
  EXPECT_EQ(refused.performative, acl::Performative::kRefuse);
  EXPECT_EQ(refused.sender->name, "robot0@R");
  EXPECT_EQ(refused.conversation_id, "s1");
  EXPECT_EQ(refused.content, "((unauthorised \"no rule lets s1@S send request to robot0\"))");
  // The refused request never reached the robot; the next permitted one does.
  EXPECT_EQ(ask_robot(broker, robots, "b2").performative, acl::Performative::kInform);
  EXPECT_EQ(heard.value(), 2);
  EXPECT_EQ(options.permissions->permitted(), 2u);
  EXPECT_EQ(options.permissions->refused(), 1u);
}

}  // namespace
}  // namespace coral::transport::http_mtp
