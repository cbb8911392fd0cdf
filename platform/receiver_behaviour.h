#pragma once
/// \file
/// Receive with a timeout, without blocking a thread: a one-shot behaviour that waits for the
/// first message matching a template until a deadline, then calls its handler with the message
/// or with nullopt on time-out (as JADE's MsgReceiver).

#include <functional>
#include <optional>

#include "acl/acl_message.h"
#include "acl/message_template.h"
#include "platform/behaviour.h"

namespace coral::platform {

/// Waits for one matching message or the deadline.
class ReceiverBehaviour : public Behaviour {
 public:
  /// Called once: with the message, or nullopt when `timeout` passed first.
  using Handler = std::function<void(std::optional<acl::AclMessage>)>;
  ReceiverBehaviour(acl::MessageTemplate tpl, Clock::duration timeout, Handler handler)
      : template_(std::move(tpl)), timeout_(timeout), handler_(std::move(handler)) {}

  void on_start() override { deadline_ = now() + timeout_; }
  void action() override;
  bool done() override { return finished_; }
  void reset() override {
    Behaviour::reset();
    finished_ = false;
  }

 private:
  acl::MessageTemplate template_;
  Clock::duration timeout_;
  Handler handler_;
  Clock::time_point deadline_;
  bool finished_ = false;
};

}  // namespace coral::platform
