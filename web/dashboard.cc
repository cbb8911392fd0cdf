#include "web/dashboard.h"

#include <signal.h>
#include <spdlog/spdlog.h>

#include <atomic>
#include <condition_variable>
#include <map>
#include <mutex>
#include <thread>
#include <utility>
#include <vector>

#include "core/endpoint.h"
#include "core/error.h"
#include "net/http_server.h"
#include "web/assets.h"
#include "web/event_stream.h"
#include "web/message_log.h"
#include "web/platform_view.h"
#include "web/run_curves.h"

namespace coral::web {
namespace {

/// A query parameter the server cannot use; answered 400 with its message.
struct BadRequest {
  std::string message;
};

/// A request's query parameters, %-decoded; a malformed query is a BadRequest.
struct Query {
  std::vector<std::pair<std::string, std::string>> params;
  explicit Query(const net::HttpRequest& request) {
    try {
      params = net::parse_query(request.query);
    } catch (const core::Error& e) {
      throw BadRequest{e.what()};
    }
  }
  bool has(const std::string& name) const {
    return std::any_of(params.begin(), params.end(),
                       [&](const auto& p) { return p.first == name; });
  }
  std::string value(const std::string& name) const {
    for (const auto& [n, v] : params)
      if (n == name) return v;
    return {};
  }
};

/// Rejects parameters a route does not know (a typo should not be silently ignored).
void allow_only(const Query& query, std::initializer_list<std::string_view> known) {
  for (const auto& [name, value] : query.params) {
    if (std::find(known.begin(), known.end(), name) == known.end()) {
      std::string list;
      for (auto k : known) list += (list.empty() ? "" : ", ") + std::string(k);
      throw BadRequest{"unknown query parameter \"" + name + "\"" +
                       (list.empty() ? " (this path takes none)" : " (known: " + list + ")")};
    }
  }
}

/// The unsigned integer parameter `name` in [min, max], or `fallback` when absent.
std::uint64_t integer_parameter(const Query& query, const std::string& name, std::uint64_t min,
                                std::uint64_t max, std::uint64_t fallback) {
  if (!query.has(name)) return fallback;
  std::string text = query.value(name);
  bool digits = !text.empty() && text.size() <= 19 &&
                std::all_of(text.begin(), text.end(), [](char c) { return c >= '0' && c <= '9'; });
  std::uint64_t value = digits ? std::stoull(text) : 0;
  if (!digits || value < min || value > max) {
    throw BadRequest{"query parameter \"" + name + "\" must be an integer from " +
                     std::to_string(min) + " to " + std::to_string(max) + ", not \"" + text + "\""};
  }
  return value;
}

net::HttpResponse json_response(const nlohmann::json& body) {
  net::HttpResponse response;
  response.content_type = "application/json";
  response.headers.emplace_back("Cache-Control", "no-store");
  response.body = body.dump();
  return response;
}

/// One open event stream and how far it has read.
struct Subscriber {
  std::shared_ptr<net::HttpStream> stream;
  std::uint64_t cursor = 0;
  std::chrono::steady_clock::time_point last_write;
};

}  // namespace

struct Dashboard::State {
  DashboardOptions options;
  std::string host;
  int port = 0;
  std::unique_ptr<net::HttpServer> server;
  std::unique_ptr<Login> login;  // set: behind a login
  EventStream events;
  MessageLog messages;
  std::atomic<bool> stopped{false};
  using Route = std::function<net::HttpResponse(const net::HttpRequest&, const Query&)>;
  std::map<std::string, Route, std::less<>> routes;

  std::mutex streams_mutex;  // guards subscribers
  std::vector<Subscriber> subscribers;
  int reserved_streams = 0;  // answered but not yet subscribed (under streams_mutex)
  std::thread pump_thread;

  std::mutex mutex;  // guards what follows
  std::condition_variable wake;
  platform::Platform* platform = nullptr;
  platform::Platform::ObserverId observer = 0;  // on `platform`, while attached
  std::string last_platform_view;
  std::optional<nlohmann::json> arena;
  std::map<std::string, std::vector<std::pair<double, double>>> trails;
  std::vector<std::filesystem::path> run_folders;
  std::thread platform_thread;

