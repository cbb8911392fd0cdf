// coral platform main|join: an agent platform whose containers live in several processes or
// hosts, linked by an MQTT v5 broker (transport/mqtt), optionally reachable from other FIPA
// platforms over the HTTP MTP (transport/http_mtp).
//   coral platform main [--mqtt URL] [--name P] [--http HOST:PORT [--federate DF@P,URL]...]
//                       [--agent NAME[:TYPE]]...
//   coral platform join --mqtt URL --platform P --container NAME [--agent NAME[:TYPE]]...
// Both print "ready …" once they serve, one "event …" line per join, death or rejection, and
// read commands from stdin, one per line:
//   request AGENT CONTENT…   a fipa-request from the local agent "cli-<container>"; AGENT is
//                            name[@platform][,url]; prints "result <n> <act> <content>" or
//                            "result <n> timeout"
//   agents                   prints "agents name:container …" (the white pages of this process)
//   quit                     leaves the platform and exits (so do SIGINT and SIGTERM)

#include <poll.h>
#include <signal.h>
#include <sys/signalfd.h>
#include <unistd.h>

#include <cerrno>
#include <future>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "apps/command.h"
#include "apps/endpoint_options.h"
#include "apps/mqtt_link.h"
#include "apps/output.h"
#include "apps/permissions_option.h"
#include "apps/registry.h"
#include "apps/tls_option.h"
#include "apps/web_options.h"
#include "core/error.h"
#include "platform/df_federation.h"
#include "platform/platform.h"
#include "platform/protocols/request_initiator.h"
#include "platform/protocols/request_responder.h"
#include "platform/remote_df.h"
#include "transport/http_mtp/http_mtp.h"
#include "transport/mqtt/mqtt_container.h"
#include "transport/ping_agent.h"
#include "web/dashboard.h"

