#include "platform/platform.h"

#include <algorithm>

#include <mutex>

#include <spdlog/spdlog.h>

#include "acl/sl_expression.h"
#include "acl/string_codec.h"
#include "core/error.h"
#include "platform/agent_management.h"
#include "platform/ams_agent.h"
#include "platform/df_agent.h"

namespace coral::platform {

Platform::Platform(PlatformOptions options) : options_(std::move(options)) {
  core::require(
      !options_.name.empty() && options_.name.find_first_of(" \t\r\n()\"@") == std::string::npos,
      "platform name \"" + options_.name + "\" is not valid");
  if (!options_.clock) options_.clock = std::make_shared<SteadyClock>();
  containers_.push_back(std::make_unique<Container>(*this, kMainContainerName, options_.scheduler));
  main_container_ = containers_.front().get();
  if (options_.management_agents) {
    main_container().create_agent<AmsAgent>("ams");
    main_container().create_agent<DfAgent>("df");
  }
}

Platform::~Platform() {
  // Peripheral containers first, then the main one (AMS and DF go last).
  for (size_t i = containers_.size(); i-- > 0;) containers_[i]->shutdown();
  for (size_t i = containers_.size(); i-- > 0;) containers_[i].reset();
}

Container& Platform::create_container(const std::string& name, SchedulerOptions options) {
  std::lock_guard lock(containers_mutex_);
  for (const auto& c : containers_)
    core::require(c->name() != name, "container \"" + name + "\" already exists");
  containers_.push_back(std::make_unique<Container>(*this, name, options));
  return *containers_.back();
}

acl::AgentId Platform::make_aid(const std::string& local_name) const {
  return acl::AgentId(local_name + "@" + options_.name, options_.addresses);
}

std::string Platform::full_name(std::string_view name) const {
  if (name.find('@') != std::string_view::npos) return std::string(name);
  return std::string(name) + "@" + options_.name;
}

void Platform::register_agent(const std::shared_ptr<Agent>& agent) {
  std::unique_lock lock(registry_mutex_);
  auto [it, inserted] = registry_.try_emplace(agent->aid().name, agent);
  if (!inserted) {
    throw core::Error("agent name \"" + agent->aid().name + "\" is already in use on platform " +
                      options_.name);
  }
}

void Platform::unregister_agent(const Agent& agent) {
  {
    std::unique_lock lock(registry_mutex_);
    auto it = registry_.find(agent.aid().name);
    if (it == registry_.end()) return;
    auto held = it->second.lock();
    if (held && held.get() != &agent) return;  // the name went to another agent meanwhile
    registry_.erase(it);
  }
  std::shared_lock lock(exit_observers_mutex_);
  for (const auto& [id, observer] : exit_observers_) observer(agent.aid());
}

Platform::ObserverId Platform::add_exit_observer(
    std::function<void(const acl::AgentId&)> observer) {
  std::unique_lock lock(exit_observers_mutex_);
  const ObserverId id = ++next_exit_observer_;
  exit_observers_.emplace_back(id, std::move(observer));
  return id;
}

void Platform::remove_exit_observer(ObserverId id) {
  std::unique_lock lock(exit_observers_mutex_);  // waits for observers running now
  std::erase_if(exit_observers_, [id](const auto& entry) { return entry.first == id; });
}

void Platform::register_agent_type(const std::string& type,
                                   std::function<std::shared_ptr<Agent>()> factory) {
  std::unique_lock lock(registry_mutex_);
  factories_[type] = std::move(factory);
}

std::shared_ptr<Agent> Platform::create_agent_of_type(const std::string& local_name,
                                                      const std::string& type) {
  std::function<std::shared_ptr<Agent>()> factory;
  {
    std::shared_lock lock(registry_mutex_);
    auto it = factories_.find(type);
    if (it == factories_.end()) {
      throw core::Error("unknown agent type \"" + type + "\"",
                        "register it with Platform::register_agent_type");
    }
    factory = it->second;
  }
  return main_container().start_agent(local_name, factory());
}

std::shared_ptr<Agent> Platform::find_agent(std::string_view name) const {
  std::string full = full_name(name);
  std::shared_lock lock(registry_mutex_);
  auto it = registry_.find(full);
  return it == registry_.end() ? nullptr : it->second.lock();
}

bool Platform::kill_agent(std::string_view name) {
  auto agent = find_agent(name);
  if (!agent) return false;
  agent->kill();
  return true;
}

bool Platform::suspend_agent(std::string_view name) {
  auto agent = find_agent(name);
  if (!agent) return false;
  agent->suspend();
  return true;
}

bool Platform::resume_agent(std::string_view name) {
  auto agent = find_agent(name);
  if (!agent) return false;
  agent->resume();
  return true;
}

std::vector<AmsAgentDescription> Platform::search_agents(std::optional<std::string> name,
                                                         size_t max_results) const {
  std::vector<AmsAgentDescription> result;
  std::shared_lock lock(registry_mutex_);
  for (const auto& [agent_name, weak] : registry_) {
    if (result.size() >= max_results) break;
    if (name && *name != agent_name) continue;
    if (auto agent = weak.lock()) {
      result.push_back({agent->aid(), agent->state(), agent->container().name()});
    }
  }
  return result;
}

PlatformDescription Platform::description() const {
  PlatformDescription d;
  d.name = options_.name;
  d.addresses = options_.addresses;
  d.services = {"fipa.agent-management.ams", "fipa.agent-management.df", "fipa.mts"};
  std::shared_lock lock(registry_mutex_);
  d.agent_count = registry_.size();
  return d;
}

void Platform::add_transport(std::shared_ptr<MessageTransport> transport) {
  core::require(transport != nullptr, "add_transport was given no transport");
  std::unique_lock lock(registry_mutex_);
  transports_.push_back(std::move(transport));
}

Platform::ObserverId Platform::add_message_observer(
    std::function<void(const acl::AclMessage&)> observer) {
  std::unique_lock lock(observers_mutex_);
  const ObserverId id = ++next_observer_;
  observers_.emplace_back(id, std::move(observer));
  has_observers_.store(true, std::memory_order_release);
  return id;
}

void Platform::remove_message_observer(ObserverId id) {
  std::unique_lock lock(observers_mutex_);  // waits for observers running now
  std::erase_if(observers_, [id](const auto& entry) { return entry.first == id; });
  has_observers_.store(!observers_.empty(), std::memory_order_release);
}

void Platform::send(acl::AclMessage message) {
  routed_.fetch_add(1, std::memory_order_relaxed);
  if (has_observers_.load(std::memory_order_acquire)) {
    std::shared_lock lock(observers_mutex_);
    for (const auto& [id, observer] : observers_) observer(message);
  }
  if (message.receivers.size() == 1) {
    const acl::AgentId& receiver = message.receivers.front();
    route(message, receiver);
    return;
  }
  for (const auto& receiver : message.receivers) route(message, receiver);
}

void Platform::route(const acl::AclMessage& message, const acl::AgentId& receiver) {
  std::string name = full_name(receiver.name);
  std::shared_ptr<Agent> local;
  std::vector<std::shared_ptr<MessageTransport>> transports;
  {
    std::shared_lock lock(registry_mutex_);
    auto it = registry_.find(name);
    if (it != registry_.end()) local = it->second.lock();
    if (!local) transports = transports_;
  }
  if (local) {
    local->deliver(message);
    return;
  }
  std::string reason = "Agent not found: " + name;
  bool foreign = acl::AgentId(name).platform() != options_.name;
  // A foreign receiver is never sent to this platform's own addresses: the message would come
  // back here and be sent again, for ever (a port of a closed peer handed to our own ACC).
  acl::AgentId target = receiver;
  if (foreign)
    std::erase_if(target.addresses, [this](const std::string& address) {
      return std::find(options_.addresses.begin(), options_.addresses.end(), address) !=
             options_.addresses.end();
    });
  if (foreign && !receiver.addresses.empty() && target.addresses.empty()) {
    send_failure(message, receiver, "its address is this platform's own, and it is not here");
    return;
  }
  // Same-platform receivers not in this process may live in a container on another host.
  for (const auto& transport : transports) {
    if (!transport->can_reach(target)) continue;
    DeliveryResult result = transport->send(message, target);
    if (result.delivered) return;
    reason = transport->name() + ": " + result.error;
    break;
  }
  if (foreign && transports.empty())
    reason = "no transport reaches platform " + std::string(acl::AgentId(name).platform());
  send_failure(message, receiver, reason);
}

void Platform::send_failure(const acl::AclMessage& original, const acl::AgentId& receiver,
                            const std::string& reason) {
  acl::AgentId ams = ams_aid();
  // Never answer a failure with a failure, nor a message without a sender.
  if (!original.sender || original.sender->name == ams.name ||
      original.performative == acl::Performative::kFailure) {
    spdlog::warn("MTS: dropped undeliverable {} for {}: {}", acl::to_string(original.performative),
                 receiver.name, reason);
    return;
  }
  using acl::SlExpression;
  SlExpression action =
      SlExpression::list({SlExpression::word("action"), acl::agent_id_to_sl(*original.sender),
                          SlExpression::list({SlExpression::word("ACLMessage")})});
  SlExpression error = SlExpression::list(
      {SlExpression::word("MTS-error"), acl::agent_id_to_sl(receiver),
       SlExpression::list({SlExpression::word("internal-error"), SlExpression::string(reason)})});
  acl::AclMessage failure(acl::Performative::kFailure);
  failure.sender = ams;
  failure.receivers = {*original.sender};
  failure.content = SlExpression::list({action, error}).to_string();
  failure.language = kSlLanguage;
  failure.ontology = kAgentManagementOntology;
  failure.protocol = original.protocol;
  failure.conversation_id = original.conversation_id;
  failure.in_reply_to = original.reply_with;
  send(std::move(failure));
}

void Platform::deliver_encoded(std::string_view text) { send(acl::parse_message(text)); }

}  // namespace coral::platform