  nlohmann::json runs_json(int episodes_per_block) {
    std::vector<std::filesystem::path> folders;
    {
      std::lock_guard lock(mutex);
      folders = run_folders;
    }
    nlohmann::json runs = nlohmann::json::array();
    for (const auto& folder : folders) {
      try {
        runs.push_back(to_json(load_run_curve(folder, episodes_per_block)));
      } catch (const core::Error& e) {
        runs.push_back({{"name", folder.filename().string()},
                        {"path", folder.string()},
                        {"error", e.what()},
                        {"points", nlohmann::json::array()}});
      }
    }
    return {{"runs", std::move(runs)}};
  }

  nlohmann::json platform_json() {
    std::lock_guard lock(mutex);
    if (platform == nullptr)
      return {{"name", nullptr},
              {"containers", nlohmann::json::array()},
              {"df", nlohmann::json::array()},
              {"messages_routed", 0}};
    return platform_view(*platform);
  }

  nlohmann::json arena_json() {
    std::lock_guard lock(mutex);
    nlohmann::json trail_json = nlohmann::json::object();
    for (const auto& [id, points] : trails) {
      nlohmann::json list = nlohmann::json::array();
      for (const auto& [x, y] : points) list.push_back({x, y});
      trail_json[id] = std::move(list);
    }
    return {{"snapshot", arena ? *arena : nlohmann::json(nullptr)},
            {"trails", std::move(trail_json)}};
  }

  /// Re-reads the platform view every period and publishes it when it changed.
  void watch_platform() {
    std::unique_lock lock(mutex);
    while (!stopped) {
      if (platform != nullptr) {
        std::string view = platform_view(*platform).dump();
        if (view != last_platform_view) {
          last_platform_view = view;
          lock.unlock();
          events.publish("platform", nlohmann::json::parse(view));
          lock.lock();
        }
      }
      wake.wait_for(lock, options.platform_period, [&] { return stopped.load(); });
    }
  }