namespace coral::apps {
namespace {

struct PlatformArgs {
  std::string web;
  std::string name = "coral", http, container;
  BrokerArgs broker;
  std::vector<std::string> agents, federate;
  std::string permissions, web_token;
  TlsArgs tls;
  double request_timeout = 5.0;
  size_t threads = 2;
};

/// An agent that answers every fipa-request with inform, its content echoed.
class EchoAgent : public platform::Agent {
 protected:
  void setup() override {
    platform::RequestResponder::Handlers handlers;
    handlers.request = [](const acl::AclMessage&) {
      return platform::RequestResponder::Response{};
    };
    handlers.result = [](const acl::AclMessage& request, const acl::AclMessage*) {
      acl::AclMessage inform = request.create_reply(acl::Performative::kInform);
      inform.content = request.content;
      return std::optional<acl::AclMessage>(inform);
    };
    add_behaviour(std::make_unique<platform::RequestResponder>(handlers));
  }
};

/// The agent that runs the requests typed on stdin.
class CliAgent : public platform::Agent {};

/// The agent types of --agent NAME[:TYPE].
const Registry<std::shared_ptr<platform::Agent> (*)()>& agent_types() {
  static const Registry<std::shared_ptr<platform::Agent> (*)()> types(
      "agent type",
      {{"echo", "answers every fipa-request with inform, its content echoed",
        [] { return std::shared_ptr<platform::Agent>(std::make_shared<EchoAgent>()); }},
       {"ping", "JADE's PingAgent", [] {
          return std::shared_ptr<platform::Agent>(std::make_shared<transport::PingAgent>());
        }}});
  return types;
}

void start_agents(platform::Platform& platform, const std::vector<std::string>& specs) {
  for (const auto& spec : specs) {
    auto colon = spec.find(':');
    std::string name = spec.substr(0, colon);
    std::string type = colon == std::string::npos ? "echo" : spec.substr(colon + 1);
    if (name.empty()) throw CLI::ValidationError("--agent", "\"" + spec + "\" has no name");
    try {
      platform.main_container().start_agent(name, agent_types().at(type)());
    } catch (const core::Error& e) {
      throw CLI::ValidationError("--agent", e.what());
    }
  }
}

void run_request(platform::Agent& cli, const std::string& target, const std::string& content,
                 int number, double timeout) {
  auto comma = target.find(',');
  acl::AgentId receiver(cli.platform().full_name(target.substr(0, comma)));
  if (comma != std::string::npos) receiver.addresses.push_back(target.substr(comma + 1));
  acl::AclMessage request(acl::Performative::kRequest);
  request.receivers = {receiver};
  request.content = content;
  request.reply_by =
      acl::DateTime::from_time_point(std::chrono::system_clock::now() +
                                     std::chrono::milliseconds(static_cast<long>(timeout * 1000)));
  auto prefix = "result " + std::to_string(number) + " ";
  platform::RequestInitiator::Handlers h;
  auto report = [prefix](const acl::AclMessage& m) {
    print_line(prefix + std::string(acl::to_string(m.performative)) + " " + m.content);
  };
  h.inform = report;
  h.failure = report;
  h.refuse = report;
  h.not_understood = report;
  h.timeout = [prefix] { print_line(prefix + "timeout"); };
  cli.add_behaviour(std::make_unique<platform::RequestInitiator>(request, h));
}

/// What the stdin commands work on.
struct Console {
  platform::Platform& platform;
  std::shared_ptr<platform::Agent> cli;  ///< the agent that sends the requests
  double request_timeout;
  int requests = 0;  ///< numbers the "result" lines
};

/// A stdin command: reads its arguments from `words`; false: leave the platform.
using StdinCommand = bool (*)(Console& console, std::istream& words);

bool request_command(Console& console, std::istream& words) {
  std::string target, content;
  words >> target;
  std::getline(words >> std::ws, content);
  if (target.empty()) {
    print_line("error request needs AGENT CONTENT");
    return true;
  }
  const int n = ++console.requests;
  console.cli->post([cli = console.cli, target, content, n, timeout = console.request_timeout] {
    run_request(*cli, target, content, n, timeout);
  });
  return true;
}

bool agents_command(Console& console, std::istream&) {
  std::string out = "agents";
  for (const auto& d : console.platform.search_agents())
    out += " " + d.name.name + ":" + d.container;
  print_line(out);
  return true;
}

const Registry<StdinCommand>& stdin_commands() {
  static const Registry<StdinCommand> commands(
      "command", {{"request", "AGENT CONTENT: a fipa-request", &request_command},
                  {"agents", "the white pages of this process", &agents_command},
                  {"quit", "leave the platform", [](Console&, std::istream&) { return false; }}});
  return commands;
}

// One stdin command line; false for quit.
bool run_command(Console& console, const std::string& line) {
  std::istringstream words(line);
  std::string command;
  if (!(words >> command)) return true;
  StdinCommand run = nullptr;
  try {
    run = stdin_commands().at(command);
  } catch (const core::Error& e) {
    print_line(std::string("error ") + e.what());
    return true;
  }
  return run(console, words);
}

// Serves until `quit` on stdin, SIGINT or SIGTERM, on the calling thread: it polls stdin and a
// signalfd (the signals are blocked in every thread, see block_signals), so no thread outlives
// the objects of this stack frame. When stdin closes it serves on until a signal.
void serve(platform::Platform& platform, const std::string& cli_name, double request_timeout) {
  auto cli = platform.main_container().create_agent<CliAgent>(cli_name);
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGINT);
  sigaddset(&set, SIGTERM);
  const int signals = ::signalfd(-1, &set, SFD_CLOEXEC);
  if (signals < 0) throw core::Error("coral platform: signalfd failed");
  std::string buffer;
  bool input_open = true;
  Console console{platform, cli, request_timeout, 0};
  for (;;) {
    pollfd fds[2] = {{signals, POLLIN, 0}, {input_open ? STDIN_FILENO : -1, POLLIN, 0}};
    if (::poll(fds, 2, -1) < 0 && errno != EINTR) break;
    if (fds[0].revents & POLLIN) break;
    if (!(fds[1].revents & (POLLIN | POLLHUP))) continue;
    char chunk[4096];
    const ssize_t n = ::read(STDIN_FILENO, chunk, sizeof chunk);
    if (n <= 0) {
      input_open = false;  // Stdin closed: serve until a signal.
      continue;
    }
    buffer.append(chunk, static_cast<size_t>(n));
    size_t nl;
    bool quit = false;
    while (!quit && (nl = buffer.find('\n')) != std::string::npos) {
      const std::string line = buffer.substr(0, nl);
      buffer.erase(0, nl + 1);
      quit = !run_command(console, line);
    }
    if (quit) break;
  }
  ::close(signals);
}

void block_signals() {
  // Before any thread starts, so that no thread takes SIGINT/SIGTERM: serve() reads them from a
  // signalfd.
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGINT);
  sigaddset(&set, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &set, nullptr);
}

