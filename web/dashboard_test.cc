// The dashboard server over real sockets: the page and its assets, the JSON views, 400 for bad
// query parameters, the sniffer seeing a real fipa-request conversation, and clients that
// disconnect mid-stream.
#include "web/dashboard.h"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <functional>
#include <string>
#include <thread>

#include <gtest/gtest.h>
#include <httplib.h>
#include <nlohmann/json.hpp>

#include "platform/test_util.h"
#include "web/showcase_scene.h"

namespace coral::web {
namespace {

using namespace std::chrono_literals;
using platform::testing::eventually;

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

TEST(Dashboard, RefusesAnAddressItCannotBind) {
  Dashboard first("127.0.0.1", 0);
  EXPECT_THROW(Dashboard("127.0.0.1", first.port()), core::Error);
  EXPECT_THROW(Dashboard("127.0.0.1", 70000), core::Error);
}

TEST(Dashboard, SniffsTheShowcaseRequestAgreeInformAndShowsThePlatform) {
  platform::Platform platform;
  Dashboard dashboard("127.0.0.1", 0);
  dashboard.attach(platform);
  ShowcaseOptions options;
  options.request_period = 100ms;
  options.frame_period = 50ms;
  options.speed = 40;
  ShowcaseScene scene(
      platform, [&](const ArenaSnapshot& frame) { dashboard.publish_arena(frame); }, options);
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
  EXPECT_EQ(rows[0]["sender"], "showcase-dispatcher@coral");
  EXPECT_EQ(rows[0]["protocol"], "fipa-request");

  auto view = nlohmann::json::parse(client.Get("/api/platform")->body);
  EXPECT_EQ(view["name"], "coral");
  EXPECT_EQ(view["containers"].size(), 4u);  // main + one per robot
  EXPECT_EQ(view["df"].size(), 4u);          // dispatcher + 3 robots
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
  ShowcaseOptions scene_options;
  scene_options.frame_period = 20ms;
  ShowcaseScene scene(
      platform, [&](const ArenaSnapshot& frame) { dashboard.publish_arena(frame); }, scene_options);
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
