#include "transport/mqtt/mqtt_container.h"

#include <cstdlib>
#include <random>
#include <utility>

#include <mqtt/async_client.h>
#include <spdlog/spdlog.h>

#include "core/endpoint.h"
#include "core/error.h"
#include "transport/mqtt/mqtt_outbox.h"
#include "transport/mqtt/remote_agent_proxy.h"
#include "transport/mqtt/socket_options.h"
#include "transport/mqtt/tls_diagnosis.h"

namespace coral::transport::mqtt {
namespace {

constexpr int kSessionExpirySeconds = 3600;
const std::string kMainContainer = platform::kMainContainerName;

std::uint64_t random_incarnation() {
  std::random_device device;
  return (static_cast<std::uint64_t>(device()) << 32 | device()) & 0x7fffffffffffffffULL;
}

}  // namespace

int port_of(const std::string& url) { return core::parse_broker_url(url).port; }

MqttContainer::MqttContainer(platform::Platform& platform, MqttOptions options)
    : platform_(platform),
      options_(std::move(options)),
      platform_name_(platform.name()),
      incarnation_(random_incarnation()) {
  options_.url = core::parse_broker_url(options_.url).url();  // tcp:// or ssl://
  require_topic_safe(platform_name_, "platform name");
  require_topic_safe(options_.container, "container name");
  if (options_.main && options_.container != kMainContainer)
    throw core::Error("the main container must be named " + kMainContainer);
  if (!options_.main && options_.container == kMainContainer)
    throw core::Error("container name " + kMainContainer + " is the main container's",
                      "give the joining container another --container name");
  core::require(options_.death_timeout.count() > 0, "the death timeout must be positive");
}

MqttContainer::~MqttContainer() {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  cv_.notify_all();
  if (watcher_.joinable()) watcher_.join();
  if (client_) {
    disconnect_client();
    client_.reset();  // Before the outboxes, which its outstanding tokens call back.
  }
}

void MqttContainer::disconnect_client() noexcept {
  // Also when the connection is already lost: disconnecting is what ends the client's automatic
  // reconnection, which must not be under way while the client is destroyed (Paho's send thread
  // would still use it). A client that is not connected answers "disconnected": nothing to wait.
  try {
    client_->disconnect()->wait_for(std::chrono::seconds(2));
  } catch (const std::exception&) {
  }
}

void MqttContainer::set_event_handler(std::function<void(const std::string&)> handler) {
  std::lock_guard lock(mutex_);
  event_handler_ = std::move(handler);
}

void MqttContainer::event(const std::string& line) {
  std::function<void(const std::string&)> handler;
  {
    std::lock_guard lock(mutex_);
    handler = event_handler_;
  }
  spdlog::info("mqtt: {}", line);
  if (handler) handler(line);
}

void MqttContainer::start() {
  ::mqtt::create_options create(MQTTVERSION_5);
  create.set_send_while_disconnected(true, true);
  create.set_max_buffered_messages(1 << 20);
  std::string client_id = "coral." + platform_name_ + "." + options_.container;
  client_ = std::make_unique<::mqtt::async_client>(options_.url, client_id, create);
  client_->set_message_callback([this](const ::mqtt::const_message_ptr& msg) { on_message(msg); });
  client_->set_connected_handler([this](const std::string&) {
    bool first;
    {
      std::lock_guard lock(mutex_);
      first = !echoed_;
    }
    enable_tcp_nodelay(port_of(options_.url));
    {
      std::lock_guard lock(mutex_);
      last_connect_ = std::chrono::steady_clock::now();
      // The status goes out again from the watcher thread, not from here: Paho calls this
      // handler holding its own lock, which publish() takes, and publish_status() publishes
      // under publish_mutex_; taking publish_mutex_ here would deadlock with a status being
      // published meanwhile (a watcher's or a sender's).
      if (!first) republish_ = true;
    }
    if (!first) {
      cv_.notify_all();
      event("reconnected to the broker");
    }
  });
  client_->set_connection_lost_handler(
      [this](const std::string& cause) { event("connection to the broker lost: " + cause); });

  ::mqtt::connect_options connect;
  connect.set_mqtt_version(MQTTVERSION_5);
  connect.set_clean_start(false);
  connect.set_properties(
      ::mqtt::properties{{::mqtt::property::SESSION_EXPIRY_INTERVAL, kSessionExpirySeconds}});
  // At least 2 s: with 1 s, Paho C let idle clients of a busy process miss their pings, and the
  // broker dropped them (in half of the benchmark's runs; none in its runs with 2 s).
  auto keep_alive = std::max<long>(2, options_.death_timeout.count() * 2 / 3000);
  connect.set_keep_alive_interval(static_cast<int>(keep_alive));
  connect.set_connect_timeout(std::chrono::duration_cast<std::chrono::seconds>(
      std::max(options_.connect_timeout, std::chrono::milliseconds(1000))));
  connect.set_automatic_reconnect(1, 1);
  connect.set_max_inflight(65535);
  ContainerStatus will_status{false, incarnation_, {}};
  connect.set_will_message(::mqtt::make_message(status_topic(platform_name_, options_.container),
                                                encode_status(will_status), kQos, true));
  if (!options_.user.empty()) {
    connect.set_user_name(options_.user);
    connect.set_password(options_.password);
  }
  if (options_.url.rfind("ssl://", 0) == 0) {
    ::mqtt::ssl_options ssl;
    if (!options_.ca_file.empty()) ssl.set_trust_store(options_.ca_file);
    if (!options_.cert_file.empty()) ssl.set_key_store(options_.cert_file);
    if (!options_.key_file.empty()) ssl.set_private_key(options_.key_file);
    ssl.set_enable_server_cert_auth(true);
    ssl.set_verify(true);  // The certificate must also name the host of the URL.
    // No ssl_options error handler: Paho C++ 1.2 hands Paho C a pointer to a copy of the options
    // that is gone once connect() returns, and a later TLS error calls into it. A refusal is
    // explained by tls_diagnosis() instead.
    connect.set_ssl(ssl);
  }

  const std::string where = "MQTT broker " + options_.url;
  try {
    auto token = client_->connect(connect);
    if (!token->wait_for(options_.connect_timeout))
      throw core::Error(where + ": no answer to CONNECT within " +
                        std::to_string(options_.connect_timeout.count()) + " ms");
    auto sub_options = ::mqtt::subscribe_options(true);  // no local: no echo of own frames
    client_->subscribe(inbox_filter(platform_name_, options_.container), kQos, sub_options)
        ->wait_for(options_.connect_timeout);
    client_->subscribe(status_filter(platform_name_), kQos)->wait_for(options_.connect_timeout);
  } catch (const ::mqtt::exception& e) {
    std::string reason = e.get_reason_code() != 0
                             ? ::mqtt::exception::reason_code_str(e.get_reason_code())
                             : e.what();
    if (options_.url.rfind("ssl://", 0) == 0) {
      std::string tls =
          tls_diagnosis({options_.url, options_.ca_file, options_.cert_file, options_.key_file});
      if (!tls.empty()) reason += " (TLS: " + tls + ")";
    }
    client_.reset();  // No reconnecting in the background after a refusal.
    throw core::Error(where + " refused container " + options_.container + ": " + reason,
                      "check --mqtt, --user/--password and TLS options");
  }
  publish_status();
  std::unique_lock lock(mutex_);
  bool ok = cv_.wait_for(lock, options_.connect_timeout, [&] {
    if (!echoed_) return false;
    if (options_.main) return true;
    auto it = remotes_.find(kMainContainer);
    return it != remotes_.end() && it->second.online;
  });
  if (!ok) {
    if (!echoed_)
      throw core::Error(
          where + ": the container's announcement was not echoed",
          "is the user allowed to publish and subscribe on coral/" + platform_name_ + "/#?");
    throw core::Error(
        "platform " + platform_name_ + " has no main container online at " + options_.url,
        "start `coral platform main --mqtt URL --name " + platform_name_ + "` first");
  }
  lock.unlock();
  watcher_ = std::thread([this] { watch_local_agents(); });
}

void MqttContainer::stop() {
  {
    std::lock_guard lock(mutex_);
    if (stopping_) return;
    stopping_ = true;
  }
  cv_.notify_all();
  if (watcher_.joinable()) watcher_.join();
  if (!client_) return;
  drain_outboxes(std::chrono::seconds(2));
  try {
    ContainerStatus gone{false, incarnation_, {}};
    client_
        ->publish(status_topic(platform_name_, options_.container), encode_status(gone), kQos, true)
        ->wait_for(std::chrono::seconds(2));
  } catch (const std::exception& e) {
    spdlog::warn("mqtt: container {} leaving the broker: {}", options_.container, e.what());
  }
  disconnect_client();
}

std::set<std::string> MqttContainer::local_agents() const {
  std::set<std::string> names;
  for (const auto& d : platform_.search_agents()) {
    // The main container announces only itself; proxies are other containers' agents.
    if (options_.main && proxy_containers_.count(d.container)) continue;
    names.insert(d.name.name);
  }
  return names;
}

void MqttContainer::publish_status() {
  std::lock_guard publish_lock(publish_mutex_);
  ContainerStatus status{true, incarnation_, {}};
  std::set<std::string> agents;
  {
    std::lock_guard lock(mutex_);
    agents = local_agents();
  }
  status.agents.assign(agents.begin(), agents.end());
  try {
    client_->publish(status_topic(platform_name_, options_.container), encode_status(status), kQos,
                     true);
    // Published only once handed to the client: send() waits for a status that names the sender,
    // since a frame queued before it would reach the main container first and be rejected.
    std::lock_guard lock(mutex_);
    published_agents_ = agents;
  } catch (const std::exception& e) {
    spdlog::warn("mqtt: publishing the status of {}: {}", options_.container, e.what());
  }
}

void MqttContainer::watch_local_agents() {
  auto period = std::max(options_.death_timeout / 4, std::chrono::milliseconds(50));
  std::unique_lock lock(mutex_);
  auto next_look = std::chrono::steady_clock::now();
  while (!stopping_) {
    cv_.wait_until(lock, next_look,
                   [&] { return stopping_ || republish_ || !deregistrations_.empty(); });
    if (stopping_) break;
    auto leaving = std::move(deregistrations_);
    deregistrations_.clear();
    const bool look = std::chrono::steady_clock::now() >= next_look;
    const bool reconnected = std::exchange(republish_, false);
    const bool changed = reconnected || (look && local_agents() != published_agents_);
    lock.unlock();
    for (const auto& [container, agents] : leaving) {
      deregister_agents(container, agents);
      event("container " + container + " no longer hosts " + join_names(agents) + ": deregistered");
    }
    if (changed) publish_status();
    if (look && options_.main) declare_deaths();
    if (look) next_look = std::chrono::steady_clock::now() + period;
    lock.lock();
  }
}

void MqttContainer::declare_deaths() {
  std::vector<std::pair<std::string, std::set<std::string>>> dead;
  // Asked outside mutex_: Paho holds its own lock while it calls on_message, which takes mutex_.
  if (!client_ || !client_->is_connected()) return;  // Wills may be the broker's restart.
  {
    std::lock_guard lock(mutex_);
    auto now = std::chrono::steady_clock::now();
    for (auto it = pending_deaths_.begin(); it != pending_deaths_.end();) {
      auto& [container, will] = *it;
      auto remote = remotes_.find(container);
      bool still_offline = remote != remotes_.end() && !remote->second.online &&
                           remote->second.incarnation == will.first;
      if (!still_offline) {
        it = pending_deaths_.erase(it);
        continue;
      }
      if (now - std::max(will.second, last_connect_) < options_.death_timeout) {
        ++it;
        continue;
      }
      dead.emplace_back(container, remote->second.agents);
      for (const auto& agent : remote->second.agents) {
        auto home = agent_home_.find(agent);
        if (home != agent_home_.end() && home->second == container) agent_home_.erase(home);
      }
      remote->second.agents.clear();
      it = pending_deaths_.erase(it);
    }
  }
  for (const auto& [container, agents] : dead) {
    deregister_agents(container, agents);
    event("container " + container + " left: deregistered " + join_names(agents));
  }
}

std::vector<std::string> MqttContainer::online_containers() const {
  std::lock_guard lock(mutex_);
  std::vector<std::string> result{options_.container};
  for (const auto& [name, remote] : remotes_)
    if (remote.online && name != options_.container) result.push_back(name);
  return result;
}

}  // namespace coral::transport::mqtt