  net::HttpResponse serve(const net::HttpRequest& request);
  net::HttpResponse serve_events(const Query& query);
  void pump_events();
  void add_routes();
};

net::HttpResponse Dashboard::State::serve(const net::HttpRequest& request) {
  if (login) {
    if (request.method == "POST" && request.path == "/login") return login->log_in(request);
    if (request.method == "POST" && request.path == "/logout") return login->log_out(request);
    if (!login->admits(request)) {
      if (request.path == "/" || request.path == "/index.html" || request.path == "/login")
        return Login::page(200, "");
      return Login::unauthorized();
    }
    if (request.path == "/login") return Login::page(200, "");
  }
  if (request.method != "GET" && request.method != "HEAD") {
    auto r = net::HttpResponse::text(405, "the dashboard takes GET, not " + request.method);
    r.headers.emplace_back("Allow", "GET, HEAD");
    return r;
  }
  auto route = routes.find(request.path);
  if (route == routes.end()) return net::HttpResponse::text(404, "no such page " + request.path);
  try {
    Query query(request);
    return route->second(request, query);
  } catch (const BadRequest& bad) {
    return net::HttpResponse::text(400, bad.message + "\n");
  }
}

net::HttpResponse Dashboard::State::serve_events(const Query& query) {
  allow_only(query, {"after"});
  std::uint64_t last = events.last_sequence();
  std::uint64_t after = integer_parameter(query, "after", 0, last, last);
  {
    std::lock_guard lock(streams_mutex);
    int open = reserved_streams;
    for (const auto& s : subscribers) open += s.stream->closed() ? 0 : 1;
    if (open >= options.max_streams)
      return net::HttpResponse::text(503, "too many event streams open (at most " +
                                              std::to_string(options.max_streams) + ")\n");
    ++reserved_streams;
  }
  net::HttpResponse response;
  response.content_type = "text/event-stream";
  response.headers = {{"Cache-Control", "no-store"}, {"X-Accel-Buffering", "no"}};
  response.body =
      "retry: 1000\n" + to_sse({after, "hello", nlohmann::json{{"after", after}}.dump()});
  // On the server's loop thread: only what has been missed since `after` is written, then the
  // pump takes the stream over.
  response.stream = [this, after](std::shared_ptr<net::HttpStream> stream) {
    Subscriber subscriber{std::move(stream), after, std::chrono::steady_clock::now()};
    std::vector<StreamEvent> batch;
    std::string out;
    std::uint64_t missed =
        events.wait_after(subscriber.cursor, batch, std::chrono::milliseconds(0));
    if (missed > 0) out += to_sse({after, "missed", nlohmann::json{{"count", missed}}.dump()});
    for (const auto& event : batch) out += to_sse(event);
    if (!out.empty()) subscriber.stream->write(out);
    std::lock_guard lock(streams_mutex);
    --reserved_streams;
    subscribers.push_back(std::move(subscriber));
  };
  return response;
}

/// Writes every new event to every open stream, and a comment to a stream that has been quiet
/// for `keepalive`; drops the streams whose client went (or reads too slowly to keep up).
void Dashboard::State::pump_events() {
  std::uint64_t seen = events.last_sequence();
  while (!stopped && !events.closed()) {
    std::vector<StreamEvent> ignored;
    events.wait_after(seen, ignored, options.keepalive);
    const auto now = std::chrono::steady_clock::now();
    std::lock_guard lock(streams_mutex);
    for (auto& s : subscribers) {
      std::vector<StreamEvent> batch;
      std::string out;
      const std::uint64_t before = s.cursor;
      std::uint64_t missed = events.wait_after(s.cursor, batch, std::chrono::milliseconds(0));
      if (missed > 0) out += to_sse({before, "missed", nlohmann::json{{"count", missed}}.dump()});
      for (const auto& event : batch) out += to_sse(event);
      if (out.empty() && now - s.last_write >= options.keepalive) out = ": keep-alive\n\n";
      if (out.empty()) continue;
      s.last_write = now;
      s.stream->write(out);  // false: the client is gone; the stream is closed then
    }
    std::erase_if(subscribers, [](const Subscriber& s) { return s.stream->closed(); });
  }
}

void Dashboard::State::add_routes() {
  auto plain = [](auto handler) -> Route {
    return [handler](const net::HttpRequest&, const Query& query) { return handler(query); };
  };
  for (const Asset& asset : embedded_assets()) {
    Route serve = [asset](const net::HttpRequest&, const Query&) {
      net::HttpResponse response;
      response.content_type = std::string(asset.content_type);
      response.body = std::string(asset.body);
      return response;
    };
    routes[std::string(asset.path)] = serve;
    if (asset.path == "/index.html") routes["/"] = serve;
  }
  routes["/api/platform"] = plain([this](const Query& query) {
    allow_only(query, {});
    return json_response(platform_json());
  });
  routes["/api/arena"] = plain([this](const Query& query) {
    allow_only(query, {});
    return json_response(arena_json());
  });
  routes["/api/agents"] = plain([this](const Query& query) {
    allow_only(query, {});
    return json_response(messages.index());
  });
  routes["/api/messages"] = plain([this](const Query& query) {
    allow_only(query, {"agent", "conversation", "after", "limit"});
    MessageFilter filter;
    filter.agent = query.value("agent");
    filter.conversation = query.value("conversation");
    filter.after = integer_parameter(query, "after", 0, UINT64_MAX >> 12, 0);
    filter.limit = integer_parameter(query, "limit", 1, 5000, 500);
    nlohmann::json rows = messages.query(filter);
    return json_response({{"messages", std::move(rows)}});
  });
  routes["/api/runs"] = plain([this](const Query& query) {
    allow_only(query, {"episodes_per_block"});
    int per_block =
        static_cast<int>(integer_parameter(query, "episodes_per_block", 1, 1000000, 200));
    return json_response(runs_json(per_block));
  });
  routes["/events"] = plain([this](const Query& query) { return serve_events(query); });
  routes["/api/session"] = plain([this](const Query& query) {
    allow_only(query, {});
    return json_response({{"login", login != nullptr}});
  });
}

Dashboard::Dashboard(const std::string& host, int port, DashboardOptions options)
    : state_(std::make_shared<State>()) {
  struct sigaction current {};
  if (sigaction(SIGPIPE, nullptr, &current) == 0 && current.sa_handler == SIG_DFL) {
    signal(SIGPIPE, SIG_IGN);
  }
  core::require(port >= 0 && port <= 65535, "dashboard port " + std::to_string(port) +
                                                " is out of range (0 to 65535; 0 = any free port)");
  State& s = *state_;
  s.options = options;
  s.host = host;
  s.add_routes();
  if (!options.token.empty()) {
    LoginOptions login;
    login.token = options.token;
    login.secure_cookie = options.server.tls != nullptr;
    s.login = std::make_unique<Login>(login);
  }
  net::HttpServerOptions server_options = options.server;
  server_options.handler_threads = std::max(1, options.threads);
  s.server = std::make_unique<net::HttpServer>(
      [&s](const net::HttpRequest& request) { return s.serve(request); }, server_options);
  try {
    s.server->start(host, port);
  } catch (const core::Error& e) {
    throw core::Error(std::string("the dashboard ") + e.what());
  }
  s.port = s.server->port();
  const bool loopback = core::is_loopback(host);
  if (!loopback && !s.login)
    spdlog::warn(
        "the dashboard at {} shows every agent and message to anyone who reaches it: "
        "give --web-token FILE",
        url());
  else if (!loopback && !options.server.tls)
    spdlog::warn(
        "the dashboard at {} is plain HTTP: its token and session cross the network in "
        "clear (give --tls-cert and --tls-key)",
        url());
  s.pump_thread = std::thread([&s] { s.pump_events(); });
  s.platform_thread = std::thread([&s] { s.watch_platform(); });
}

Dashboard::~Dashboard() { stop(); }

void Dashboard::stop() {
  State& s = *state_;
  if (s.stopped.exchange(true)) return;
  detach();
  s.wake.notify_all();
  s.events.close();
  if (s.pump_thread.joinable()) s.pump_thread.join();
  s.server->stop();
  {
    std::lock_guard lock(s.streams_mutex);
    s.subscribers.clear();
  }
  if (s.platform_thread.joinable()) s.platform_thread.join();
}

int Dashboard::port() const { return state_->port; }

std::string Dashboard::url() const {
  return (state_->options.server.tls ? "https://" : "http://") + state_->host + ":" +
         std::to_string(state_->port) + "/";
}

void Dashboard::attach(platform::Platform& platform) {
  detach();
  std::weak_ptr<State> weak = state_;
  const auto observer = platform.add_message_observer([weak](const acl::AclMessage& message) {
    auto state = weak.lock();
    if (!state || state->stopped) return;
    state->events.publish("message", state->messages.record(message));
  });
  {
    std::lock_guard lock(state_->mutex);
    state_->platform = &platform;
    state_->observer = observer;
    state_->last_platform_view.clear();
  }
  state_->wake.notify_all();
}

void Dashboard::detach() {
  platform::Platform* platform;
  platform::Platform::ObserverId observer;
  {
    std::lock_guard lock(state_->mutex);
    platform = std::exchange(state_->platform, nullptr);
    observer = std::exchange(state_->observer, 0);
  }
  // Outside the lock: removing waits for a running observer, which may publish.
  if (platform) platform->remove_message_observer(observer);
}

void Dashboard::publish_arena(const ArenaSnapshot& snapshot) {
  nlohmann::json frame = to_json(snapshot);
  {
    std::lock_guard lock(state_->mutex);
    for (const auto& robot : snapshot.robots) {
      auto& trail = state_->trails[robot.id];
      trail.emplace_back(robot.x, robot.y);
      if (trail.size() > state_->options.trail_length) trail.erase(trail.begin());
    }
    state_->arena = frame;
  }
  state_->events.publish("arena", frame);
}

void Dashboard::add_run_folder(const std::filesystem::path& path) {
  load_run_curve(path);  // throws when the folder holds no curve
  {
    std::lock_guard lock(state_->mutex);
    state_->run_folders.push_back(path);
  }
  state_->events.publish("runs", {{"count", state_->run_folders.size()}});
}

}  // namespace coral::web
