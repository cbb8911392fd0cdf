#pragma once
/// \file
/// The agent platform: containers, the white pages of the AMS, the yellow pages of the DF and
/// the message transport service (MTS) that routes every message: to a local agent, to the
/// first plugged-in transport that can reach the receiver, or back to the sender as the AMS
/// failure of FIPA SC00023 when the receiver is unknown.

#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <shared_mutex>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "acl/acl_message.h"
#include "platform/container.h"
#include "platform/df_directory.h"
#include "platform/message_transport.h"

namespace coral::platform {

/// Platform settings.
struct PlatformOptions {
  /// The platform name, the part after '@' in every agent name.
  std::string name = "coral";
  /// Transport addresses put in every local AID (e.g. "http://host:7778/acc"), so that
  /// foreign platforms can route replies.
  std::vector<std::string> addresses;
  /// Scheduler of the main container.
  SchedulerOptions scheduler;
  /// The clock of every container's timers (platform/clock.h); nullptr = real time.
  std::shared_ptr<Clock> clock;
  /// Creates the AMS and the DF in the main container. False in the process of a peripheral
  /// container on another host (transport/mqtt): those agents live in the main container's
  /// process and are reached through a transport.
  bool management_agents = true;
};

/// What the AMS knows about one agent (SC00023 ams-agent-description).
struct AmsAgentDescription {
  acl::AgentId name;
  AgentState state = AgentState::kActive;
  std::string container;
};

/// SC00023 platform-description: the platform name and its services.
struct PlatformDescription {
  std::string name;
  std::vector<std::string> addresses;
  std::vector<std::string> services;  // e.g. "fipa.agent-management.ams"
  size_t agent_count = 0;
};

/// An agent platform living in this process.
class Platform {
 public:
  explicit Platform(PlatformOptions options = {});
  /// Deletes every agent (take_down runs) and stops the containers.
  ~Platform();
  Platform(const Platform&) = delete;
  Platform& operator=(const Platform&) = delete;

  /// The platform name.
  const std::string& name() const { return options_.name; }
  /// The clock of every timer on this platform.
  Clock& clock() const { return *options_.clock; }
  /// The same, shared (for parts that outlive a container, e.g. a camera on the platform's time).
  const std::shared_ptr<Clock>& shared_clock() const { return options_.clock; }
  /// The container hosting the AMS and the DF (thread-safe: it never changes).
  Container& main_container() { return *main_container_; }
  /// Adds a peripheral container with its own scheduler (thread-safe: the MQTT link adds one
  /// from its own thread when a container joins).
  Container& create_container(const std::string& name, SchedulerOptions options = {});
  /// The AID `local_name@platform` with the platform's addresses.
  acl::AgentId make_aid(const std::string& local_name) const;
  /// The full name for `name` (adds "@platform" when it has no '@').
  std::string full_name(std::string_view name) const;

  /// Creates and starts an agent of type A in the main container.
  template <class A, class... Args>
  std::shared_ptr<A> create_agent(const std::string& local_name, Args&&... args) {
    return main_container().create_agent<A>(local_name, std::forward<Args>(args)...);
  }

  // ---- AMS, typed API (thread-safe) ----

  /// Registers a factory so that agents of `type` can be created by name (also over ACL).
  void register_agent_type(const std::string& type,
                           std::function<std::shared_ptr<Agent>()> factory);
  /// Creates an agent of a registered type; throws core::Error for an unknown type or a taken name.
  std::shared_ptr<Agent> create_agent_of_type(const std::string& local_name,
                                              const std::string& type);
  /// The agent with this (full or local) name, or nullptr.
  std::shared_ptr<Agent> find_agent(std::string_view name) const;
  /// Deletes the agent (Agent::kill); false if there is none of that name.
  bool kill_agent(std::string_view name);
  /// Suspends the agent; false if there is none.
  bool suspend_agent(std::string_view name);
  /// Resumes the agent; false if there is none.
  bool resume_agent(std::string_view name);
  /// All agents (at most `max_results`), optionally only those whose name is `name`.
  std::vector<AmsAgentDescription> search_agents(
      std::optional<std::string> name = std::nullopt,
      size_t max_results = static_cast<size_t>(-1)) const;
  /// The platform description.
  PlatformDescription description() const;
  /// The AMS's AID.
  acl::AgentId ams_aid() const { return make_aid("ams"); }
  /// The DF's AID.
  acl::AgentId df_aid() const { return make_aid("df"); }

