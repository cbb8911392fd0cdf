// MqttContainer: what arrives (statuses, frames) and what leaves (frames) — the routing half.

#include <mqtt/async_client.h>
#include <spdlog/spdlog.h>

#include "acl/sl_expression.h"
#include "core/error.h"
#include "platform/ams_orders.h"
#include "transport/mqtt/mqtt_container.h"
#include "transport/mqtt/mqtt_outbox.h"
#include "transport/mqtt/remote_agent_proxy.h"

namespace coral::transport::mqtt {
namespace {

const std::string kMainContainer = platform::kMainContainerName;

}  // namespace

void MqttContainer::on_message(const std::shared_ptr<const ::mqtt::message>& msg) {
  const std::string& topic = msg->get_topic();
  const std::string prefix = "coral/" + platform_name_ + "/";
  std::string_view rest(topic);
  if (rest.substr(0, prefix.size()) != prefix) return;
  rest.remove_prefix(prefix.size());
  std::string source(last_level(topic));
  const std::string& payload = msg->get_payload_ref().str();
  if (rest.rfind("status/", 0) == 0) {
    on_status(source, payload);
  } else if (rest.rfind("inbox/", 0) == 0) {
    on_payload(source, payload);
  }
}

void MqttContainer::on_status(const std::string& container, std::string_view payload) {
  if (payload.empty()) return;  // A cleared retained status.
  ContainerStatus status;
  try {
    status = decode_status(payload);
  } catch (const core::Error& e) {
    malformed_.fetch_add(1);
    spdlog::warn("mqtt: status of container {}: {}", container, e.what());
    return;
  }
  if (container == options_.container) {
    if (status.incarnation != incarnation_) {
      if (status.online)
        spdlog::debug("mqtt: stale status of an earlier run of container {}", container);
      return;
    }
    {
      std::lock_guard lock(mutex_);
      echoed_ = true;
    }
    cv_.notify_all();
    return;
  }
  Remote before, after;
  {
    std::lock_guard lock(mutex_);
    Remote& remote = remotes_[container];
    before = remote;
    if (!status.online && status.incarnation != remote.incarnation) return;  // Stale will.
    if (!status.online) {
      // Keep its agents (senders stay trusted, proxies stay) until it is declared dead.
      remote.online = false;
      if (options_.main)
        pending_deaths_[container] = {status.incarnation, std::chrono::steady_clock::now()};
    } else {
      remote.online = true;
      remote.incarnation = status.incarnation;
      remote.agents.clear();
      for (auto& agent : status.agents) {
        auto [it, inserted] = agent_home_.try_emplace(agent, container);
        if (!inserted && it->second != container) {
          auto other = remotes_.find(it->second);
          if (other != remotes_.end() && other->second.online &&
              other->second.agents.count(agent)) {
            spdlog::warn("mqtt: container {} claims agent {}, hosted by {}; ignored", container,
                         agent, it->second);
            continue;
          }
          it->second = container;
        }
        remote.agents.insert(agent);
      }
      for (const auto& agent : before.agents)
        if (!remote.agents.count(agent)) {
          auto it = agent_home_.find(agent);
          if (it != agent_home_.end() && it->second == container) agent_home_.erase(it);
        }
    }
    after = remote;
  }
  cv_.notify_all();
  apply_remote(container, before, after);
}

void MqttContainer::apply_remote(const std::string& container, const Remote& before,
                                 const Remote& after) {
  if (!options_.main) {
    if (container == kMainContainer && before.online && !after.online)
      event("main container went offline");
    return;
  }
  std::set<std::string> gone, added;
  for (const auto& a : before.agents)
    if (!after.agents.count(a)) gone.insert(a);
  for (const auto& a : after.agents)
    if (!before.agents.count(a)) added.insert(a);
  if (!after.online) return;  // Declared dead later by declare_deaths().
  if (!gone.empty()) {
    // Deregistering waits for the proxies' deletion: the watcher does it, never Paho's thread.
    std::lock_guard lock(mutex_);
    deregistrations_.emplace_back(container, std::move(gone));
    cv_.notify_all();
  }
  if (added.empty()) return;
  platform::Container* host = nullptr;
  {
    std::lock_guard lock(mutex_);
    auto it = proxy_containers_.find(container);
    if (it != proxy_containers_.end()) host = it->second;
  }
  if (!host) {
    try {
      host = &platform_.create_container(container, platform::SchedulerOptions{1, {}});
    } catch (const core::Error& e) {
      spdlog::error("mqtt: container {}: {}", container, e.what());
      return;
    }
    std::lock_guard lock(mutex_);
    proxy_containers_[container] = host;
  }
  for (const auto& name : added) {
    acl::AgentId aid(name);
    if (aid.platform() != platform_name_) continue;
    try {
      host->start_agent(std::string(aid.local_name()),
                        std::make_shared<RemoteAgentProxy>(weak_from_this(), container));
    } catch (const core::Error& e) {
      spdlog::warn("mqtt: agent {} of container {}: {}", name, container, e.what());
    }
  }
  event("container " + container + " joined: " + join_names(after.agents));
}

void MqttContainer::deregister_agents(const std::string& container,
                                      const std::set<std::string>& agents) {
  std::vector<std::shared_ptr<platform::Agent>> deleted;
  for (const auto& name : agents) {
    auto agent = platform_.find_agent(name);
    if (agent && &agent->container() != &platform_.main_container() &&
        agent->container().name() == container) {
      agent->do_delete();
      deleted.push_back(agent);
    }
    try {
      platform_.df().deregister(acl::AgentId(name));
    } catch (const core::Error&) {
      // It had no DF entry.
    }
  }
  // Deletion runs on the agents' workers; wait for it, so that once the caller reports the
  // container gone the AMS no longer lists its agents.
  for (const auto& agent : deleted)
    agent->wait_for_state(platform::AgentState::kDeleted, std::chrono::seconds(2));
}

std::string join_names(const std::set<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : " ") + n;
  return out.empty() ? "-" : out;
}

