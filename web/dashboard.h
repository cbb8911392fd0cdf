#pragma once
/// \file
/// The dashboard: an HTTP server inside coral serving one page with four live views — the arena
/// (robots, goals, trails, each robot agent's state), a message sniffer (sequence diagram of
/// the ACL messages between agents, filterable by agent and conversation), the platform
/// (containers, agents, DF services) and learning curves of run folders (thesis Fig 3.2).
/// Producers call it without knowing HTTP; the page updates by server-sent events.
///
/// Wiring it into a command (e.g. `coral demo --web HOST:PORT`):
/// \code
///   platform::Platform platform;                       // declared first: outlives the dashboard
///   web::Dashboard dashboard(host, port);              // serves at once; port 0 = a free one
///   std::cout << "dashboard " << dashboard.url() << std::endl;
///   dashboard.attach(platform);                        // sniffer + platform view
///   dashboard.add_run_folder("runs/maac");             // optional learning curves
///   dashboard.publish_arena(snapshot);                 // each camera frame / tick (thread-safe)
/// \endcode
///
/// HTTP interface (all GET, JSON unless said):
///   /                     the page (index.html, dashboard.js, dashboard.css are embedded)
///   /api/platform         the platform view (see platform_view.h)
///   /api/arena            {"snapshot": latest frame or null, "trails": {robot id: [[x, y]…]}}
///   /api/messages?agent=A&conversation=C&after=SEQ&limit=N   sniffer rows, oldest first
///   /api/agents           {"agents": […], "conversations": […]} seen by the sniffer
///   /api/runs?episodes_per_block=N   learning curves of the run folders added
///   /api/session          {"login": whether the dashboard is behind a login} (the page's log-out)
///   /events?after=SEQ     text/event-stream: events hello, arena, message, platform, runs
/// A bad or unknown query parameter is answered 400 with a plain-text message. The server is
/// net::HttpServer: slow or hostile clients cannot hold it up, oversize requests get 413/431.
///
/// Behind a login (`DashboardOptions::token`, web/login.h; issue 33, part 4): without a session
/// `/` answers the login page and every other route 401; `POST /login` and `POST /logout` open
/// and end sessions. Over TLS (`server.tls`) the page is https://HOST:PORT/. Served beyond
/// loopback, the dashboard warns (the log) when it is open to anyone or its token would cross the
/// network in clear.

#include <chrono>
#include <filesystem>
#include <memory>
#include <string>

#include "net/http_server.h"
#include "platform/platform.h"
#include "web/arena_snapshot.h"
#include "web/login.h"

namespace coral::web {

/// Tunables of the dashboard server.
struct DashboardOptions {
  /// Threads answering requests (the sockets are served by one event loop; an open event
  /// stream holds no thread).
  int threads = 4;
  /// At most this many event streams at once; more are answered 503.
  int max_streams = 32;
  /// Limits, deadlines and the connection cap of the HTTP server (net/http_server.h); the
  /// dashboard takes only GETs, so a request body is at most 64 KiB.
  net::HttpServerOptions server = [] {
    net::HttpServerOptions o;
    o.limits.max_body_bytes = 64 << 10;
    return o;
  }();
  /// How often the platform view is re-read (an event is sent only when it changed).
  std::chrono::milliseconds platform_period{500};
  /// An event stream with nothing to say sends a comment this often (to notice gone clients).
  std::chrono::milliseconds keepalive{1000};
  /// Points kept per robot trail.
  size_t trail_length = 150;
  /// Set: the dashboard asks for this token (Login::read_token_file); empty: open.
  std::string token;
};

/// The dashboard server. Thread-safe; serves from background threads from construction until
/// destruction or stop().
class Dashboard {
 public:
  /// Binds to `host`:`port` (port 0 = any free port; see port()) and starts serving. Throws
  /// core::Error when the address cannot be bound. Ignores SIGPIPE if it has no handler (so a
  /// client that disconnects mid-stream cannot end the process).
  Dashboard(const std::string& host, int port, DashboardOptions options = {});
  /// Stops serving.
  ~Dashboard();
  Dashboard(const Dashboard&) = delete;
  Dashboard& operator=(const Dashboard&) = delete;

  /// The port it serves on (the one picked when 0 was asked for).
  int port() const;
  /// "http://HOST:PORT/" ("https://" over TLS).
  std::string url() const;

  /// Shows `platform`: every message the MTS routes goes to the sniffer (through
  /// Platform::add_message_observer), and its containers, agents and DF entries to the platform
  /// view. The platform must outlive the dashboard, or detach() must be called first. One
  /// platform at a time; attaching another replaces it.
  void attach(platform::Platform& platform);
  /// Stops reading the attached platform: its message observer is removed from it.
  void detach();
  /// Shows a new frame of the arena; cheap enough to call on every camera frame.
  void publish_arena(const ArenaSnapshot& snapshot);
  /// Adds a run folder to the learning curves; it is re-read on every request, so a running
  /// training shows progress. Throws core::Error when it holds no readable curve.
  void add_run_folder(const std::filesystem::path& path);
  /// Stops serving and ends every event stream (idempotent).
  void stop();

 private:
  struct State;
  std::shared_ptr<State> state_;
};

}  // namespace coral::web