  // ---- DF, typed API ----

  /// The yellow pages (thread-safe); the DF agent answers ACL requests from the same data.
  DfDirectory& df() { return df_; }

  // ---- message transport service ----

  /// Routes `message` to each receiver (thread-safe).
  void send(acl::AclMessage message);
  /// Plugs in a transport for receivers outside this process; tried in the order added, for
  /// receivers of other platforms and for receivers of this platform not found in this process.
  void add_transport(std::shared_ptr<MessageTransport> transport);
  /// Delivers a message that a transport received, encoded in the SC00070 string form;
  /// throws acl::ParseError if it is malformed.
  void deliver_encoded(std::string_view text);
  /// Identifies a message observer (for remove_message_observer).
  using ObserverId = std::uint64_t;
  /// Calls `observer` with every message the MTS routes (before delivery, on the sender's
  /// thread; keep it short and thread-safe). For sniffers, timelines and dashboards.
  ObserverId add_message_observer(std::function<void(const acl::AclMessage&)> observer);
  /// Removes an observer; once this returns it is not running and is never called again. Not
  /// from inside an observer. Unknown ids are ignored.
  void remove_message_observer(ObserverId id);
  /// Sends the sender of `original` the AMS's failure of SC00023, `((action <sender>
  /// (ACLMessage)) (MTS-error <receiver> (internal-error "<reason>")))`, in reply to it: what the
  /// MTS does for a receiver it cannot reach, and what a transport or proxy does when a message
  /// it had accepted could not be passed on. Never answers a failure, nor a message without a
  /// sender (those are logged).
  void send_failure(const acl::AclMessage& original, const acl::AgentId& receiver,
                    const std::string& reason);
  /// Calls `observer` with the AID of every agent that leaves the platform (deleted, killed, or
  /// a remote agent's proxy removed when its container died), after it left, on the thread that
  /// removed it (keep it short and thread-safe: post an event). The AMS's dead-agent
  /// subscriptions are built on it (ams_agent.h). Removal as for message observers.
  ObserverId add_exit_observer(std::function<void(const acl::AgentId&)> observer);
  void remove_exit_observer(ObserverId id);
  /// Messages routed since start (for statistics).
  std::uint64_t messages_routed() const { return routed_.load(std::memory_order_relaxed); }

 private:
  friend class Container;
  void register_agent(const std::shared_ptr<Agent>& agent);
  void unregister_agent(const Agent& agent);
  void route(const acl::AclMessage& message, const acl::AgentId& receiver);

  PlatformOptions options_;
  DfDirectory df_;
  mutable std::shared_mutex registry_mutex_;
  std::unordered_map<std::string, std::weak_ptr<Agent>> registry_;
  std::map<std::string, std::function<std::shared_ptr<Agent>()>> factories_;
  std::vector<std::shared_ptr<MessageTransport>> transports_;
  std::atomic<std::uint64_t> routed_{0};
  mutable std::shared_mutex observers_mutex_;
  std::vector<std::pair<ObserverId, std::function<void(const acl::AclMessage&)>>> observers_;
  ObserverId next_observer_ = 0;
  std::atomic<bool> has_observers_{false};
  mutable std::shared_mutex exit_observers_mutex_;
  std::vector<std::pair<ObserverId, std::function<void(const acl::AgentId&)>>> exit_observers_;
  ObserverId next_exit_observer_ = 0;
  std::mutex containers_mutex_;
  std::vector<std::unique_ptr<Container>> containers_;  // under containers_mutex_
  // containers_.front(), set once by the constructor: read without containers_mutex_, since
  // create_container() may grow containers_ on another thread meanwhile.
  Container* main_container_ = nullptr;
};

}  // namespace coral::platform
