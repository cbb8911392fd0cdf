#include "transport/mqtt/remote_agent_proxy.h"

#include <spdlog/spdlog.h>

#include "platform/behaviour.h"
#include "platform/platform.h"
#include "transport/mqtt/mqtt_container.h"

namespace coral::transport::mqtt {
namespace {

class ForwardBehaviour : public platform::CyclicBehaviour {
 public:
  ForwardBehaviour(RemoteAgentProxy& proxy, std::weak_ptr<MqttContainer> link,
                   std::string container)
      : proxy_(proxy), link_(std::move(link)), container_(std::move(container)) {}
  void action() override {
    auto message = proxy_.receive();
    if (!message) {
      block();
      return;
    }
    auto link = link_.lock();
    std::string why = "the MQTT link of this container is gone";
    if (link && link->publish_frame(container_, *message, proxy_.aid().name, &why)) return;
    spdlog::warn("mqtt: could not forward {} to {} in container {}: {}",
                 acl::to_string(message->performative), proxy_.aid().name, container_, why);
    // The sender learns it, as from the MTS for any receiver it cannot reach.
    proxy_.platform().send_failure(*message, proxy_.aid(),
                                   "cannot forward to container " + container_ + ": " + why);
  }

 private:
  RemoteAgentProxy& proxy_;
  std::weak_ptr<MqttContainer> link_;
  std::string container_;
};

}  // namespace

void RemoteAgentProxy::forward(platform::AmsOrder order) {
  auto link = link_.lock();
  if (!link || !link->publish_order(container_, order, aid().name))
    spdlog::warn("mqtt: could not pass the order {} for {} to container {}",
                 platform::to_string(order), aid().name, container_);
}

void RemoteAgentProxy::kill() { forward(platform::AmsOrder::kKill); }

void RemoteAgentProxy::suspend() {
  do_suspend();  // Messages wait here meanwhile, as they would in a suspended agent's queue.
  forward(platform::AmsOrder::kSuspend);
}

void RemoteAgentProxy::resume() {
  do_activate();
  forward(platform::AmsOrder::kResume);
}

void RemoteAgentProxy::setup() {
  add_behaviour(std::make_unique<ForwardBehaviour>(*this, link_, container_));
}

}  // namespace coral::transport::mqtt
