// The server over TLS (issue 33, parts 1 and 5), over real sockets on loopback with a throw-away
// PKI: HTTPS is served and the client's subject reaches the handler; client certificates are
// required when configured, through a CA or a friend list, and a stranger or a client without
// one is refused during the handshake; bad TLS files are named; garbage, a truncated handshake,
// a renegotiation storm, a crowd of stalled handshakes and a flood of them cost the server nothing
// it cannot spare.
#include <gtest/gtest.h>
#include <openssl/ssl.h>

#include <algorithm>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "core/error.h"
#include "net/http_server.h"
#include "net/testing/handshake_flood.h"
#include "net/testing/raw_connection.h"
#include "net/testing/test_pki.h"
#include "net/testing/tls_connection.h"
#include "net/tls.h"

namespace coral::net {
namespace {

using namespace std::chrono_literals;
using testing::RawConnection;
using testing::status_of;
using testing::TestPki;
using testing::TlsConnection;
using Clock = std::chrono::steady_clock;

const TestPki& pki() {
  static TestPki instance;
  return instance;
}

HttpResponse who(const HttpRequest& request) {
  return HttpResponse::text(200, request.path + " from [" + request.subject + "]");
}

const std::string kGet = "GET /who HTTP/1.1\r\nHost: x\r\n\r\n";

std::shared_ptr<TlsContext> server_context(const std::string& ca, const std::string& friends,
                                           bool require) {
  TlsFiles files{pki().crt("server"), pki().key("server"), ca, friends, require};
  return TlsContext::server(files);
}

std::shared_ptr<TlsContext> client_as(const std::string& name) {
  TlsFiles files;
  if (!name.empty()) files = {pki().crt(name), pki().key(name), {}, {}, false};
  files.ca = pki().crt("ca");
  return TlsContext::client(files);
}

struct TlsServer {
  explicit TlsServer(std::shared_ptr<TlsContext> tls, HttpServerOptions options = {}) {
    options.tls = std::move(tls);
    server = std::make_unique<HttpServer>(who, options);
    server->start("127.0.0.1", 0);
  }
  int port() const { return server->port(); }
  std::unique_ptr<HttpServer> server;
};

// Handshakes as `client`, asks, and returns the answer (empty when the handshake failed).
std::string ask(int port, const std::shared_ptr<TlsContext>& client) {
  TlsConnection c(port, client);
  // TLS 1.3: a refusal of the client's certificate comes after the client's handshake ended.
  std::optional<std::string> response;
  if (c.handshake() && c.send(kGet)) response = c.read_response();
  if (response) return *response;
  c.wait_closed();  // the server counted the failure before it closed
  return "";
}

TEST(TlsServer, ServesHttpsAndTellsTheHandlerTheClientsSubject) {
  TlsServer server(server_context(pki().crt("ca"), "", false));
  EXPECT_NE(ask(server.port(), client_as("client")).find("/who from [CN=client]"),
            std::string::npos);
  // No client certificate: still served (none is required), with no subject.
  EXPECT_NE(ask(server.port(), client_as("")).find("/who from []"), std::string::npos);
  const auto stats = server.server->statistics();
  EXPECT_EQ(stats.handshakes, 2u);
  EXPECT_EQ(stats.tls_failed, 0u);
}

TEST(TlsServer, KeepsAliveAndAnswersPipelinedRequestsOverOneSession) {
  TlsServer server(server_context("", "", false));
  TlsConnection c(server.port(), client_as(""));
  ASSERT_TRUE(c.handshake()) << c.error();
  ASSERT_TRUE(c.send(kGet + kGet + kGet));
  std::size_t count = 0;
  while (count < 3) {
    auto r = c.read_response();  // one or more answers a read
    ASSERT_TRUE(r) << "only " << count << " of 3 answers";
    for (std::size_t at = r->find("HTTP/1.1 200"); at != std::string::npos;
         at = r->find("HTTP/1.1 200", at + 1))
      ++count;
  }
  EXPECT_EQ(count, 3u);
  EXPECT_EQ(server.server->statistics().handshakes, 1u);
}

TEST(TlsServer, RequiredClientCertificatesThroughACa) {
  TlsServer server(server_context(pki().crt("ca"), "", true));
  EXPECT_NE(ask(server.port(), client_as("client")).find("[CN=client]"), std::string::npos);
  EXPECT_EQ(ask(server.port(), client_as("")), "");          // none
  EXPECT_EQ(ask(server.port(), client_as("stranger")), "");  // signed by no trusted CA
  EXPECT_EQ(ask(server.port(), client_as("friend")), "");    // a friend of nobody here
  EXPECT_EQ(server.server->statistics().handshakes, 1u);
  EXPECT_EQ(server.server->statistics().tls_failed, 3u);
}

TEST(TlsServer, RequiredClientCertificatesThroughAFriendList) {
  std::vector<std::string> failures;
  HttpServerOptions options;
  options.on_tls_failure = [&](const std::string&, const std::string& why) {
    failures.push_back(why);  // on the loop thread; read after stop()
  };
  TlsServer server(server_context("", pki().crt("friend"), true), options);
  EXPECT_NE(ask(server.port(), client_as("friend")).find("[CN=friend]"), std::string::npos);
  EXPECT_EQ(ask(server.port(), client_as("stranger")), "");
  EXPECT_EQ(ask(server.port(), client_as("client")), "");  // CA-signed, but not a friend
  server.server->stop();
  ASSERT_EQ(failures.size(), 2u);
  EXPECT_NE(failures[0].find("CN=stranger) is not on the friend list"), std::string::npos)
      << failures[0];
}

TEST(TlsServer, AClientRefusesAServerItDoesNotTrust) {
  TlsServer server(server_context("", "", false));
  TlsFiles files;
  files.ca = pki().crt("other-ca");
  TlsConnection c(server.port(), TlsContext::client(files));
  EXPECT_FALSE(c.handshake());
  EXPECT_NE(c.error().find("not trusted"), std::string::npos) << c.error();
  // A friend list that holds the server's own certificate trusts it, whatever its issuer.
  files = {};
  files.friends = pki().crt("server");
  TlsConnection pinned(server.port(), TlsContext::client(files));
  EXPECT_TRUE(pinned.handshake()) << pinned.error();
}

TEST(TlsServer, BadTlsFilesAreNamed) {
  auto message = [](const TlsFiles& files) {
    try {
      TlsContext::server(files);
    } catch (const core::Error& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_NE(message({pki().crt("server"), pki().key("client"), {}, {}, false})
                .find("does not match the certificate"),
            std::string::npos)
      << message({pki().crt("server"), pki().key("client"), {}, {}, false});
  EXPECT_NE(
      message({pki().dir() + "/none.crt", pki().key("server"), {}, {}, false}).find("none.crt"),
      std::string::npos);
  EXPECT_NE(message({pki().key("server"), pki().key("server"), {}, {}, false})
                .find("holds no PEM certificate"),
            std::string::npos);
  EXPECT_NE(
      message({pki().crt("server"), pki().key("server"), {}, {}, true}).find("none is trusted"),
      std::string::npos);
  EXPECT_NE(
      message({pki().crt("server"), {}, {}, {}, false}).find("needs a certificate and its key"),
      std::string::npos);
}

TEST(TlsServer, GarbageAndATruncatedHandshakeAreClosedAndCostNothing) {
  HttpServerOptions options;
  options.header_timeout = 300ms;
  TlsServer server(server_context("", "", false), options);
  RawConnection garbage(server.port());
  ASSERT_TRUE(garbage.send("GET / HTTP/1.1\r\nHost: x\r\n\r\n"));  // plain HTTP to a TLS port
  EXPECT_TRUE(garbage.wait_closed(2s));
  // A ClientHello's first bytes, then nothing: closed at the head's deadline.
  RawConnection truncated(server.port());
  ASSERT_TRUE(truncated.send(std::string("\x16\x03\x01\x02\x00\x01\x00\x01\xfc\x03\x03", 11)));
  EXPECT_TRUE(truncated.wait_closed(3s));
  EXPECT_NE(ask(server.port(), client_as("")).find("200 OK"), std::string::npos);
  const auto stats = server.server->statistics();
  EXPECT_EQ(stats.tls_failed, 1u);
  EXPECT_EQ(stats.timed_out, 1u);
  EXPECT_EQ(stats.handshakes, 1u);
}

// One client's attempt at renegotiating (TLS 1.2; 1.3 has none): whether it was refused.
bool renegotiation_refused(int port) {
  SSL_CTX* ctx = SSL_CTX_new(TLS_client_method());
  SSL_CTX_set_max_proto_version(ctx, TLS1_2_VERSION);
  SSL_CTX_set_verify(ctx, SSL_VERIFY_NONE, nullptr);
  RawConnection raw(port);
  SSL* ssl = SSL_new(ctx);
  SSL_set_fd(ssl, raw.fd());
  bool refused = false;
  if (SSL_connect(ssl) == 1 && SSL_renegotiate(ssl) == 1) {
    SSL_do_handshake(ssl);  // sends the new ClientHello
    char buffer[256];
    // The server answers a no_renegotiation alert or closes; either way no second handshake.
    refused = SSL_read(ssl, buffer, sizeof buffer) <= 0;
  }
  SSL_free(ssl);
  SSL_CTX_free(ctx);
  return refused;
}

TEST(TlsServer, ARenegotiationStormIsRefusedAndCostsNoHandshake) {
  TlsServer server(server_context("", "", false));
  int refused = 0;
  for (int i = 0; i < 50; ++i) refused += renegotiation_refused(server.port());
  EXPECT_EQ(refused, 50);
  EXPECT_NE(ask(server.port(), client_as("")).find("200 OK"), std::string::npos);
  EXPECT_EQ(server.server->statistics().handshakes, 51u);  // one each, none renegotiated
}

TEST(TlsServer, StalledHandshakesDoNotDelayAnEstablishedClient) {
  TlsServer server(server_context("", "", false));
  TlsConnection client(server.port(), client_as(""));
  ASSERT_TRUE(client.handshake()) << client.error();
  std::vector<RawConnection> stalled;
  for (int i = 0; i < 200; ++i) {
    stalled.emplace_back(server.port());
    ASSERT_TRUE(stalled.back().send(std::string("\x16\x03\x01\x02\x00", 5)));  // and no more
  }
  const auto start = Clock::now();
  ASSERT_TRUE(client.send(kGet));
  auto response = client.read_response();
  const auto took = Clock::now() - start;
  ASSERT_TRUE(response);
  EXPECT_EQ(status_of(*response), 200);
  EXPECT_LT(took, 1s);
  EXPECT_EQ(server.server->statistics().open, 201u);
}

TEST(TlsServer, AFloodOfHandshakesDoesNotDelayAnEstablishedClient) {
  TlsServer server(server_context(pki().crt("ca"), "", true));  // the flood shows no certificate
  TlsConnection client(server.port(), client_as("client"));
  ASSERT_TRUE(client.handshake()) << client.error();
  ASSERT_TRUE(client.send(kGet));
  ASSERT_TRUE(client.read_response());
  testing::HandshakeFlood flood(server.port(), 200, client_as(""));
  // The flood is at work: the server has refused a good part of its handshakes.
  // (A counter of the server's loop: polled every 5 ms with a deadline, as the house does.)
  const auto until = Clock::now() + 60s;
  while (server.server->statistics().tls_failed < 200 && Clock::now() < until)
    std::this_thread::sleep_for(5ms);
  ASSERT_GE(server.server->statistics().tls_failed, 200u) << "the flood did not reach the server";
  std::vector<Clock::duration> took;
  for (int i = 0; i < 200; ++i) {  // while it goes on
    const auto start = Clock::now();
    ASSERT_TRUE(client.send(kGet));
    auto response = client.read_response();
    ASSERT_TRUE(response);
    ASSERT_EQ(status_of(*response), 200);
    took.push_back(Clock::now() - start);
  }
  std::sort(took.begin(), took.end());
  EXPECT_LT(took[took.size() / 2], 100ms);  // the median; loopback answers in well under 1 ms
  EXPECT_LT(took.back(), 5s);               // none held up for long (under qemu or a sanitizer too)
}

}  // namespace
}  // namespace coral::net