/// What main and join do before their platform exists: the checks, the signals, its options.
platform::PlatformOptions prepare(const PlatformArgs& a) {
  if (a.broker.death_timeout <= 0)
    throw CLI::ValidationError("--death-timeout", "must be positive");
  block_signals();
  platform::PlatformOptions po;
  po.name = a.name;
  po.scheduler.threads = a.threads;
  // Across containers a reply takes longer than the workers' idle spin (50 µs), which then only
  // takes CPU from Paho's threads and the broker: no spin when the containers talk over MQTT
  // (p50 round trip 217 → 108 µs in bench/transport_bench).
  if (!a.broker.url.empty()) po.scheduler.spin = std::chrono::microseconds(0);
  return po;
}

/// The MQTT link of this process's container, printing its events as "event …" lines.
std::shared_ptr<transport::mqtt::MqttContainer> open_link(
    platform::Platform& platform, const transport::mqtt::MqttOptions& options,
    const std::string& option) {
  return make_link(platform, options, option,
                   [](const std::string& line) { print_line("event " + line); });
}

/// --federate: this platform's DF federated both ways with each remote DF — the remote one in this
/// directory as a fipa-df, this DF kept registered in the remote one (printing "event federation
/// …" lines) until leave() deregisters it.
class Federation {
 public:
  Federation(platform::Platform& platform, const std::vector<std::string>& dfs)
      : finished_(dfs.size()) {
    if (dfs.empty()) return;
    df_agent_ = platform.find_agent("df");
    std::promise<void> added;
    df_agent_->post([&] {
      for (std::size_t i = 0; i < dfs.size(); ++i) {
        const auto remote = transport::http_mtp::parse_agent_address(dfs[i]);  // checked
        registrations_.push_back(static_cast<platform::RemoteDfRegistration*>(
            df_agent_->add_behaviour(platform::federate(
                platform, remote,
                [](const std::string& line) { print_line("event federation " + line); },
                [this, i] { finished_[i].set_value(); }))));
      }
      added.set_value();
    });
    added.get_future().wait();
  }
  Federation(const Federation&) = delete;
  Federation& operator=(const Federation&) = delete;

  /// Deregisters this DF from the remote ones (each within its answer timeout).
  void leave() {
    if (!df_agent_) return;
    df_agent_->post([this] {
      for (auto* r : registrations_) r->deregister();
    });
    for (auto& f : finished_) f.get_future().wait_for(std::chrono::seconds(10));
    df_agent_.reset();
  }
  ~Federation() { leave(); }

 private:
  std::shared_ptr<platform::Agent> df_agent_;
  std::vector<platform::RemoteDfRegistration*> registrations_;  // the DF agent's behaviours
  std::vector<std::promise<void>> finished_;
};

void run_main(const PlatformArgs& a) {
  auto po = prepare(a);
  transport::http_mtp::HttpMtpOptions mtp_options;
  mtp_options.permissions = read_permissions(a.permissions);
  apply_tls(a.tls, mtp_options);
  if (mtp_options.server.tls && a.http.empty() && a.web.empty())
    throw CLI::ValidationError("--tls-cert",
                               "--tls-cert makes the ACC (--http) or the dashboard (--web) HTTPS: "
                               "give one of them");
  if (!a.web_token.empty() && a.web.empty())
    throw CLI::ValidationError("--web-token", "--web-token guards the dashboard: give --web too");
  if (mtp_options.permissions && a.http.empty())
    throw CLI::ValidationError("--permissions",
                               "--permissions guards the ACC: give --http HOST:PORT too");
  if (!a.federate.empty() && a.http.empty())
    throw CLI::ValidationError("--federate",
                               "--federate needs --http HOST:PORT, the ACC the remote DF reaches "
                               "this one at");
  std::optional<transport::http_mtp::Endpoint> acc;
  if (!a.http.empty()) {
    const auto endpoint = core::parse_host_port(a.http, 1);  // checked by --http
    acc = transport::http_mtp::Endpoint{endpoint.host, endpoint.port,
                                        mtp_options.server.tls != nullptr};
    po.addresses.push_back(acc->url());
  }
  platform::Platform platform(po);
  platform.create_agent<transport::PingAgent>("ping");
  start_agents(platform, a.agents);
  std::unique_ptr<transport::http_mtp::HttpMtp> http;
  if (acc) {
    http = std::make_unique<transport::http_mtp::HttpMtp>(platform, *acc, mtp_options);
    http->start();
    platform.add_transport(http->transport());
  }
  std::shared_ptr<transport::mqtt::MqttContainer> link;
  if (!a.broker.url.empty()) {
    link = open_link(platform, main_link_options(a.broker), "--mqtt");
    link->start();
  }
  std::unique_ptr<web::Dashboard> dashboard;  // after the platform: destroyed first
  if (!a.web.empty()) {
    const auto endpoint = core::parse_host_port(a.web);  // checked by --web
    dashboard = std::make_unique<web::Dashboard>(endpoint.host, endpoint.port,
                                                 dashboard_options(a.tls, a.web_token));
    dashboard->attach(platform);
    print_line("dashboard " + dashboard->url());
  }
  Federation federation(platform, a.federate);
  print_line("ready platform " + a.name + " container Main-Container" +
             (http ? " http " + http->address() : std::string()));
  serve(platform, "cli", a.request_timeout);
  federation.leave();
  if (mtp_options.permissions)
    print_line("event permissions permitted " +
               std::to_string(mtp_options.permissions->permitted()) + " refused " +
               std::to_string(mtp_options.permissions->refused()));
  if (dashboard) dashboard->detach();
  if (link) link->stop();
  if (http) http->stop();
}

