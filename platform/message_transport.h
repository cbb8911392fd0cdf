#pragma once
/// \file
/// The plug-in point for message transports that leave the process (MQTT v5, FIPA HTTP MTP).
/// The platform's message transport service (MTS) delivers to local agents itself and hands
/// every other receiver to the first transport that can reach it; agents never see which.

#include <string>

#include "acl/acl_message.h"

namespace coral::platform {

/// Outcome of handing a message to a transport.
struct DeliveryResult {
  /// True when the transport accepted the message.
  bool delivered = false;
  /// Why it was not delivered (goes into the AMS failure sent back to the sender).
  std::string error;
};

/// A way to reach agents outside this process.
class MessageTransport {
 public:
  virtual ~MessageTransport() = default;
  /// Short name for logs, e.g. "http" or "mqtt".
  virtual std::string name() const = 0;
  /// True when this transport can reach `receiver` (by its addresses or platform name).
  virtual bool can_reach(const acl::AgentId& receiver) const = 0;
  /// Sends `message` to `receiver` (one of its receivers); must not block for long.
  virtual DeliveryResult send(const acl::AclMessage& message, const acl::AgentId& receiver) = 0;
};

}  // namespace coral::platform
