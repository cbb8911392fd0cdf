// The dashboard behind a login (issue 33, part 4), over real sockets: without a session only the
// login page is served, every API route and the event stream answer 401; the token (from the
// form, or as a bearer) opens a session; failed logins are slowed down and then refused per
// address, without the token even being looked at; logging out ends the session; over TLS the
// same; bad token files are named.
#include "web/login.h"

#include <gtest/gtest.h>
#include <httplib.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "core/error.h"
#include "net/testing/test_pki.h"
#include "net/testing/tls_connection.h"
#include "web/dashboard.h"

namespace coral::web {
namespace {

const std::string kToken = "3b6f0c2e9a71d45e";

DashboardOptions guarded() {
  DashboardOptions options;
  options.token = kToken;
  return options;
}

std::string session_cookie(const httplib::Result& r) {
  const std::string set = r->get_header_value("Set-Cookie");
  return set.substr(0, set.find(';'));
}

TEST(DashboardLogin, WithoutASessionOnlyTheLoginPageIsServed) {
  Dashboard dashboard("127.0.0.1", 0, guarded());
  httplib::Client client("127.0.0.1", dashboard.port());
  auto page = client.Get("/");
  ASSERT_TRUE(page);
  EXPECT_EQ(page->status, 200);
  EXPECT_NE(page->body.find("id=\"login\""), std::string::npos);
  EXPECT_EQ(page->body.find("dashboard.js"), std::string::npos);
  for (const char* path :
       {"/api/messages", "/api/platform", "/api/arena", "/api/agents", "/api/runs", "/api/session",
        "/events", "/dashboard.js", "/dashboard.css"}) {
    auto r = client.Get(path);
    ASSERT_TRUE(r) << path;
    EXPECT_EQ(r->status, 401) << path;
    EXPECT_EQ(r->body.find("\"messages\""), std::string::npos) << path;
  }
}

TEST(DashboardLogin, AWrongTokenIsSaidAndTheBearerTokenAdmitsAScript) {
  Dashboard dashboard("127.0.0.1", 0, guarded());
  httplib::Client client("127.0.0.1", dashboard.port());
  auto wrong = client.Post("/login", "token=guess", "application/x-www-form-urlencoded");
  ASSERT_TRUE(wrong);
  EXPECT_EQ(wrong->status, 401);
  EXPECT_NE(wrong->body.find("That is not the token."), std::string::npos);
  EXPECT_TRUE(wrong->get_header_value("Set-Cookie").empty());

  // The bearer token is no login: it is not slowed down by the failure above.
  httplib::Headers bearer{{"Authorization", "Bearer " + kToken}};
  auto api = client.Get("/api/messages", bearer);
  ASSERT_TRUE(api);
  EXPECT_EQ(api->status, 200);
  EXPECT_NE(api->body.find("\"messages\""), std::string::npos);
  EXPECT_EQ(client.Get("/api/messages", {{"Authorization", "Bearer nope"}})->status, 401);
}

TEST(DashboardLogin, FailedLoginsAreSlowedThenRefusedPerAddress) {
  LoginOptions options;
  options.token = kToken;
  options.first_delay = std::chrono::milliseconds(0);  // no pause: straight to the limit
  options.max_failures = 3;
  Login login(options);
  net::HttpRequest attempt;
  attempt.remote = "10.0.0.7:40000";
  attempt.body = "token=guess";
  for (int i = 0; i < 3; ++i) EXPECT_EQ(login.log_in(attempt).status, 401) << i;
  attempt.body = "token=" + kToken;
  attempt.remote = "10.0.0.7:40001";  // another connection, the same address
  const auto refused = login.log_in(attempt);
  EXPECT_EQ(refused.status, 429);  // the right token, not even looked at
  EXPECT_NE(refused.body.find("Too many failed logins from 10.0.0.7"), std::string::npos);
  bool retry_after = false;
  for (const auto& [name, value] : refused.headers)
    retry_after |= name == "Retry-After" && std::stoi(value) > 0;
  EXPECT_TRUE(retry_after);
  attempt.remote = "10.0.0.8:40000";  // another address is not held up
  const auto in = login.log_in(attempt);
  EXPECT_EQ(in.status, 303);
  EXPECT_EQ(login.failures(), 3u);
  EXPECT_EQ(login.throttled(), 1u);

  // With a pause, the second try of an address comes too early.
  options.first_delay = std::chrono::milliseconds(500);
  Login slow(options);
  attempt.remote = "10.0.0.9:1";
  attempt.body = "token=guess";
  EXPECT_EQ(slow.log_in(attempt).status, 401);
  attempt.body = "token=" + kToken;
  EXPECT_EQ(slow.log_in(attempt).status, 429);
}

TEST(DashboardLogin, ASessionCookieAdmitsUntilLogout) {
  Dashboard dashboard("127.0.0.1", 0, guarded());
  httplib::Client client("127.0.0.1", dashboard.port());
  auto in = client.Post("/login", "token=" + kToken, "application/x-www-form-urlencoded");
  ASSERT_TRUE(in);
  EXPECT_EQ(in->status, 303);
  EXPECT_EQ(in->get_header_value("Location"), "/");
  const std::string set = in->get_header_value("Set-Cookie");
  EXPECT_NE(set.find("HttpOnly"), std::string::npos);
  EXPECT_NE(set.find("SameSite=Strict"), std::string::npos);
  EXPECT_EQ(set.find("Secure"), std::string::npos);  // plain HTTP
  httplib::Headers cookie{{"Cookie", session_cookie(in)}};
  auto page = client.Get("/", cookie);
  EXPECT_NE(page->body.find("dashboard.js"), std::string::npos);  // the dashboard itself
  EXPECT_EQ(client.Get("/api/platform", cookie)->status, 200);
  EXPECT_EQ(client.Get("/dashboard.js", cookie)->status, 200);
  EXPECT_EQ(client.Get("/api/session", cookie)->body, R"({"login":true})");
  EXPECT_EQ(client.Post("/api/messages", cookie, "x", "text/plain")->status, 405);  // read-only
  EXPECT_EQ(client.Post("/logout", cookie, "", "text/plain")->status, 303);
  EXPECT_EQ(client.Get("/api/platform", cookie)->status, 401);
  EXPECT_EQ(client.Get("/api/platform", {{"Cookie", "coral_session=forged"}})->status, 401);
}

TEST(DashboardLogin, OverTlsTheCookieIsSecure) {
  net::testing::TestPki pki;
  DashboardOptions options = guarded();
  options.server.tls =
      net::TlsContext::server({pki.crt("server"), pki.key("server"), {}, {}, false});
  Dashboard dashboard("127.0.0.1", 0, options);
  EXPECT_EQ(dashboard.url(), "https://127.0.0.1:" + std::to_string(dashboard.port()) + "/");
  net::TlsFiles trust;
  trust.ca = pki.crt("ca");
  net::testing::TlsConnection c(dashboard.port(), net::TlsContext::client(trust));
  ASSERT_TRUE(c.handshake()) << c.error();
  const std::string body = "token=" + kToken;
  ASSERT_TRUE(
      c.send("POST /login HTTP/1.1\r\nHost: x\r\nContent-Type: "
             "application/x-www-form-urlencoded\r\nContent-Length: " +
             std::to_string(body.size()) + "\r\n\r\n" + body));
  auto response = c.read_response();
  ASSERT_TRUE(response);
  EXPECT_NE(response->find("HTTP/1.1 303"), std::string::npos) << *response;
  EXPECT_NE(response->find("; Secure"), std::string::npos) << *response;
}

TEST(DashboardLogin, BadTokenFilesAreNamed) {
  const auto dir = std::filesystem::temp_directory_path();
  const auto short_file = dir / ("coral_short_token_" + std::to_string(::getpid()));
  std::ofstream(short_file) << "  abc \n";
  try {
    Login::read_token_file(short_file);
    FAIL() << "a 3-character token was taken";
  } catch (const core::Error& e) {
    EXPECT_NE(std::string(e.what()).find("has 3 characters; at least 8"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find(short_file.string()), std::string::npos);
  }
  std::ofstream(short_file) << "  " << kToken << " \nsecond line\n";
  EXPECT_EQ(Login::read_token_file(short_file), kToken);
  std::filesystem::remove(short_file);
  EXPECT_THROW(Login::read_token_file(dir / "coral_no_such_token_file"), core::Error);
}

}  // namespace
}  // namespace coral::web
