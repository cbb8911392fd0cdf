// The dashboard server over real sockets: the page and its assets, the JSON views, 400 for bad
// query parameters, the sniffer seeing a real fipa-request conversation, and clients that
// disconnect mid-stream.
#include "web/dashboard.h"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <condition_variable>
#include <functional>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include <gtest/gtest.h>
#include <httplib.h>
#include <nlohmann/json.hpp>

#include "net/testing/raw_connection.h"
#include "platform/container.h"
#include "platform/protocols/request_initiator.h"
#include "platform/protocols/request_responder.h"
#include "platform/test_util.h"

namespace coral::web {
namespace {

using namespace std::chrono_literals;
using platform::testing::eventually;

/// A small live scene for the dashboard: a dispatcher in the main container sends a worker in
/// container "workers" a fipa-request every 50 ms, which it agrees to and informs of; the DF
/// holds both; frames of three robots on circles go to the dashboard every `frame_period`.
class Scene {
 public:
  Scene(platform::Platform& platform, Dashboard& dashboard, std::chrono::milliseconds frame_period)
      : frames_([this, &dashboard, frame_period] { publish(dashboard, frame_period); }) {
    platform::SchedulerOptions one;
    one.threads = 1;
    auto& workers = platform.create_container("workers", one);
    worker_ =
        workers.create_agent<platform::testing::LambdaAgent>("worker", [](platform::Agent& a) {
          register_service(a, "worker");
          platform::RequestResponder::Handlers h;
          h.request = [](const acl::AclMessage& r) -> platform::RequestResponder::Response {
            return r.create_reply(acl::Performative::kAgree);
          };
          h.result = [](const acl::AclMessage& r, const acl::AclMessage*) {
            acl::AclMessage inform = r.create_reply(acl::Performative::kInform);
            inform.content = "((done " + r.content + "))";
            return std::optional<acl::AclMessage>(inform);
          };
          a.add_behaviour(std::make_unique<platform::RequestResponder>(h));
        });
    dispatcher_ =
        platform.create_agent<platform::testing::LambdaAgent>("dispatcher", [](platform::Agent& a) {
          register_service(a, "dispatcher");
          a.add_behaviour(std::make_unique<platform::LambdaCyclic>([&a](platform::Behaviour& self) {
            acl::AclMessage request(acl::Performative::kRequest);
            request.receivers = {a.platform().make_aid("worker")};
            request.protocol = platform::kFipaRequest;
            request.conversation_id = a.new_conversation_id();
            request.content = "(go-to goal-1)";
            a.add_behaviour(std::make_unique<platform::RequestInitiator>(request));
            self.block(50ms);
          }));
        });
  }
  ~Scene() {
    {
      std::lock_guard lock(mutex_);
      stopping_ = true;
    }
    wake_.notify_all();
    frames_.join();
  }

 private:
  static void register_service(platform::Agent& a, const std::string& type) {
    platform::DfAgentDescription d;
    d.name = a.aid();
    platform::ServiceDescription service;
    service.name = a.local_name();
    service.type = type;
    d.services = {service};
    a.platform().df().register_agent(d);
  }
  void publish(Dashboard& dashboard, std::chrono::milliseconds period) {
    std::unique_lock lock(mutex_);
    for (int frame = 0; !stopping_; ++frame) {
      ArenaSnapshot snapshot;
      snapshot.title = "test scene";
      for (int r = 0; r < 3; ++r) {
        ArenaRobot robot;
        robot.id = "robot-" + std::to_string(r + 1);
        robot.x = 200 + 50 * std::cos(0.1 * frame + r);
        robot.y = 200 + 50 * std::sin(0.1 * frame + r);
        snapshot.robots.push_back(robot);
      }
      lock.unlock();
      dashboard.publish_arena(snapshot);
      lock.lock();
      wake_.wait_for(lock, period, [this] { return stopping_; });
    }
  }