void MqttContainer::on_payload(const std::string& source, std::string_view payload) {
  DecodedPayload decoded = decode_payload(payload);
  for (const auto& error : decoded.errors) {
    malformed_.fetch_add(1);
    spdlog::warn("mqtt: payload from container {}: {}", source, error);
  }
  for (const auto& frame : decoded.frames) on_frame(source, frame);
}

void MqttContainer::on_frame(const std::string& source, const Frame& frame) {
  const acl::AclMessage& message = frame.message;
  bool trusted = source == kMainContainer;
  if (!trusted && message.sender) {
    std::lock_guard lock(mutex_);
    auto it = remotes_.find(source);
    trusted = it != remotes_.end() && it->second.agents.count(message.sender->name);
  }
  if (!trusted) {
    rejected_.fetch_add(1);
    std::string sender = message.sender ? message.sender->name : "(none)";
    spdlog::warn("mqtt: rejected {} from container {}: sender {} is not hosted there",
                 acl::to_string(message.performative), source, sender);
    event("rejected " + std::string(acl::to_string(message.performative)) + " from container " +
          source + ": sender " + sender + " is not hosted there");
    return;
  }
  const std::string ams = platform_.full_name("ams");
  for (const auto& receiver : frame.receivers) {
    if (!options_.main && receiver == ams) {
      // A peripheral has no AMS: the main container's AMS sends it the orders it gave.
      if (source == kMainContainer)
        carry_out_order(message);
      else
        spdlog::warn("mqtt: an order for the AMS from container {} ignored", source);
      continue;
    }
    auto agent = options_.main ? nullptr : platform_.find_agent(receiver);
    if (agent) {
      agent->deliver(message);
    } else if (options_.main) {
      // Through the MTS: its observers (sniffer, timeline) see what crosses containers, and it
      // delivers, forwards to another container's proxy, or answers the AMS failure.
      acl::AclMessage copy = message;
      copy.receivers = {acl::AgentId(receiver)};
      platform_.send(std::move(copy));
    } else {
      spdlog::warn("mqtt: {} from {} for {}: no such agent in container {}; dropped",
                   acl::to_string(message.performative), source, receiver, options_.container);
    }
  }
}

bool MqttContainer::publish_order(const std::string& container, platform::AmsOrder order,
                                  const std::string& agent) {
  return publish_frame(container, platform::ams_order_request(platform_, order, agent),
                       platform_.full_name("ams"));
}

void MqttContainer::carry_out_order(const acl::AclMessage& message) {
  platform::ParsedAmsOrder order;
  try {
    order = platform::parse_ams_order(platform_, message);
  } catch (const std::exception& e) {
    malformed_.fetch_add(1);
    spdlog::warn("mqtt: an order of the AMS not understood: {}", e.what());
    return;
  }
  try {
    event(platform::carry_out_ams_order(platform_, order));
  } catch (const core::Error& e) {
    spdlog::warn("mqtt: container {}: {}", options_.container, e.what());
  }
}

bool MqttContainer::can_reach(const acl::AgentId& receiver) const {
  if (options_.main) return false;  // The main container reaches remote agents by proxies.
  std::lock_guard lock(mutex_);
  // An agent this container announced but no longer has is simply gone.
  return !published_agents_.count(receiver.name);
}

