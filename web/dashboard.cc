#include "web/dashboard.h"

#include <signal.h>

#include <atomic>
#include <condition_variable>
#include <map>
#include <mutex>
#include <thread>
#include <utility>
#include <vector>

#include <httplib.h>

#include "core/error.h"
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

/// Rejects parameters a route does not know (a typo should not be silently ignored).
void allow_only(const httplib::Request& request, std::initializer_list<std::string_view> known) {
  for (const auto& [name, value] : request.params) {
    if (std::find(known.begin(), known.end(), name) == known.end()) {
      std::string list;
      for (auto k : known) list += (list.empty() ? "" : ", ") + std::string(k);
      throw BadRequest{"unknown query parameter \"" + name + "\"" +
                       (list.empty() ? " (this path takes none)" : " (known: " + list + ")")};
    }
  }
}

/// The unsigned integer parameter `name` in [min, max], or `fallback` when absent.
std::uint64_t integer_parameter(const httplib::Request& request, const std::string& name,
                                std::uint64_t min, std::uint64_t max, std::uint64_t fallback) {
  if (!request.has_param(name)) return fallback;
  std::string text = request.get_param_value(name);
  bool digits = !text.empty() && text.size() <= 19 &&
                std::all_of(text.begin(), text.end(), [](char c) { return c >= '0' && c <= '9'; });
  std::uint64_t value = digits ? std::stoull(text) : 0;
  if (!digits || value < min || value > max) {
    throw BadRequest{"query parameter \"" + name + "\" must be an integer from " +
                     std::to_string(min) + " to " + std::to_string(max) + ", not \"" + text + "\""};
  }
  return value;
}

void send_json(httplib::Response& response, const nlohmann::json& body) {
  response.set_header("Cache-Control", "no-store");
  response.set_content(body.dump(), "application/json");
}

}  // namespace

struct Dashboard::State {
  DashboardOptions options;
  std::string host;
  int port = 0;
  httplib::Server server;
  std::thread server_thread;
  EventStream events;
  MessageLog messages;
  std::atomic<int> streams{0};
  std::atomic<bool> stopped{false};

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

  void serve_events(const httplib::Request& request, httplib::Response& response);
  void add_routes();
};

void Dashboard::State::serve_events(const httplib::Request& request, httplib::Response& response) {
  allow_only(request, {"after"});
  std::uint64_t last = events.last_sequence();
  std::uint64_t after = integer_parameter(request, "after", 0, last, last);
  if (streams.fetch_add(1) >= options.max_streams) {
    streams.fetch_sub(1);
    response.status = 503;
    response.set_content(
        "too many event streams open (at most " + std::to_string(options.max_streams) + ")\n",
        "text/plain");
    return;
  }
  response.set_header("Cache-Control", "no-store");
  response.set_header("X-Accel-Buffering", "no");
  auto cursor = std::make_shared<std::uint64_t>(after);
  auto hello = std::make_shared<bool>(true);
  response.set_chunked_content_provider(
      "text/event-stream",
      [this, cursor, hello](size_t, httplib::DataSink& sink) {
        if (stopped || events.closed() || !sink.is_writable()) return false;
        std::string out;
        if (*hello) {
          *hello = false;
          out = "retry: 1000\n" +
                to_sse({*cursor, "hello", nlohmann::json{{"after", *cursor}}.dump()});
        } else {
          std::vector<StreamEvent> batch;
          std::uint64_t missed = events.wait_after(*cursor, batch, options.keepalive);
          if (missed > 0)
            out += to_sse({*cursor, "missed", nlohmann::json{{"count", missed}}.dump()});
          for (const auto& event : batch) out += to_sse(event);
          if (out.empty()) out = ": keep-alive\n\n";
        }
        if (stopped) return false;
        return sink.write(out.data(), out.size());  // false: the client is gone
      },
      [this](bool) { streams.fetch_sub(1); });
}