  std::mutex mutex_;
  std::condition_variable wake_;
  bool stopping_ = false;
  std::shared_ptr<platform::Agent> worker_, dispatcher_;
  std::thread frames_;
};

/// Opens a TCP connection to 127.0.0.1:port and sends `request`; returns the socket.
int connect_and_send(int port, const std::string& request) {
  int fd = socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_port = htons(static_cast<uint16_t>(port));
  inet_pton(AF_INET, "127.0.0.1", &address.sin_addr);
  EXPECT_EQ(connect(fd, reinterpret_cast<sockaddr*>(&address), sizeof address), 0);
  EXPECT_EQ(send(fd, request.data(), request.size(), 0), static_cast<ssize_t>(request.size()));
  return fd;
}

/// Reads from `fd` until `needle` was seen (or 5 s); returns what was read.
std::string read_until(int fd, const std::string& needle) {
  std::string got;
  timeval timeout{5, 0};
  setsockopt(fd, SOL_SOCKET, SO_RCVTIMEO, &timeout, sizeof timeout);
  char buffer[4096];
  while (got.find(needle) == std::string::npos) {
    ssize_t n = recv(fd, buffer, sizeof buffer, 0);
    if (n <= 0) break;
    got.append(buffer, static_cast<size_t>(n));
  }
  return got;
}

TEST(Dashboard, PicksAFreePortAndServesTheEmbeddedPage) {
  Dashboard dashboard("127.0.0.1", 0);
  ASSERT_GT(dashboard.port(), 0);
  EXPECT_EQ(dashboard.url(), "http://127.0.0.1:" + std::to_string(dashboard.port()) + "/");
  httplib::Client client("127.0.0.1", dashboard.port());
  auto page = client.Get("/");
  ASSERT_TRUE(page);
  EXPECT_EQ(page->status, 200);
  EXPECT_NE(page->body.find("coral dashboard"), std::string::npos);
  auto script = client.Get("/dashboard.js");
  ASSERT_TRUE(script);
  EXPECT_EQ(script->get_header_value("Content-Type"), "text/javascript; charset=utf-8");
  EXPECT_NE(script->body.find("EventSource"), std::string::npos);
  EXPECT_EQ(client.Get("/no-such-file")->status, 404);
}

TEST(Dashboard, BadQueryParametersAre400WithAMessage) {
  Dashboard dashboard("127.0.0.1", 0);
  httplib::Client client("127.0.0.1", dashboard.port());
  struct Case {
    const char* path;
    const char* says;
  } cases[] = {
      {"/api/messages?limit=abc", "\"limit\" must be an integer from 1 to 5000, not \"abc\""},
      {"/api/messages?limit=0", "\"limit\""},
      {"/api/messages?after=-3", "\"after\""},
      {"/api/messages?colour=red", "unknown query parameter \"colour\""},
      {"/api/runs?episodes_per_block=0", "\"episodes_per_block\""},
      {"/api/arena?x=1", "this path takes none"},
      {"/events?after=99999999", "\"after\" must be an integer from 0 to 0"},
  };
  for (const auto& c : cases) {
    auto response = client.Get(c.path);
    ASSERT_TRUE(response) << c.path;
    EXPECT_EQ(response->status, 400) << c.path;
    EXPECT_NE(response->body.find(c.says), std::string::npos) << c.path << ": " << response->body;
  }
  EXPECT_EQ(client.Get("/api/messages?limit=10&agent=x")->status, 200);
}

// Issue 19: slow or hostile clients on the lab network do not hold the dashboard up.
TEST(Dashboard, HalfOpenConnectionsDoNotHoldItUpAndOversizeHeadsAreRefused) {
  Dashboard dashboard("127.0.0.1", 0);
  std::vector<net::testing::RawConnection> slow;
  for (int i = 0; i < 20; ++i) {
    slow.emplace_back(dashboard.port());
    ASSERT_TRUE(slow.back().send("GET /api/platform HTTP/1.1\r\nHost: x\r\n"));
  }
  net::testing::RawConnection client(dashboard.port());
  const auto start = std::chrono::steady_clock::now();
  ASSERT_TRUE(client.send("GET /api/platform HTTP/1.1\r\nHost: x\r\n\r\n"));
  auto response = client.read_response(5s);
  ASSERT_TRUE(response);
  EXPECT_LT(std::chrono::steady_clock::now() - start, 1s);
  EXPECT_EQ(net::testing::status_of(*response), 200) << *response;
  net::testing::RawConnection big(dashboard.port());
  ASSERT_TRUE(big.send("GET / HTTP/1.1\r\nCookie: " + std::string(40000, 'c') + "\r\n\r\n"));
  auto refused = big.read_response(5s);
  ASSERT_TRUE(refused);
  EXPECT_EQ(net::testing::status_of(*refused), 431) << refused->substr(0, 200);
  net::testing::RawConnection post(dashboard.port());
  ASSERT_TRUE(post.send("POST /api/platform HTTP/1.1\r\nContent-Length: 1000000\r\n\r\n"));
  refused = post.read_response(5s);
  ASSERT_TRUE(refused);
  EXPECT_EQ(net::testing::status_of(*refused), 413) << *refused;
}

TEST(Dashboard, RefusesAnAddressItCannotBind) {
  Dashboard first("127.0.0.1", 0);
  EXPECT_THROW(Dashboard("127.0.0.1", first.port()), core::Error);
  EXPECT_THROW(Dashboard("127.0.0.1", 70000), core::Error);
}

TEST(Dashboard, SniffsARequestAgreeInformAndShowsThePlatform) {
  platform::Platform platform;
  Dashboard dashboard("127.0.0.1", 0);
  dashboard.attach(platform);
  Scene scene(platform, dashboard, 50ms);
  httplib::Client client("127.0.0.1", dashboard.port());
  std::string conversation;
  ASSERT_TRUE(eventually([&] {
    auto rows = nlohmann::json::parse(client.Get("/api/messages?limit=5000")->body)["messages"];
    for (const auto& row : rows) {
      if (row["performative"] != "inform") continue;
      conversation = row["conversation_id"];
      return true;
    }
    return false;
  }));
  auto rows = nlohmann::json::parse(
      client.Get("/api/messages?conversation=" + conversation)->body)["messages"];
  std::vector<std::string> acts;
  for (const auto& row : rows) acts.push_back(row["performative"]);
  EXPECT_EQ(acts, (std::vector<std::string>{"request", "agree", "inform"}));
  EXPECT_EQ(rows[0]["sender"], "dispatcher@coral");
  EXPECT_EQ(rows[0]["protocol"], "fipa-request");

  auto view = nlohmann::json::parse(client.Get("/api/platform")->body);
  EXPECT_EQ(view["name"], "coral");
  EXPECT_EQ(view["containers"].size(), 2u);  // main + workers
  EXPECT_EQ(view["df"].size(), 2u);          // dispatcher + worker
  auto arena = nlohmann::json::parse(client.Get("/api/arena")->body);
  EXPECT_EQ(arena["snapshot"]["robots"].size(), 3u);
  EXPECT_FALSE(arena["trails"]["robot-1"].empty());
}

TEST(Dashboard, SurvivesClientsThatDisconnectMidStream) {
  platform::Platform platform;
  DashboardOptions options;
  options.max_streams = 4;
  options.keepalive = 100ms;
  Dashboard dashboard("127.0.0.1", 0, options);
  dashboard.attach(platform);
  Scene scene(platform, dashboard, 20ms);
  // Many more clients than stream slots, each leaving after its first arena event: each slot
  // must be given back, or later clients would get 503.
  for (int i = 0; i < 12; ++i) {
    int fd = connect_and_send(dashboard.port(), "GET /events HTTP/1.1\r\nHost: x\r\n\r\n");
    std::string got = read_until(fd, "event: arena");
    ASSERT_NE(got.find("200 OK"), std::string::npos)
        << "client " << i << ": " << got.substr(0, 200);
    ASSERT_NE(got.find("event: arena"), std::string::npos) << "client " << i;
    if (i % 2) shutdown(fd, SHUT_RDWR);  // half leave abruptly, half just close
    close(fd);
  }
  // A client that never reads: the server must not hang on it.
  int stuck = connect_and_send(dashboard.port(), "GET /events HTTP/1.1\r\nHost: x\r\n\r\n");
  httplib::Client client("127.0.0.1", dashboard.port());
  auto response = client.Get("/api/platform");
  ASSERT_TRUE(response);
  EXPECT_EQ(response->status, 200);
  close(stuck);
  int fd = connect_and_send(dashboard.port(), "GET /events HTTP/1.1\r\nHost: x\r\n\r\n");
  EXPECT_NE(read_until(fd, "event: arena").find("event: arena"), std::string::npos);
  close(fd);
}

}  // namespace
}  // namespace coral::web
