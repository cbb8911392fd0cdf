#include "platform/receiver_behaviour.h"

#include "platform/agent.h"

namespace coral::platform {

void ReceiverBehaviour::action() {
  if (auto message = agent().receive(template_)) {
    finished_ = true;
    handler_(std::move(message));
    return;
  }
  if (now() >= deadline_) {
    finished_ = true;
    handler_(std::nullopt);
    return;
  }
  block_until(deadline_);
}

}  // namespace coral::platform
