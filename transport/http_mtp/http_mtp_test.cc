// The HTTP MTP: JADE's capture parsed byte for byte, a request between two coral platforms over
// real HTTP, malformed bodies answered with 4xx.
#include "transport/http_mtp/http_mtp.h"

#include <gtest/gtest.h>
#include <httplib.h>

#include <fstream>
#include <sstream>

#include "acl/string_codec.h"
#include "core/error.h"
#include "net/testing/raw_connection.h"
#include "platform/test_util.h"
#include "transport/http_mtp/multipart.h"
#include "transport/ping_agent.h"
#include "transport/testing/http_platform.h"
#include "transport/testing/jade_peer.h"
#include "transport/testing/mosquitto_broker.h"

namespace coral::transport::http_mtp {
namespace {

using namespace std::chrono_literals;
using platform::testing::collect_into;
using platform::testing::Inbox;
using platform::testing::LambdaAgent;

struct Wire {
  std::map<std::string, std::string> headers;
  std::string body;
  std::string payload_as_shown;
};

Wire jade_capture() {
  auto capture =
      testing::read_jade_capture(std::string(CORAL_DATA_DIR) + "/jade_http_mtp_inform.txt");
  return {capture.headers, capture.body, capture.payload};
}

TEST(HttpMtp, JadeCaptureParsesByteForByte) {
  Wire wire = jade_capture();
  // The Content-Length JADE sent is exactly the reconstructed body.
  EXPECT_EQ(std::to_string(wire.body.size()), wire.headers["Content-Length"]);
  std::string boundary = boundary_of(wire.headers["Content-Type"]);
  EXPECT_EQ(boundary, "f3aae424c3aa4d0e414db3b1276d5cc");
  MultipartBody parts = parse_multipart(boundary, wire.body);
  EXPECT_EQ(parts.payload, wire.payload_as_shown);
  Envelope e = parse_envelope(parts.envelope);
  ASSERT_EQ(e.to.size(), 1u);
  EXPECT_EQ(e.to[0].name, "cpp@Foreign");
  EXPECT_EQ(e.to[0].addresses, std::vector<std::string>{"http://127.0.0.1:9000/acc"});
  ASSERT_TRUE(e.from);
  EXPECT_EQ(e.from->name, "ping0@TestPlatform");
  EXPECT_EQ(e.from->addresses, std::vector<std::string>{"http://127.0.0.1:7778/acc"});
  EXPECT_EQ(e.acl_representation, "fipa.acl.rep.string.std");
  ASSERT_TRUE(e.payload_length);
  EXPECT_EQ(*e.payload_length, 365u);
  EXPECT_EQ(parts.payload.size(), 365u);
  EXPECT_EQ(e.date, "20261212Z123501308");
  ASSERT_EQ(e.intended_receivers.size(), 1u);
  EXPECT_EQ(e.intended_receivers[0].name, "cpp@Foreign");
  acl::AclMessage m = acl::parse_message(parts.payload);
  EXPECT_EQ(m.performative, acl::Performative::kInform);
  EXPECT_EQ(m.sender->name, "ping0@TestPlatform");
  EXPECT_EQ(m.content, "pong");
  EXPECT_EQ(m.reply_with, "cpp@Foreign1797078901308");
  EXPECT_EQ(m.in_reply_to, "r1");
  EXPECT_EQ(m.conversation_id, "c1");
  EXPECT_EQ(m.protocol, "fipa-request");

  // Our own envelope and body read back the same way.
  Envelope again = parse_envelope(envelope_to_xml(e));
  EXPECT_EQ(again, e);
  MultipartBody rebuilt =
      parse_multipart("b1", build_multipart("b1", parts.envelope, parts.payload));
  EXPECT_EQ(rebuilt.envelope, parts.envelope);
  EXPECT_EQ(rebuilt.payload, parts.payload);
}

TEST(HttpMtp, HandlePostDeliversTheCaptureToItsReceiver) {
  platform::PlatformOptions po;
  po.name = "Foreign";
  po.scheduler.threads = 1;
  platform::Platform foreign(po);
  Inbox inbox;
  foreign.create_agent<LambdaAgent>("cpp", collect_into(inbox));
  HttpMtp mtp(foreign, {"127.0.0.1", 9000});  // Not started: handle_post only.
  Wire wire = jade_capture();
  AccResponse r = mtp.handle_post(wire.headers["Content-Type"], wire.body);
  EXPECT_EQ(r.status, 200) << r.message;
  ASSERT_TRUE(inbox.wait_for(1, 10s));
  EXPECT_EQ(inbox.messages()[0].content, "pong");
}

TEST(HttpMtp, RequestBetweenTwoPlatformsAndMalformedBodies) {
  Inbox inbox;  // Outlives the platforms whose agent fills it.
  testing::HttpPlatform http_a("A"), http_b("B");
  platform::Platform& a = http_a.platform;
  platform::Platform& b = http_b.platform;
  const Endpoint& eb = http_b.endpoint;
  b.create_agent<PingAgent>("ping");
  auto client = a.create_agent<LambdaAgent>("client", collect_into(inbox));
  acl::AclMessage request(acl::Performative::kRequest);
  request.sender = client->aid();
  request.receivers = {acl::AgentId("ping@B", {eb.url()})};
  request.content = "ping";
  request.conversation_id = "x1";
  request.reply_with = "r1";
  a.send(request);
  ASSERT_TRUE(inbox.wait_for(1, 10s));
  auto reply = inbox.messages()[0];
  EXPECT_EQ(reply.performative, acl::Performative::kInform);
  EXPECT_EQ(reply.content, "pong");
  EXPECT_EQ(reply.in_reply_to, "r1");
  EXPECT_EQ(reply.sender->name, "ping@B");

  // An unknown agent on B: B's AMS failure comes back over HTTP.
  request.receivers = {acl::AgentId("ghost@B", {eb.url()})};
  a.send(request);
  ASSERT_TRUE(inbox.wait_for(2, 10s));
  EXPECT_EQ(inbox.messages()[1].performative, acl::Performative::kFailure);

  httplib::Client http(eb.host, eb.port);
  auto post = [&](const std::string& type, const std::string& body) {
    auto res = http.Post("/acc", body, type.c_str());
    return res ? res->status : -1;
  };
  std::string good_type = content_type_for("zz");
  EXPECT_EQ(post("text/plain", "hello"), 415);
  EXPECT_EQ(post(good_type, "no delimiter at all"), 400);
  EXPECT_EQ(post(good_type, "--zz\r\nContent-Type: application/xml\r\n\r\n<envelope>"), 400);
  EXPECT_EQ(post(good_type, build_multipart("zz", "<envelope><params>", "(inform)")), 400);
  EXPECT_EQ(post(good_type,
                 build_multipart(
                     "zz",
                     "<?xml version=\"1.0\"?><envelope><params "
                     "index=\"1\"><to><agent-identifier><name>ping@B</name></agent-identifier></"
                     "to><acl-representation>fipa.acl.rep.string.std</"
                     "acl-representation><payload-length>99</payload-length></params></envelope>",
                     "(inform)")),
            400);
  EXPECT_EQ(
      post(good_type,
           build_multipart("zz",
                           "<?xml version=\"1.0\"?><envelope><params "
                           "index=\"1\"><to><agent-identifier><name>ping@B</name></"
                           "agent-identifier></to><acl-representation>fipa.acl.rep.string.std</"
                           "acl-representation></params></envelope>",
                           "(inform :content")),
      400);
  EXPECT_EQ(post(good_type, build_multipart("zz", std::string(100, '<'), "x")), 400);
  // Still serving after all that.
  request.receivers = {acl::AgentId("ping@B", {eb.url()})};
  a.send(request);
  ASSERT_TRUE(inbox.wait_for(3, 10s));
  EXPECT_EQ(inbox.messages()[2].content, "pong");
}

// Issue 19: twenty half-open connections (a request line and one header, then nothing) blocked
// cpp-httplib's ACC entirely; a valid request→inform must still come back at once, and a POST
// announcing an absurd Content-Length is refused on its head.
TEST(HttpMtp, HalfOpenConnectionsDoNotSilenceTheAcc) {
  Inbox inbox;  // Outlives the platforms whose agent fills it.
  testing::HttpPlatform http_a("A"), http_b("B");
  http_b.platform.create_agent<PingAgent>("ping");
  auto client = http_a.platform.create_agent<LambdaAgent>("client", collect_into(inbox));
  std::vector<net::testing::RawConnection> slow;
  for (int i = 0; i < 20; ++i) {
    slow.emplace_back(http_b.endpoint.port);
    ASSERT_TRUE(slow.back().send("POST /acc HTTP/1.1\r\nHost: 127.0.0.1\r\n"));
  }
  acl::AclMessage request(acl::Performative::kRequest);
  request.sender = client->aid();
  request.receivers = {acl::AgentId("ping@B", {http_b.endpoint.url()})};
  request.content = "ping";
  const auto start = std::chrono::steady_clock::now();
  http_a.platform.send(request);
  ASSERT_TRUE(inbox.wait_for(1, 10s));
  EXPECT_LT(std::chrono::steady_clock::now() - start, 2s);
  EXPECT_EQ(inbox.messages()[0].content, "pong");

  net::testing::RawConnection big(http_b.endpoint.port);
  ASSERT_TRUE(
      big.send("POST http://127.0.0.1/acc HTTP/1.1\r\nHost: 127.0.0.1\r\n"
               "Content-Type: multipart/mixed\r\nContent-Length: 99999999999\r\n\r\n"));
  auto refused = big.read_response(5s);
  ASSERT_TRUE(refused);
  EXPECT_EQ(net::testing::status_of(*refused), 413) << *refused;
  EXPECT_EQ(http_b.mtp.server_statistics().refused, 1u);
  EXPECT_GE(http_b.mtp.server_statistics().open, 20u);  // the slow ones are still there
}

TEST(HttpMtp, EndpointsAndUrls) {
  EXPECT_EQ(parse_endpoint("127.0.0.1:7778").url(), "http://127.0.0.1:7778/acc");
  EXPECT_THROW(parse_endpoint("localhost"), core::Error);
  EXPECT_THROW(parse_endpoint("h:99999"), core::Error);
  auto u = parse_url("http://h:81/acc");
  ASSERT_TRUE(u);
  EXPECT_EQ(u->first.port, 81);
  EXPECT_EQ(u->second, "/acc");
  EXPECT_FALSE(parse_url("mqtt://h"));
}

}  // namespace
}  // namespace coral::transport::http_mtp