platform::DeliveryResult MqttContainer::send(const acl::AclMessage& message,
                                             const acl::AgentId& receiver) {
  if (!message.sender) return {false, "the message has no sender"};
  const std::string& sender = message.sender->name;
  auto local = platform_.find_agent(sender);
  if (!local) {
    spdlog::warn("mqtt: refused to send {} as {}: not hosted by container {}",
                 acl::to_string(message.performative), sender, options_.container);
    return {false, "sender " + sender + " is not hosted by container " + options_.container};
  }
  bool announce;
  std::string destination = kMainContainer;
  std::string name = platform_.full_name(receiver.name);
  {
    std::lock_guard lock(mutex_);
    announce = !published_agents_.count(sender);
    auto it = agent_home_.find(name);
    if (it != agent_home_.end()) {
      auto remote = remotes_.find(it->second);
      // To a container that went offline, go through the main container, which knows best.
      if (remote != remotes_.end() && remote->second.online) destination = it->second;
    }
  }
  if (announce) publish_status();  // Receivers check the sender against the announcement.
  std::string why;
  if (!publish_frame(destination, message, name, &why))
    return {false, why.empty() ? "the MQTT client did not accept the message" : why};
  return {true, {}};
}

bool MqttContainer::publish_frame(const std::string& container, const acl::AclMessage& message,
                                  const std::string& receiver, std::string* why) {
  if (!client_) {
    if (why) *why = "container " + options_.container + " is not connected to the broker";
    return false;
  }
  std::string frame = encode_frame(message, {receiver});
  if (options_.batch_bytes == 0) {
    sent_frames_.fetch_add(1);
    return try_publish(container, std::move(frame), nullptr);
  }
  Outbox* box;
  {
    std::lock_guard lock(out_mutex_);
    auto& slot = outboxes_[container];
    if (!slot) slot = std::make_unique<Outbox>(*this, container);
    box = slot.get();
    if (box->in_flight) {  // Queue behind the publish awaiting its PUBACK.
      if (box->queued_bytes + frame.size() > options_.max_queued_bytes) {
        if (!box->refusing)
          spdlog::warn(
              "mqtt: {} bytes already wait for container {} (broker away?); refusing messages for "
              "it",
              box->queued_bytes, container);
        box->refusing = true;
        refused_.fetch_add(1);
        if (why)
          *why = std::to_string(box->queued_bytes) + " bytes already wait for container " +
                 container + " (the broker has not acknowledged them)";
        return false;
      }
      box->queued_bytes += frame.size();
      if (box->queued.empty() ||
          box->queued.back().payload.size() + frame.size() > options_.batch_bytes) {
        box->queued.push_back({std::move(frame), 1});
      } else {
        box->queued.back().payload += frame;
        ++box->queued.back().frames;
      }
      return true;
    }
    box->in_flight = true;
  }
  sent_frames_.fetch_add(1);
  if (try_publish(container, std::move(frame), box)) return true;
  send_next(*box);
  if (why) *why = "the MQTT client did not accept the message";
  return false;
}

bool MqttContainer::try_publish(const std::string& container, std::string payload, Outbox* box) {
  // Destroying the client calls back its outstanding tokens on this thread, which come here to
  // send what queued behind them; unique_ptr::reset has already cleared the pointer by then.
  if (!client_) return false;
  try {
    auto msg = ::mqtt::make_message(inbox_topic(platform_name_, container, options_.container),
                                    std::move(payload), kQos, false);
    if (box)
      client_->publish(msg, nullptr, *box);
    else
      client_->publish(msg);
    sent_payloads_.fetch_add(1);
    return true;
  } catch (const std::exception& e) {
    spdlog::warn("mqtt: publishing to container {}: {}", container, e.what());
    return false;
  }
}

void MqttContainer::send_next(Outbox& box) {
  for (;;) {
    std::string payload;
    {
      std::lock_guard lock(out_mutex_);
      if (box.queued.empty()) {
        box.in_flight = false;
        out_cv_.notify_all();
        return;
      }
      payload = std::move(box.queued.front().payload);
      box.queued_bytes -= payload.size();
      box.refusing = false;
      sent_frames_.fetch_add(box.queued.front().frames);
      box.queued.pop_front();
    }
    if (try_publish(box.container, std::move(payload), &box)) return;
  }
}

void MqttContainer::drain_outboxes(std::chrono::milliseconds timeout) {
  std::unique_lock lock(out_mutex_);
  bool drained = out_cv_.wait_for(lock, timeout, [&] {
    for (const auto& [name, box] : outboxes_)
      if (box->in_flight) return false;
    return true;
  });
  if (!drained)
    spdlog::warn("mqtt: frames still unacknowledged when container {} left", options_.container);
}

}  // namespace coral::transport::mqtt
