#pragma once
/// \file
/// The FIPA HTTP message transport (SC00084) with the XML envelope (SC00085), interoperable
/// with JADE: the platform's ACC listens at http://HOST:PORT/acc (net::HttpServer: one event
/// loop, bounded requests, deadlines and a connection cap, so slow or hostile clients on the
/// network cannot silence it — an oversize request gets 413/431 on its head), answers every
/// well-formed POST with 200 at once and delivers the message to the envelope's intended
/// receivers (else its `to`); a malformed one gets 400 (415 for a wrong Content-Type) naming
/// the fault. The ACC accepts the origin form (`POST /acc`) and the absolute form JADE sends
/// (`POST http://host:port/acc`), and ends every answer's body with a line end (JADE reads by
/// lines). Sending is one POST per message and receiver through `HttpClient` (one event loop,
/// kept-alive connections, several in flight per peer, in order per sender and receiver), so an
/// agent never waits for the network and a slow peer never holds up another; a message tried at
/// every address of its receiver without a 2xx gets the sender the AMS failure of SC00023,
/// naming why.

#include <chrono>
#include <memory>
#include <string>
#include <thread>

#include "net/http_server.h"
#include "platform/message_transport.h"
#include "platform/permissions.h"
#include "platform/platform.h"
#include "transport/http_mtp/acc_request.h"
#include "transport/http_mtp/envelope.h"
#include "transport/http_mtp/http_client.h"

namespace coral::transport::http_mtp {

/// Where an ACC listens.
struct Endpoint {
  std::string host;
  int port = 0;
  bool tls = false;
  /// http://host:port/acc, or https:// with `tls`.
  std::string url() const;
};

/// Parses "HOST:PORT" (port 1..65535); throws core::Error naming the text.
Endpoint parse_endpoint(std::string_view text);
/// Parses an ACC URL "http://host[:port]/path" or "https://…" (`tls`); nullopt if it is not one.
std::optional<std::pair<Endpoint, std::string>> parse_url(std::string_view url);
/// Parses "NAME@PLATFORM,URL[,URL…]" — an agent with the ACC addresses that reach it, as
/// `coral acl send --to` and `coral robot --jade-df` take it (e.g.
/// df@jadeplat,http://127.0.0.1:7778/acc); throws core::Error naming what is wrong.
acl::AgentId parse_agent_address(const std::string& text);

/// Knobs of the HTTP MTP.
struct HttpMtpOptions {
  /// The sender's.
  HttpClientOptions client;
  /// The ACC's server: limits, deadlines, connection cap (net/http_server.h). A request is at
  /// most 16 MiB by default; JADE keeps its connections alive, so idle ones stay 15 s. With
  /// `server.tls` the ACC is https://HOST:PORT/acc; `client.tls` is what the sender shows and
  /// trusts when it POSTs to https:// addresses (JADE's HTTPS MTP among them).
  net::HttpServerOptions server;
  /// Set: who may send what to which local agent (platform/permissions.h); a message it does not
  /// permit is answered refuse and never delivered.
  std::shared_ptr<platform::Permissions> permissions;
};

/// Sets the ACC's and the sender's TLS of `options` from one set of files: with a certificate the
/// ACC serves HTTPS (refusing clients without a trusted certificate when `files.require_peer`),
/// and the sender shows that certificate (if any) to HTTPS peers, both trusting the same CAs and
/// friends. Throws core::Error naming a file that is missing or wrong.
void use_tls(HttpMtpOptions& options, net::TlsFiles files);

/// The HTTP MTP of one platform: ACC server and sender.
class HttpMtp {
 public:
  HttpMtp(platform::Platform& platform, Endpoint endpoint, HttpMtpOptions options = {});
  /// Stops the server and the sender.
  ~HttpMtp();
  HttpMtp(const HttpMtp&) = delete;
  HttpMtp& operator=(const HttpMtp&) = delete;

  /// Binds (port 0: any free port, then named by address()) and starts serving; throws
  /// core::Error if the address cannot be bound.
  /// On an address that is not loopback it warns (the log) when the ACC is unauthenticated:
  /// plain HTTP, or HTTPS without required client certificates.
  void start();
  /// Stops serving and sending.
  void stop();
  /// The ACC URL, http://host:port/acc (https:// over TLS).
  std::string address() const { return endpoint_.url(); }
  /// The MessageTransport to plug into the Platform (sends to http:// addresses).
  std::shared_ptr<platform::MessageTransport> transport();

  /// Handles one POST to the ACC (what the server calls; public for tests).
  /// `subject` is the client certificate's (TLS), for the permissions' `subject:` rules.
  AccResponse handle_post(std::string_view content_type, std::string_view body,
                          const std::string& subject = {});

  /// Messages POSTed to peers with a 2xx answer.
  std::uint64_t sent_count() const;
  /// The ACC server's counters (refused, timed out, evicted connections…).
  net::HttpServerStatistics server_statistics() const;

 private:
  void refuse(const acl::AclMessage& message, const acl::AgentId& receiver,
              const platform::Permissions::Decision& decision);
  class Sender;
  platform::Platform& platform_;
  Endpoint endpoint_;
  HttpMtpOptions options_;
  net::HttpResponse serve(const net::HttpRequest& request);
  std::unique_ptr<net::HttpServer> server_;
  std::shared_ptr<Sender> sender_;
};

}  // namespace coral::transport::http_mtp
