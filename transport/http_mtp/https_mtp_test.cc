// The HTTP MTP over TLS (issue 33, part 1), platform to platform over real sockets with a
// throw-away PKI: a request→inform between two HTTPS ACCs that require each other's client
// certificates; a friend list that lets one platform in and keeps a stranger out (whose agent
// hears the AMS failure naming why); and a permission rule on the client certificate's subject.
#include <gtest/gtest.h>

#include <memory>
#include <string>

#include "net/testing/test_pki.h"
#include "platform/permissions.h"
#include "platform/test_util.h"
#include "transport/testing/ask_robot.h"
#include "transport/testing/http_platform.h"

namespace coral::transport::http_mtp {
namespace {

using net::testing::TestPki;
using testing::ask_robot;
using testing::HttpPlatform;

const TestPki& pki() {
  static TestPki instance;
  return instance;
}

// An ACC that shows `name`'s certificate and trusts `ca` / `friends` (files of the test PKI),
// requiring client certificates; its sender shows the same certificate.
HttpMtpOptions tls_as(const std::string& name, const std::string& ca, const std::string& friends) {
  HttpMtpOptions options;
  use_tls(options, {pki().crt(name), pki().key(name), ca.empty() ? "" : pki().crt(ca),
                    friends.empty() ? "" : pki().crt(friends), true});
  return options;
}

TEST(HttpsMtp, RequestAndInformBetweenTwoAccsThatRequireClientCertificates) {
  HttpPlatform robots("R", 0, tls_as("server", "ca", "")),
      broker("B", 0, tls_as("client", "ca", ""));
  ASSERT_EQ(robots.endpoint.url().rfind("https://127.0.0.1:", 0), 0u);
  testing::add_echo_robot(robots);
  const auto answer = ask_robot(broker, robots, "b1");
  EXPECT_EQ(answer.performative, acl::Performative::kInform);  // came back over B's HTTPS ACC
  EXPECT_EQ(robots.mtp.server_statistics().handshakes, 1u);
  EXPECT_EQ(broker.mtp.server_statistics().handshakes, 1u);
  // Kept alive: the second round trip needs no handshake.
  EXPECT_EQ(ask_robot(broker, robots, "b2").performative, acl::Performative::kInform);
  EXPECT_EQ(robots.mtp.server_statistics().handshakes, 1u);
}

TEST(HttpsMtp, AFriendListLetsItsFriendInAndAStrangerHearsWhyNot) {
  // R trusts only the friend's certificate; both callers trust R's through its CA.
  HttpPlatform robots("R", 0, tls_as("server", "", "friend"));
  HttpPlatform pal("P", 0, tls_as("friend", "ca", "server")),
      stranger("S", 0, tls_as("stranger", "ca", "server"));
  testing::add_echo_robot(robots);
  EXPECT_EQ(ask_robot(pal, robots, "p1").performative, acl::Performative::kInform);
  const auto refused = ask_robot(stranger, robots, "s1");
  EXPECT_EQ(refused.performative, acl::Performative::kFailure);
  EXPECT_NE(refused.content.find("https://127.0.0.1:"), std::string::npos) << refused.content;
  EXPECT_NE(refused.content.find("the peer refused this side's certificate"), std::string::npos)
      << refused.content;
  // The stranger heard the alert as soon as R's handshake thread sent it; R counts it after.
  EXPECT_TRUE(platform::testing::eventually(
      [&] { return robots.mtp.server_statistics().tls_failed == 1; }));
}

TEST(HttpsMtp, APermissionRuleOnTheCertificatesSubject) {
  auto options = tls_as("server", "ca", "friend");
  options.permissions = std::make_shared<platform::Permissions>(platform::Permissions::parse(
      R"({"default": "deny", "rules": [{"name": "the-broker-drives", "from": ["subject:CN=client"],
          "performatives": ["request"], "to": ["robot*"]}]})",
      "test"));
  HttpPlatform robots("R", 0, options);
  HttpPlatform broker("B", 0, tls_as("client", "ca", "server")),
      pal("P", 0, tls_as("friend", "ca", "server"));
  testing::add_echo_robot(robots);
  EXPECT_EQ(ask_robot(broker, robots, "b1").performative, acl::Performative::kInform);
  // The friend is let in by TLS, but no rule lets its certificate command the robot.
  const auto refused = ask_robot(pal, robots, "p1");
  EXPECT_EQ(refused.performative, acl::Performative::kRefuse);
  EXPECT_NE(refused.content.find("no rule lets p1@P send request to robot0"), std::string::npos)
      << refused.content;
}

}  // namespace
}  // namespace coral::transport::http_mtp