void Dashboard::State::add_routes() {
  auto guarded = [](auto handler) {
    return [handler](const httplib::Request& request, httplib::Response& response) {
      try {
        handler(request, response);
      } catch (const BadRequest& bad) {
        response.status = 400;
        response.set_content(bad.message + "\n", "text/plain");
      }
    };
  };
  for (const Asset& asset : embedded_assets()) {
    auto serve = [asset](const httplib::Request&, httplib::Response& response) {
      response.set_content(std::string(asset.body), std::string(asset.content_type).c_str());
    };
    server.Get(std::string(asset.path), serve);
    if (asset.path == "/index.html") server.Get("/", serve);
  }
  server.Get("/api/platform", guarded([this](const auto& request, auto& response) {
               allow_only(request, {});
               send_json(response, platform_json());
             }));
  server.Get("/api/arena", guarded([this](const auto& request, auto& response) {
               allow_only(request, {});
               send_json(response, arena_json());
             }));
  server.Get("/api/agents", guarded([this](const auto& request, auto& response) {
               allow_only(request, {});
               send_json(response, messages.index());
             }));
  server.Get("/api/messages", guarded([this](const auto& request, auto& response) {
               allow_only(request, {"agent", "conversation", "after", "limit"});
               MessageFilter filter;
               filter.agent = request.get_param_value("agent");
               filter.conversation = request.get_param_value("conversation");
               filter.after = integer_parameter(request, "after", 0, UINT64_MAX >> 12, 0);
               filter.limit = integer_parameter(request, "limit", 1, 5000, 500);
               nlohmann::json rows = messages.query(filter);
               send_json(response, {{"messages", std::move(rows)}});
             }));
  server.Get("/api/runs", guarded([this](const auto& request, auto& response) {
               allow_only(request, {"episodes_per_block"});
               int per_block = static_cast<int>(
                   integer_parameter(request, "episodes_per_block", 1, 1000000, 200));
               send_json(response, runs_json(per_block));
             }));
  server.Get("/events", guarded([this](const auto& request, auto& response) {
               serve_events(request, response);
             }));
  server.set_exception_handler(
      [](const httplib::Request&, httplib::Response& response, const std::exception_ptr& error) {
        std::string what = "internal error";
        try {
          std::rethrow_exception(error);
        } catch (const std::exception& e) {
          what += std::string(": ") + e.what();
        } catch (...) {
        }
        response.status = 500;
        response.set_content(what + "\n", "text/plain");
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
  int threads = std::max(2, options.threads);
  s.server.new_task_queue = [threads] {
    return new httplib::ThreadPool(static_cast<size_t>(threads));
  };
  s.server.set_keep_alive_timeout(2);
  // httplib's default also sets SO_REUSEPORT, which would let a second server share the port.
  s.server.set_socket_options([](socket_t sock) {
    int yes = 1;
    setsockopt(sock, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof yes);
  });
  s.add_routes();
  if (port == 0) {
    s.port = s.server.bind_to_any_port(host);
    if (s.port < 0) s.port = 0;
  } else {
    s.port = s.server.bind_to_port(host, port) ? port : 0;
  }
  if (s.port == 0) {
    throw core::Error("the dashboard cannot listen on " + host + ":" + std::to_string(port),
                      "is the address local and the port free?");
  }
  auto listening_ended = std::make_shared<std::atomic<bool>>(false);
  s.server_thread = std::thread([&s, listening_ended] {
    s.server.listen_after_bind();
    *listening_ended = true;
  });
  // httplib's stop() does nothing before the accept loop runs, so a dashboard stopped at once
  // would never stop: wait (briefly) until it runs.
  auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  while (!s.server.is_running() && !*listening_ended &&
         std::chrono::steady_clock::now() < give_up) {
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  s.platform_thread = std::thread([&s] { s.watch_platform(); });
}

Dashboard::~Dashboard() { stop(); }

void Dashboard::stop() {
  State& s = *state_;
  if (s.stopped.exchange(true)) return;
  detach();
  s.wake.notify_all();
  s.events.close();
  s.server.stop();
  if (s.server_thread.joinable()) s.server_thread.join();
  if (s.platform_thread.joinable()) s.platform_thread.join();
}

int Dashboard::port() const { return state_->port; }

std::string Dashboard::url() const {
  return "http://" + state_->host + ":" + std::to_string(state_->port) + "/";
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
