#pragma once
/// \file
/// Stand-in, in the main container's process, for an agent hosted by a container on another
/// host: the AMS lists it (in a container named after the remote one) and every message routed
/// to it is forwarded over MQTT to the container that hosts the agent, as are the AMS's
/// life-cycle orders: a kill deletes the real agent (the proxy goes when the container's status
/// no longer lists it); suspend and resume act on both.

#include <memory>
#include <string>

#include "platform/agent.h"
#include "platform/ams_orders.h"

namespace coral::transport::mqtt {

class MqttContainer;

/// Forwards everything it receives to its remote agent.
class RemoteAgentProxy : public platform::Agent {
 public:
  /// `link` publishes; `container` hosts the real agent.
  RemoteAgentProxy(std::weak_ptr<MqttContainer> link, std::string container)
      : link_(std::move(link)), container_(std::move(container)) {}

  void kill() override;
  void suspend() override;
  void resume() override;

 protected:
  void setup() override;

 private:
  void forward(platform::AmsOrder order);

  std::weak_ptr<MqttContainer> link_;
  std::string container_;
};

}  // namespace coral::transport::mqtt
