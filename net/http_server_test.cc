// The server under abuse, over real sockets on loopback: half-open connections do not delay a
// valid request, oversize requests are refused on their head, deadlines close slow clients, the
// cap drops idle and slow connections first, and streams end when their client goes.
#include "net/http_server.h"

#include <gtest/gtest.h>

#include <future>
#include <latch>
#include <vector>

#include "core/error.h"
#include "net/testing/raw_connection.h"

namespace coral::net {
namespace {

using namespace std::chrono_literals;
using testing::RawConnection;
using testing::status_of;
using Clock = std::chrono::steady_clock;

HttpResponse echo(const HttpRequest& request) {
  return HttpResponse::text(200, request.method + " " + request.path + " " + request.body);
}

const std::string kPost = "POST /acc HTTP/1.1\r\nHost: x\r\nContent-Length: 4\r\n\r\nping";

TEST(HttpServer, HalfOpenConnectionsDoNotDelayAValidRequest) {
  HttpServer server(echo);
  server.start("127.0.0.1", 0);
  std::vector<RawConnection> slow;
  for (int i = 0; i < 20; ++i) {
    slow.emplace_back(server.port());
    ASSERT_TRUE(slow.back().send("POST /acc HTTP/1.1\r\nHost: x\r\n"));  // ... and then nothing
  }
  RawConnection client(server.port());
  const auto start = Clock::now();
  ASSERT_TRUE(client.send(kPost));
  auto response = client.read_response(5s);
  const auto took = Clock::now() - start;
  ASSERT_TRUE(response);
  EXPECT_EQ(status_of(*response), 200) << *response;
  EXPECT_NE(response->find("POST /acc ping"), std::string::npos);
  EXPECT_LT(took, 1s);
  EXPECT_EQ(server.statistics().open, 21u);
}

TEST(HttpServer, AnOversizeBodyIsRefusedOnItsHead) {
  HttpServerOptions options;
  options.limits.max_body_bytes = 1 << 20;
  HttpServer server(echo, options);
  server.start("127.0.0.1", 0);
  RawConnection client(server.port());
  const auto start = Clock::now();
  ASSERT_TRUE(client.send("POST /acc HTTP/1.1\r\nHost: x\r\nContent-Length: 99999999999\r\n\r\n"));
  auto response = client.read_response(5s);
  ASSERT_TRUE(response);
  EXPECT_LT(Clock::now() - start, 1s);
  EXPECT_EQ(status_of(*response), 413) << *response;
  EXPECT_NE(response->find("99999999999 bytes is more than the 1048576-byte limit"),
            std::string::npos);
  EXPECT_NE(response->find("Connection: close"), std::string::npos);
  EXPECT_TRUE(client.wait_closed(5s));
  EXPECT_EQ(server.statistics().refused, 1u);
}

TEST(HttpServer, AnOversizeHeadIsRefusedWithoutWaitingForItsEnd) {
  HttpServerOptions options;
  options.limits.max_header_bytes = 1024;
  HttpServer server(echo, options);
  server.start("127.0.0.1", 0);
  RawConnection client(server.port());
  ASSERT_TRUE(client.send("GET / HTTP/1.1\r\nX-Long: " + std::string(2000, 'a')));  // no end
  auto response = client.read_response(5s);
  ASSERT_TRUE(response);
  EXPECT_EQ(status_of(*response), 431) << *response;
}

TEST(HttpServer, DeadlinesCloseSlowClients) {
  HttpServerOptions options;
  options.header_timeout = 300ms;
  options.body_timeout = 300ms;
  options.idle_timeout = 300ms;
  HttpServer server(echo, options);
  server.start("127.0.0.1", 0);
  RawConnection head(server.port()), body(server.port()), silent(server.port()),
      idle(server.port());
  ASSERT_TRUE(head.send("GET / HTTP/1.1\r\nHost: x\r\n"));
  ASSERT_TRUE(body.send("POST / HTTP/1.1\r\nContent-Length: 100\r\n\r\nonly this"));
  ASSERT_TRUE(idle.send("GET / HTTP/1.1\r\n\r\n"));
  auto first = idle.read_response(5s);
  ASSERT_TRUE(first);
  EXPECT_EQ(status_of(*first), 200);
  for (RawConnection* c : {&head, &body}) {
    auto response = c->read_response(5s);
    ASSERT_TRUE(response);
    EXPECT_EQ(status_of(*response), 408) << *response;
    EXPECT_TRUE(c->wait_closed(5s));
  }
  EXPECT_TRUE(silent.wait_closed(5s));
  EXPECT_TRUE(idle.wait_closed(5s));
  EXPECT_EQ(server.statistics().timed_out, 4u);
}

TEST(HttpServer, TheCapDropsIdleAndSlowConnectionsFirst) {
  HttpServerOptions options;
  options.max_connections = 8;
  HttpServer server(echo, options);
  server.start("127.0.0.1", 0);
  std::vector<RawConnection> slow;
  for (int i = 0; i < 8; ++i) {
    slow.emplace_back(server.port());
    ASSERT_TRUE(slow.back().send("GET / HTTP/1.1\r\n"));
  }
  // A newcomer gets its answer: the oldest slow connection made room.
  RawConnection first(server.port());
  ASSERT_TRUE(first.send(kPost));
  auto response = first.read_response(5s);
  ASSERT_TRUE(response);
  EXPECT_EQ(status_of(*response), 200);
  EXPECT_TRUE(slow[0].wait_closed(5s));
  // The next one takes the place of the idle kept-alive connection before a slow one's.
  RawConnection second(server.port());
  ASSERT_TRUE(second.send(kPost));
  response = second.read_response(5s);
  ASSERT_TRUE(response);
  EXPECT_EQ(status_of(*response), 200);
  EXPECT_TRUE(first.wait_closed(5s));
  // With no idle one left, the oldest slow one goes again (not the younger slow newcomer).
  RawConnection third(server.port());
  ASSERT_TRUE(third.send("GET / HTTP/1.1\r\n"));
  EXPECT_TRUE(second.wait_closed(5s));
  RawConnection fourth(server.port());
  EXPECT_TRUE(slow[1].wait_closed(5s));
  EXPECT_EQ(server.statistics().evicted, 4u);
  EXPECT_EQ(server.statistics().open, 8u);
}

TEST(HttpServer, ABusyFullServerTurnsNewcomersAway) {
  std::promise<void> release;
  std::shared_future<void> released = release.get_future().share();
  std::latch entered(2);
  HttpServerOptions options;
  options.max_connections = 2;
  HttpServer server(
      [&](const HttpRequest& r) {
        entered.count_down();
        released.wait();
        return echo(r);
      },
      options);
  server.start("127.0.0.1", 0);
  RawConnection a(server.port()), b(server.port());
  ASSERT_TRUE(a.send(kPost));
  ASSERT_TRUE(b.send(kPost));
  entered.wait();  // both are being answered: neither may be dropped
  RawConnection c(server.port());
  auto refused = c.read_response(5s);
  ASSERT_TRUE(refused);
  EXPECT_EQ(status_of(*refused), 503) << *refused;
  release.set_value();
  for (RawConnection* x : {&a, &b}) {
    auto response = x->read_response(5s);
    ASSERT_TRUE(response);
    EXPECT_EQ(status_of(*response), 200);
  }
  EXPECT_EQ(server.statistics().turned_away, 1u);
}

TEST(HttpServer, KeepsAliveAndAnswersPipelinedRequestsInOrder) {
  HttpServer server(echo);
  server.start("127.0.0.1", 0);
  RawConnection client(server.port());
  ASSERT_TRUE(client.send("GET /one HTTP/1.1\r\n\r\n\r\nGET /two HTTP/1.1\r\n\r\n"));
  std::string all;
  while (all.find("GET /two") == std::string::npos) {
    auto more = client.read_response(5s);
    ASSERT_TRUE(more) << all;
    all += *more;
  }
  EXPECT_LT(all.find("GET /one"), all.find("GET /two"));
  EXPECT_EQ(server.statistics().accepted, 1u);
}

TEST(HttpServer, AStreamRunsUntilItsClientGoes) {
  std::promise<std::shared_ptr<HttpStream>> opened;
  HttpServer server([&](const HttpRequest&) {
    HttpResponse r;
    r.content_type = "text/event-stream";
    r.body = "hello\n";
    r.stream = [&](std::shared_ptr<HttpStream> s) { opened.set_value(std::move(s)); };
    return r;
  });
  server.start("127.0.0.1", 0);
  auto client = std::make_unique<RawConnection>(server.port());
  ASSERT_TRUE(client->send("GET /events HTTP/1.1\r\n\r\n"));
  auto stream = opened.get_future().get();
  ASSERT_TRUE(stream->write("event one\n"));
  std::string got;
  while (got.find("event one") == std::string::npos) {
    auto more = client->read_some(5s);
    ASSERT_TRUE(more) << got;
    got += *more;
  }
  EXPECT_NE(got.find("hello\n"), std::string::npos);
  EXPECT_EQ(got.find("Content-Length"), std::string::npos);
  client.reset();  // the client goes: the server notices and closes the stream
  const auto give_up = Clock::now() + 10s;
  while (!stream->closed() && Clock::now() < give_up) std::this_thread::yield();
  EXPECT_TRUE(stream->closed());
  EXPECT_FALSE(stream->write("too late\n"));
}

TEST(HttpServer, AHandlerExceptionIsA500NamingIt) {
  HttpServer server([](const HttpRequest&) -> HttpResponse { throw std::runtime_error("boom"); });
  server.start("127.0.0.1", 0);
  RawConnection client(server.port());
  ASSERT_TRUE(client.send("GET / HTTP/1.1\r\n\r\n"));
  auto response = client.read_response(5s);
  ASSERT_TRUE(response);
  EXPECT_EQ(status_of(*response), 500);
  EXPECT_NE(response->find("boom"), std::string::npos);
}

TEST(HttpServer, StopWritesTheAnswerOfARequestBeingHandled) {
  // The ACC's case: the handler delivers a message, and what the message says makes the process
  // stop its server before the handler's 200 has gone out. The client must still get it.
  std::latch started(1);
  std::promise<void> release;
  auto released = release.get_future().share();
  HttpServer server([&](const HttpRequest& request) {
    started.count_down();
    released.wait();
    return echo(request);
  });
  server.start("127.0.0.1", 0);
  RawConnection client(server.port());
  ASSERT_TRUE(client.send(kPost));
  started.wait();
  auto stopped = std::async(std::launch::async, [&] { server.stop(); });
  release.set_value();
  stopped.get();
  auto response = client.read_response(5s);
  ASSERT_TRUE(response);
  EXPECT_EQ(status_of(*response), 200);
  EXPECT_NE(response->find("POST /acc ping"), std::string::npos);
}

TEST(HttpServer, APortInUseIsNamed) {
  HttpServer a(echo), b(echo);
  a.start("127.0.0.1", 0);
  try {
    b.start("127.0.0.1", a.port());
    FAIL() << "bound twice";
  } catch (const core::Error& e) {
    EXPECT_NE(std::string(e.what()).find(std::to_string(a.port())), std::string::npos);
  }
}

}  // namespace
}  // namespace coral::net
