#pragma once
/// \file
/// A container of a platform spread over several hosts, linked through an MQTT v5 broker
/// (Eclipse Paho MQTT C++). One MqttContainer per process: the main container's process (AMS,
/// DF; `main = true`) or a peripheral container's process (a Platform built with
/// `management_agents = false`). Topics and framing: mqtt_frame.h.
///
/// - A peripheral plugs itself into its Platform as a MessageTransport: every receiver not in
///   the process goes straight to the container that hosts it (from the retained status
///   topics), or to the main container, which routes it or answers the AMS failure.
/// - The main container keeps one RemoteAgentProxy per agent of every joined container, so the
///   AMS lists them and the MTS routes to them; when a container's last will arrives (or it
///   leaves), the proxies are deleted and the agents' DF entries deregistered.
/// - Frames for one container go out one publish at a time: while a publish awaits its PUBACK,
///   further frames for that container queue up and leave together as one payload when it
///   arrives. A lone message is published at once; under load a publish carries many frames.
/// - QoS 1 everywhere, persistent sessions (clean start off, session expiry of an hour), and
///   buffering while disconnected, so a broker restart loses no message.
/// - A container may send only as the agents it hosts: outgoing messages from any other sender
///   are refused, incoming frames whose sender is not hosted by the publishing container are
///   dropped, logged and counted (the main container, the platform's authority and gateway to
///   other platforms, may send as anyone).

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "platform/ams_orders.h"
#include "platform/message_transport.h"
#include "platform/platform.h"
#include "transport/mqtt/mqtt_frame.h"

namespace mqtt {
class async_client;
class message;
}  // namespace mqtt

