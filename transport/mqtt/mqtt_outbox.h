#pragma once
// MqttContainer's outbox for one destination container (private to transport/mqtt): the
// publish awaiting its PUBACK, and the batches queued behind it.

#include <deque>
#include <string>

#include <mqtt/async_client.h>
#include <spdlog/spdlog.h>

#include "transport/mqtt/mqtt_container.h"

namespace coral::transport::mqtt {

struct MqttContainer::Outbox : ::mqtt::iaction_listener {
  Outbox(MqttContainer& o, std::string c) : owner(o), container(std::move(c)) {}
  void on_success(const ::mqtt::token&) override { owner.send_next(*this); }
  void on_failure(const ::mqtt::token& token) override {
    spdlog::warn("mqtt: the broker did not acknowledge frames for container {}: {}", container,
                 ::mqtt::exception::reason_code_str(token.get_reason_code()));
    owner.send_next(*this);
  }
  MqttContainer& owner;
  const std::string container;
  // Guarded by owner.out_mutex_: a publish awaits its PUBACK; payloads queued behind it.
  bool in_flight = false;
  struct Batch {
    std::string payload;
    std::uint64_t frames = 0;
  };
  std::deque<Batch> queued;
  std::size_t queued_bytes = 0;
  bool refusing = false;  // over max_queued_bytes (logged once per episode)
};

}  // namespace coral::transport::mqtt
