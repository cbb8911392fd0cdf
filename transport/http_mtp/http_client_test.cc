// The HTTP MTP on the wire, against peers that speak exactly as JADE does (transport/testing/
// jade_peer.h) over real sockets: JADE's client reaching coral's ACC with the absolute-form
// target, coral reaching JADE's server (no Content-Length, kept alive), kept-alive connections
// the peer closed, a stalled peer beside a live one, order per sender and receiver; and the
// response reader on its own.
#include "transport/http_mtp/http_client.h"

#include <gtest/gtest.h>

#include <future>

#include "acl/string_codec.h"
#include "platform/test_util.h"
#include "transport/http_mtp/envelope.h"
#include "transport/http_mtp/http_mtp.h"
#include "transport/http_mtp/multipart.h"
#include "transport/testing/http_platform.h"
#include "transport/testing/jade_peer.h"
#include "transport/testing/mosquitto_broker.h"

namespace coral::transport::http_mtp {
namespace {

using namespace std::chrono_literals;
using platform::testing::collect_into;
using platform::testing::Inbox;
using platform::testing::LambdaAgent;
using testing::JadeLikeClient;
using testing::JadeLikeServer;
using testing::JadeServerMode;
using State = HttpResponseReader::State;

// ---- the response reader ----

TEST(HttpResponseReader, JadesUndelimitedAnswerThenTheNextOneGluedToItsBody) {
  HttpResponseReader reader;
  std::string wire =
      "HTTP/1.1 200 OK\r\nContent-Type: text/html\r\nCache-Control: no-cache\r\n"
      "Connection: Keep-Alive\r\n\r\n<html><body><h1>200 OK</h1></body></html>";
  ASSERT_EQ(reader.feed(wire), State::kComplete);
  EXPECT_EQ(reader.head().status, 200);
  EXPECT_EQ(reader.head().content_length, -1);
  EXPECT_FALSE(reader.head().closes);
  wire += "HTTP/1.1 404 Not Found\r\nConnection: Keep-Alive\r\n\r\n";
  reader.reset();
  ASSERT_EQ(reader.feed(wire), State::kComplete);
  EXPECT_EQ(reader.head().status, 404);
  EXPECT_EQ(reader.head().reason, "Not Found");
}

TEST(HttpResponseReader, FramedBodiesInPieces) {
  HttpResponseReader reader;
  std::string wire = "HTTP/1.1 100 Continue\r\n\r\nHTTP/1.1 200 OK\r\nContent-Length: 4\r\n\r\nOK";
  EXPECT_EQ(reader.feed(wire), State::kNeedMore);  // Two body bytes still to come.
  wire += "\r\nHTTP/1.1 201";
  EXPECT_EQ(reader.feed(wire), State::kComplete);
  EXPECT_EQ(reader.head().status, 200);
  EXPECT_EQ(wire, "HTTP/1.1 201");  // The next response stays in the buffer.

  reader.reset();
  wire = "HTTP/1.1 200 OK\r\nTransfer-Encoding: chunked\r\n\r\n3\r\nabc\r\n";
  EXPECT_EQ(reader.feed(wire), State::kNeedMore);
  wire += "0\r\n\r\n";
  EXPECT_EQ(reader.feed(wire), State::kComplete);
  EXPECT_TRUE(wire.empty());

  reader.reset();
  wire = "HTTP/1.0 200 OK\r\n\r\nbody until the end";
  EXPECT_EQ(reader.feed(wire), State::kNeedMore);
  EXPECT_TRUE(reader.head().closes);
  EXPECT_EQ(reader.end_of_stream(), State::kComplete);
}

TEST(HttpResponseReader, MalformedAnswersAreNamed) {
  auto error_of = [](std::string wire) {
    HttpResponseReader reader(256, 1024);
    EXPECT_EQ(reader.feed(wire), State::kError) << wire;
    return reader.error();
  };
  EXPECT_NE(error_of("HTTP/1.1 2x0 OK\r\n\r\n").find("malformed status line"), std::string::npos);
  EXPECT_NE(error_of("HTTP/1.1 200 OK\r\nContent-Length: -3\r\n\r\n").find("Content-Length"),
            std::string::npos);
  EXPECT_NE(error_of("HTTP/1.1 200 OK\r\nContent-Length: 5000\r\n\r\n").find("limit"),
            std::string::npos);
  EXPECT_NE(error_of("HTTP/1.1 200 OK\r\n" + std::string(300, 'x')).find("longer than 256"),
            std::string::npos);
  HttpResponseReader reader;
  std::string half = "HTTP/1.1 200 OK\r\nContent-Length: 10\r\n\r\nabc";
  EXPECT_EQ(reader.feed(half), State::kNeedMore);
  EXPECT_EQ(reader.end_of_stream(), State::kError);
  EXPECT_NE(reader.error().find("in the middle"), std::string::npos);
}

// ---- JADE's client → coral's ACC ----

TEST(HttpWire, JadesClientReachesTheAccAndReadsEveryAnswer) {
  Inbox inbox;  // Outlives the platform whose agent fills it.
  testing::HttpPlatform foreign("Foreign");
  foreign.platform.create_agent<LambdaAgent>("cpp", collect_into(inbox));
  auto capture =
      testing::read_jade_capture(std::string(CORAL_DATA_DIR) + "/jade_http_mtp_inform.txt");
  ASSERT_EQ(capture.request_line, "POST http://127.0.0.1:9000/acc HTTP/1.1");
  EXPECT_EQ(std::to_string(capture.body.size()), capture.headers["Content-Length"]);
  // JADE's exact bytes, addressed to this ACC (absolute form and Host name its port).
  const std::string authority = "127.0.0.1:" + std::to_string(foreign.endpoint.port);
  capture.request_line = "POST http://" + authority + "/acc HTTP/1.1";
  capture.headers["Host"] = authority;

  JadeLikeClient jade(foreign.endpoint.port);
  for (int i = 1; i <= 8; ++i) {
    jade.send(capture.bytes());
    std::vector<std::string> skipped;
    std::map<std::string, std::string> headers;
    auto status = jade.read_status(5s, &skipped, &headers);
    ASSERT_TRUE(status) << "answer " << i << " not found on the kept-alive connection";
    EXPECT_EQ(*status, 200);  // JADE counts only exactly 200 as delivered.
    // JADE keeps the connection when the header is missing or spelled exactly `Keep-Alive` (its
    // comparison is case-sensitive); anything else makes it reconnect for every message.
    EXPECT_TRUE(!headers.count("Connection") || headers["Connection"] == "Keep-Alive")
        << headers["Connection"];
    // Only the previous answer's body line, never a glued status line.
    EXPECT_LE(skipped.size(), 1u);
    ASSERT_TRUE(inbox.wait_for(static_cast<std::size_t>(i), 5s));
  }
  for (const auto& m : inbox.messages()) {
    EXPECT_EQ(m.content, "pong");
    EXPECT_EQ(m.sender->name, "ping0@TestPlatform");
  }
  // The origin form is served too; another path is not.
  capture.request_line = "POST /acc HTTP/1.1";
  jade.send(capture.bytes());
  EXPECT_EQ(jade.read_status(5s), 200);
  capture.request_line = "POST http://" + authority + "/other HTTP/1.1";
  jade.send(capture.bytes());
  EXPECT_EQ(jade.read_status(5s), 404);
}

// ---- coral → JADE's server ----

TEST(HttpWire, CoralReachesJadesServerWithoutWaitingForABody) {
  JadeLikeServer jade;
  Inbox inbox;  // Outlives the platform whose agent fills it.
  testing::HttpPlatform coral("A");
  auto sender = coral.platform.create_agent<LambdaAgent>("client", collect_into(inbox));
  const int n = 20;
  for (int i = 0; i < n; ++i) {
    acl::AclMessage request(acl::Performative::kRequest);
    request.sender = sender->aid();
    request.receivers = {acl::AgentId("ping@jade", {jade.url()})};
    request.content = "ping " + std::to_string(i);
    coral.platform.send(request);
  }
  // JADE's answers carry no Content-Length: were coral waiting for a body, this would take
  // its response time-out (10 s) per message.
  ASSERT_TRUE(jade.wait_for_requests(n, 5s)) << jade.requests().size() << " of " << n;
  ASSERT_TRUE(platform::testing::eventually([&] { return coral.mtp.sent_count() == n; }, 5s))
      << coral.mtp.sent_count();
  EXPECT_LE(jade.connections(), 4);  // Kept alive and reused.
  auto requests = jade.requests();
  for (int i = 0; i < n; ++i) {
    const auto& r = requests[static_cast<std::size_t>(i)];
    EXPECT_EQ(r.request_line, "POST /acc HTTP/1.1");
    EXPECT_EQ(r.headers.at("Host"), "127.0.0.1:" + std::to_string(jade.port()));
    EXPECT_EQ(r.headers.at("Connection"), "Keep-Alive");
    auto parts = parse_multipart(boundary_of(r.headers.at("Content-Type")), r.body);
    auto envelope = parse_envelope(parts.envelope);
    EXPECT_EQ(envelope.payload_length, parts.payload.size());
    // One sender, one receiver: in the order sent.
    EXPECT_EQ(acl::parse_message(parts.payload).content, "ping " + std::to_string(i));
  }
  EXPECT_TRUE(inbox.messages().empty());  // Delivered messages are never reported failed.
}

TEST(HttpWire, AFailedForwardReachesItsSender) {
  // Held, so that the platform's own ACC cannot be given the same port (the message would then
  // come back to it, over and over, instead of failing).
  const testing::RefusingPort refusing;
  const int dead_port = refusing.port();
  Inbox inbox;  // Outlives the platform whose agent fills it.
  testing::HttpPlatform coral("A");
  auto sender = coral.platform.create_agent<LambdaAgent>("client", collect_into(inbox));
  acl::AclMessage request(acl::Performative::kRequest);
  request.sender = sender->aid();
  request.receivers = {
      acl::AgentId("ping@jade", {"http://127.0.0.1:" + std::to_string(dead_port) + "/acc"})};
  request.reply_with = "r7";
  coral.platform.send(request);
  ASSERT_TRUE(inbox.wait_for(1, 5s));
  const acl::AclMessage failure = inbox.messages()[0];
  EXPECT_EQ(failure.performative, acl::Performative::kFailure);
  EXPECT_EQ(failure.in_reply_to, "r7");
  EXPECT_NE(failure.content.find("MTS-error"), std::string::npos) << failure.content;
  EXPECT_NE(failure.content.find(std::to_string(dead_port)), std::string::npos) << failure.content;
  EXPECT_NE(failure.content.find("refused"), std::string::npos) << failure.content;
}

// ---- the client alone ----

struct Result {
  std::promise<HttpOutcome> promise;
  std::future<HttpOutcome> future = promise.get_future();
  HttpClient::Callback callback() {
    return [this](const HttpOutcome& o) { promise.set_value(o); };
  }
};

HttpPost post_to(int port, const std::string& body, const std::string& key = "k") {
  HttpPost p;
  p.host = "127.0.0.1";
  p.port = port;
  p.target = "/acc";
  p.headers = {{"Content-Type", "text/plain"}};
  p.body = body;
  p.ordering_key = key;
  return p;
}

TEST(HttpWire, AKeptAliveConnectionThePeerClosedIsReopenedAndTheMessageSentOnce) {
  JadeLikeServer jade(JadeServerMode::kDropSecond);
  HttpClient client;
  Result first, second;
  client.post(post_to(jade.port(), "one"), first.callback());
  ASSERT_EQ(first.future.wait_for(5s), std::future_status::ready);
  EXPECT_TRUE(first.future.get().delivered);
  // The server closes the kept-alive connection when the second request comes, unread.
  client.post(post_to(jade.port(), "two"), second.callback());
  ASSERT_EQ(second.future.wait_for(5s), std::future_status::ready);
  HttpOutcome outcome = second.future.get();
  EXPECT_TRUE(outcome.delivered) << outcome.error;
  auto requests = jade.requests();
  ASSERT_EQ(requests.size(), 2u);
  EXPECT_EQ(requests[1].body, "two");
  EXPECT_EQ(requests[1].connection, 2);
  EXPECT_EQ(client.connections_opened(), 2u);

  // A peer that drops every connection after its answer: each message arrives exactly once.
  JadeLikeServer closing(JadeServerMode::kCloseAfterAnswer);
  for (int i = 0; i < 5; ++i) {
    Result r;
    client.post(post_to(closing.port(), std::to_string(i)), r.callback());
    ASSERT_EQ(r.future.wait_for(5s), std::future_status::ready);
    EXPECT_TRUE(r.future.get().delivered);
  }
  auto got = closing.requests();
  ASSERT_EQ(got.size(), 5u);
  for (int i = 0; i < 5; ++i) EXPECT_EQ(got[static_cast<std::size_t>(i)].body, std::to_string(i));
}

TEST(HttpWire, AStalledPeerNeverHoldsUpAnother) {
  JadeLikeServer stalled(JadeServerMode::kNeverAnswer), live;
  HttpClientOptions options;
  options.response_timeout = 1500ms;
  HttpClient client(options);
  std::vector<std::unique_ptr<Result>> stuck;
  for (int i = 0; i < 6; ++i) {  // More than its connections: some wait in its queue.
    stuck.push_back(std::make_unique<Result>());
    client.post(post_to(stalled.port(), "s", "key" + std::to_string(i)), stuck.back()->callback());
  }
  ASSERT_TRUE(stalled.wait_for_requests(4, 5s));
  Result fine;
  client.post(post_to(live.port(), "hello"), fine.callback());
  ASSERT_EQ(fine.future.wait_for(1000ms), std::future_status::ready);
  EXPECT_TRUE(fine.future.get().delivered);
  // The stalled peer's requests are still pending, then fail naming why.
  EXPECT_EQ(stuck[0]->future.wait_for(0ms), std::future_status::timeout);
  EXPECT_EQ(stalled.connections(), 4);  // max_connections_per_peer
  for (auto& r : stuck) {
    ASSERT_EQ(r->future.wait_for(10s), std::future_status::ready);
    HttpOutcome o = r->future.get();
    EXPECT_FALSE(o.delivered);
    EXPECT_NE(o.error.find("no answer within 1500 ms"), std::string::npos) << o.error;
  }
}

TEST(HttpWire, ManySendersAtOnceKeepTheirOwnOrder) {
  JadeLikeServer jade;
  HttpClient client;
  const int senders = 4, each = 25;
  std::vector<std::unique_ptr<Result>> results;
  for (int i = 0; i < each; ++i)
    for (int s = 0; s < senders; ++s) {
      results.push_back(std::make_unique<Result>());
      client.post(post_to(jade.port(), std::to_string(s) + ":" + std::to_string(i),
                          "sender" + std::to_string(s)),
                  results.back()->callback());
    }
  for (auto& r : results) {
    ASSERT_EQ(r->future.wait_for(5s), std::future_status::ready);
    EXPECT_TRUE(r->future.get().delivered);
  }
  std::vector<int> next(senders, 0);
  for (const auto& r : jade.requests()) {
    int s = std::stoi(r.body.substr(0, r.body.find(':')));
    EXPECT_EQ(std::stoi(r.body.substr(r.body.find(':') + 1)), next[static_cast<std::size_t>(s)]++);
  }
  EXPECT_EQ(next, std::vector<int>(senders, each));
  EXPECT_GT(jade.connections(), 1);  // Different senders went side by side.
  EXPECT_LE(jade.connections(), 4);
}

TEST(HttpWire, NothingListeningIsNamed) {
  HttpClient client;
  Result r;
  const testing::RefusingPort refusing;
  const int port = refusing.port();
  client.post(post_to(port, "x"), r.callback());
  ASSERT_EQ(r.future.wait_for(5s), std::future_status::ready);
  HttpOutcome o = r.future.get();
  EXPECT_FALSE(o.delivered);
  EXPECT_EQ(o.error,
            "cannot reach http://127.0.0.1:" + std::to_string(port) + ": Connection refused");
  client.stop();
  Result late;
  client.post(post_to(port, "y"), late.callback());
  ASSERT_EQ(late.future.wait_for(0ms), std::future_status::ready);
  EXPECT_EQ(late.future.get().error, "the HTTP client stopped");
}

}  // namespace
}  // namespace coral::transport::http_mtp