namespace coral::transport::mqtt {

/// Connection settings of one container.
struct MqttOptions {
  /// Broker URL: tcp://host:port, or ssl://host:port for TLS (mqtts:// is accepted too).
  std::string url = "tcp://127.0.0.1:1883";
  /// This container's name (the main container is always "Main-Container").
  std::string container = platform::kMainContainerName;
  /// True for the main container's process.
  bool main = false;
  /// Broker authentication (empty user: none).
  std::string user;
  std::string password;
  /// TLS: CA certificates to trust, and an optional client certificate and key (PEM).
  std::string ca_file;
  std::string cert_file;
  std::string key_file;
  /// How long the main container waits after a container's last will before it declares the
  /// container dead and deregisters its agents (one that is back by then, as after a broker
  /// restart, stays). A killed process's will comes at once (its TCP connection closes); a silent
  /// one's after 1.5 × the keep-alive, which is death_timeout / 1.5 but at least 2 s.
  std::chrono::milliseconds death_timeout{2000};
  /// How long start() waits for the broker (and, for a peripheral, the main container).
  std::chrono::milliseconds connect_timeout{10000};
  /// Frames that queue up for a container while its previous publish awaits the PUBACK leave
  /// together, up to this many bytes per publish. 0: every frame is its own publish.
  std::size_t batch_bytes = 64 * 1024;
  /// At most this many bytes of frames wait for one container (while the broker is away, say);
  /// a message beyond it is refused (its sender gets the MTS failure), none is dropped silently.
  std::size_t max_queued_bytes = 64 * 1024 * 1024;
};

/// "a b c" for a set of names, "-" for none (event lines).
std::string join_names(const std::set<std::string>& names);
/// The port of a broker URL; 1883 (tcp://) or 8883 (ssl://) when it names none.
int port_of(const std::string& url);

/// The MQTT link of one container process.
class MqttContainer : public platform::MessageTransport,
                      public std::enable_shared_from_this<MqttContainer> {
 public:
  /// Prepares the link; nothing is connected before start(). Throws core::Error for bad names.
  MqttContainer(platform::Platform& platform, MqttOptions options);
  ~MqttContainer() override;

  /// Connects, subscribes, announces this container and waits until the broker echoes the
  /// announcement (and, for a peripheral, until the main container is known to be online).
  /// Throws core::Error naming the broker and the cause (refused credentials, no broker, …).
  void start();
  /// Announces that the container leaves (its agents are deregistered) and disconnects.
  void stop();

  /// Called (from the MQTT thread) with one line per notable event: joins, deaths, rejections.
  void set_event_handler(std::function<void(const std::string&)> handler);

  // ---- MessageTransport (used by a peripheral's Platform) ----
  std::string name() const override { return "mqtt"; }
  bool can_reach(const acl::AgentId& receiver) const override;
  platform::DeliveryResult send(const acl::AclMessage& message,
                                const acl::AgentId& receiver) override;

  /// Publishes `message` for `receiver` to the container that hosts it (used by proxies);
  /// false, with the reason in `why` when given, if it was refused.
  bool publish_frame(const std::string& container, const acl::AclMessage& message,
                     const std::string& receiver, std::string* why = nullptr);
  /// Main container: carries the AMS's order for `agent` to the container that hosts it
  /// (platform/ams_orders.h: the request, and its carrying out there, are the platform's).
  bool publish_order(const std::string& container, platform::AmsOrder order,
                     const std::string& agent);

  /// Frames dropped because their sender is not hosted by the publishing container.
  std::uint64_t rejected_count() const { return rejected_.load(); }
  /// Frames or statuses that could not be decoded.
  std::uint64_t malformed_count() const { return malformed_.load(); }
  /// Frames handed to the broker, and the publishes that carried them.
  std::uint64_t sent_frames() const { return sent_frames_.load(); }
  std::uint64_t sent_payloads() const { return sent_payloads_.load(); }
  /// Messages refused because too many bytes already waited for their container.
  std::uint64_t refused_count() const { return refused_.load(); }
  /// Containers known to be online (names), this one included.
  std::vector<std::string> online_containers() const;

 private:
  struct Outbox;
  struct Remote {
    std::uint64_t incarnation = 0;
    bool online = false;
    std::set<std::string> agents;
  };
  void on_message(const std::shared_ptr<const ::mqtt::message>& msg);
  void on_status(const std::string& container, std::string_view payload);
  void on_payload(const std::string& source, std::string_view payload);
  void on_frame(const std::string& source, const Frame& frame);
  void carry_out_order(const acl::AclMessage& message);
  bool try_publish(const std::string& container, std::string payload, Outbox* box);
  void send_next(Outbox& box);
  void drain_outboxes(std::chrono::milliseconds timeout);
  // Disconnects the client whatever its state (ends its automatic reconnection); never throws.
  void disconnect_client() noexcept;
  void apply_remote(const std::string& container, const Remote& before, const Remote& after);
  void deregister_agents(const std::string& container, const std::set<std::string>& agents);
  // Announces this container and its agents (retained). Never from a Paho callback: they run
  // under Paho's lock, which publishing takes, and this publishes under publish_mutex_.
  void publish_status();
  std::set<std::string> local_agents() const;
  void event(const std::string& line);
  void watch_local_agents();
  void declare_deaths();

  platform::Platform& platform_;
  MqttOptions options_;
  std::string platform_name_;
  std::uint64_t incarnation_;
  std::unique_ptr<::mqtt::async_client> client_;
  std::function<void(const std::string&)> event_handler_;

  mutable std::mutex mutex_;
  std::condition_variable cv_;
  bool echoed_ = false;
  bool stopping_ = false;
  // Set by the connected handler on a reconnect: the watcher publishes the status again
  // (watch_local_agents; the handler runs under Paho's lock and must not publish itself).
  bool republish_ = false;
  std::map<std::string, Remote> remotes_;          // container → status
  std::map<std::string, std::string> agent_home_;  // agent full name → container
  // The agents of the last status handed to the client (publish_status).
  std::set<std::string> published_agents_;
  std::map<std::string, platform::Container*> proxy_containers_;  // main only
  // Main only: agents that left a live container, for the watcher to deregister.
  std::vector<std::pair<std::string, std::set<std::string>>> deregistrations_;
  // Main only: containers whose last will arrived, with the time it did. They are declared dead
  // once the main container has been connected for death_timeout since then (a broker that
  // restarts publishes every will, and the containers come back within that time).
  std::map<std::string, std::pair<std::uint64_t, std::chrono::steady_clock::time_point>>
      pending_deaths_;
  std::chrono::steady_clock::time_point last_connect_;
  std::mutex publish_mutex_;
  std::mutex out_mutex_;
  std::condition_variable out_cv_;
  std::map<std::string, std::unique_ptr<Outbox>> outboxes_;  // container → its outbox
  std::thread watcher_;
  std::atomic<std::uint64_t> rejected_{0}, malformed_{0}, sent_frames_{0}, sent_payloads_{0},
      refused_{0};
};

}  // namespace coral::transport::mqtt