void run_join(const PlatformArgs& a) {
  auto po = prepare(a);
  po.management_agents = false;
  platform::Platform platform(po);
  const auto link =
      open_link(platform, peripheral_link_options(a.broker, a.container), "--container");
  platform.add_transport(link);
  start_agents(platform, a.agents);
  link->start();
  print_line("ready platform " + a.name + " container " + a.container);
  serve(platform, "cli-" + a.container, a.request_timeout);
  link->stop();
}

void add_common(CLI::App& app, PlatformArgs& a) {
  app.add_option(
      "--agent", a.agents,
      "start an agent NAME[:TYPE], TYPE " + agent_types().names_text() + " (default echo)");
  add_broker_credentials(app, a.broker, true);
  app.add_option("--death-timeout", a.broker.death_timeout,
                 "seconds from a container's last will until its agents are deregistered "
                 "(default 2; keep-alive: this / 1.5, at least 2)");
  app.add_option("--request-timeout", a.request_timeout,
                 "seconds a stdin request waits for its answer (default 5)")
      ->check(CLI::PositiveNumber);
  app.add_option("--threads", a.threads, "scheduler worker threads (default 2)")
      ->check(CLI::PositiveNumber);
}

void setup_platform(CLI::App& root) {
  auto& group = command_group(root, "platform",
                              "Run an agent platform whose containers live in several processes");
  auto args = std::make_shared<PlatformArgs>();
  auto* main = group.add_subcommand("main", "Run the main container (AMS, DF, ping agent)");
  main->add_option("--mqtt", args->broker.url, "MQTT v5 broker URL, e.g. tcp://127.0.0.1:1883")
      ->check(broker_url_check());
  main->add_option("--name", args->name, "platform name (default coral)");
  main->add_option("--federate", args->federate,
                   "federate this platform's DF both ways with this remote DF "
                   "(NAME@PLATFORM,ACC-URL, e.g. df@jadeplat,http://127.0.0.1:7778/acc): searches "
                   "with max-depth >= 1 in either reach the other's registrations; repeatable")
      ->check(agent_address_check());
  main->add_option("--permissions", args->permissions, kPermissionsHelp)->check(CLI::ExistingFile);
  main->add_option("--http", args->http,
                   "expose the ACC at http://HOST:PORT/acc (https:// with --tls-cert)")
      ->check(host_port_check(1));
  add_tls_options(main, args->tls);
  main->add_option("--web", args->web,
                   "serve the dashboard (platform view, message sniffer) at http://HOST:PORT/ "
                   "(https:// with --tls-cert)")
      ->check(host_port_check());
  add_web_token_option(main, args->web_token);
  add_common(*main, *args);
  main->callback([args] { run_main(*args); });

  auto join_args = std::make_shared<PlatformArgs>();
  auto* join = group.add_subcommand("join", "Run a peripheral container of a platform");
  join->add_option("--mqtt", join_args->broker.url, "MQTT v5 broker URL")
      ->required()
      ->check(broker_url_check());
  join->add_option("--platform", join_args->name, "the platform to join")->required();
  join->add_option("--container", join_args->container, "this container's name")->required();
  add_common(*join, *join_args);
  join->callback([join_args] { run_join(*join_args); });
}

}  // namespace

CORAL_REGISTER_COMMAND("platform", setup_platform);

}  // namespace coral::apps
