// The request reader: limits refused with the status RFC 9112/6585 name, at the byte that crosses
// them; JADE's absolute form and stray CRLF; pipelined requests; the query.
#include "net/http_request_parser.h"

#include <gtest/gtest.h>

#include "core/error.h"

namespace coral::net {
namespace {

using State = HttpRequestParser::State;

TEST(HttpRequestParser, ReadsARequestFedByteByByte) {
  const std::string wire =
      "\r\nPOST http://127.0.0.1:7778/acc?x=1 HTTP/1.1\r\nHost: h\r\nContent-Length: "
      "5\r\n\r\nhello";
  HttpRequestParser parser;
  for (char c : wire) ASSERT_EQ(parser.feed(std::string_view(&c, 1)), 1u) << parser.error();
  ASSERT_EQ(parser.state(), State::kComplete);
  const HttpRequest& r = parser.request();
  EXPECT_EQ(r.method, "POST");
  EXPECT_EQ(r.target, "http://127.0.0.1:7778/acc?x=1");
  EXPECT_EQ(r.path, "/acc");
  EXPECT_EQ(r.query, "x=1");
  EXPECT_EQ(r.header("host"), "h");
  EXPECT_EQ(r.body, "hello");
  EXPECT_FALSE(r.wants_close());
}

TEST(HttpRequestParser, StopsAtTheEndOfARequest) {
  const std::string two = "GET /a HTTP/1.1\n\nGET /b HTTP/1.0\r\n\r\n";
  HttpRequestParser parser;
  std::size_t used = parser.feed(two);
  ASSERT_EQ(parser.state(), State::kComplete);
  EXPECT_EQ(parser.request().path, "/a");
  parser.reset();
  EXPECT_EQ(parser.feed(std::string_view(two).substr(used)), two.size() - used);
  ASSERT_EQ(parser.state(), State::kComplete);
  EXPECT_EQ(parser.request().path, "/b");
  EXPECT_TRUE(parser.request().wants_close());  // HTTP/1.0 without keep-alive
}

struct Refusal {
  std::string wire;
  int status;
  std::string says;
};

TEST(HttpRequestParser, RefusesWhatCrossesALimitAtOnce) {
  HttpLimits limits;
  limits.max_request_line = 64;
  limits.max_header_bytes = 256;
  limits.max_headers = 4;
  limits.max_body_bytes = 1000;
  const std::vector<Refusal> cases = {
      {"GET /" + std::string(100, 'a'), 414, "request line longer than 64"},
      {"GET / HTTP/1.1\r\nX: " + std::string(300, 'a'), 431, "headers longer than 256"},
      {"GET / HTTP/1.1\r\nA: 1\r\nB: 1\r\nC: 1\r\nD: 1\r\nE: 1\r\n\r\n", 431, "more than 4"},
      {"POST / HTTP/1.1\r\nContent-Length: 99999999999\r\n\r\n", 413, "more than the 1000-byte"},
      {"POST / HTTP/1.1\r\nContent-Length: 999999999999999999999999\r\n\r\n", 413, "limit"},
      {"POST / HTTP/1.1\r\nTransfer-Encoding: chunked\r\n\r\n", 501, "Content-Length"},
      {"POST / HTTP/1.1\r\nContent-Length: 1x\r\n\r\n", 400, "malformed Content-Length"},
      {"POST / HTTP/1.1\r\nContent-Length: 1\r\nContent-Length: 2\r\n\r\n", 400, "two different"},
      {"GET / HTTP/2.0\r\n\r\n", 505, "HTTP/1.x only"},
      {"GET  / HTTP/1.1\r\n\r\n", 400, "malformed request line"},
      {"GET acc HTTP/1.1\r\n\r\n", 400, "neither a path"},
      {"GET / HTTP/1.1\r\n folded\r\n\r\n", 400, "folded"},
      {"GET / HTTP/1.1\r\nno colon\r\n\r\n", 400, "malformed header line"},
  };
  for (const auto& c : cases) {
    HttpRequestParser parser(limits);
    parser.feed(c.wire);
    ASSERT_EQ(parser.state(), State::kError) << c.wire;
    EXPECT_EQ(parser.error_status(), c.status) << c.wire;
    EXPECT_NE(parser.error().find(c.says), std::string::npos) << parser.error();
  }
}

TEST(HttpRequestParser, AHeadExactlyAtTheLimitPasses) {
  HttpLimits limits;
  limits.max_header_bytes = 64;
  std::string head = "GET / HTTP/1.1\r\nX: ";
  head += std::string(64 - head.size() - 4, 'a') + "\r\n\r\n";
  ASSERT_EQ(head.size(), 64u);
  HttpRequestParser parser(limits);
  parser.feed(head);
  EXPECT_EQ(parser.state(), State::kComplete) << parser.error();
}

TEST(HttpRequestParser, ExpectContinueIsSeenBeforeTheBody) {
  HttpRequestParser parser;
  parser.feed("POST / HTTP/1.1\r\nExpect: 100-continue\r\nContent-Length: 3\r\n\r\n");
  ASSERT_EQ(parser.state(), State::kBody);
  EXPECT_TRUE(parser.expects_continue());
  EXPECT_EQ(parser.body_left(), 3u);
}

TEST(HttpRequestParser, QueryParameters) {
  auto q = parse_query("agent=a%40b&conversation=c+1&&flag");
  ASSERT_EQ(q.size(), 3u);
  EXPECT_EQ(q[0], (std::pair<std::string, std::string>{"agent", "a@b"}));
  EXPECT_EQ(q[1].second, "c 1");
  EXPECT_EQ(q[2].first, "flag");
  EXPECT_THROW(parse_query("a=%zz"), core::Error);
  EXPECT_THROW(parse_query("a=%4"), core::Error);
}

}  // namespace
}  // namespace coral::net
