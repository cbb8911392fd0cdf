#pragma once
/// \file
/// The AMS's life-cycle orders for an agent that another container hosts (FIPA SC00023 §6:
/// `kill-agent`, and `modify` of an ams-agent-description with `:state suspended | active`). The
/// main container's AMS sends the order, as a fipa-request from the AMS to the AMS, to the
/// container that hosts the agent — through whatever transport links the two — and that container
/// carries it out on its own agent. Encoding, decoding and carrying out live here; a transport
/// only carries the message.

#include <string>

#include "acl/acl_message.h"

namespace coral::platform {

class Platform;

/// What the AMS orders.
enum class AmsOrder { kKill, kSuspend, kResume };

/// "kill-agent", "suspend", "resume".
const char* to_string(AmsOrder order);

/// The order `order` for `agent` (a full name) as the request of this platform's AMS to the AMS.
acl::AclMessage ams_order_request(const Platform& platform, AmsOrder order,
                                  const std::string& agent);

/// An order taken apart.
struct ParsedAmsOrder {
  AmsOrder order = AmsOrder::kKill;
  std::string agent;  ///< full name
};

/// Reads an order request; throws core::Error naming what is wrong with it.
ParsedAmsOrder parse_ams_order(const Platform& platform, const acl::AclMessage& request);

/// Carries out an order on `platform`'s own agent and says what it did; throws core::Error for
/// an agent the platform does not host.
std::string carry_out_ams_order(Platform& platform, const ParsedAmsOrder& order);
/// The same for an order request (also throws for a request that is not an order).
std::string carry_out_ams_order(Platform& platform, const acl::AclMessage& request);

}  // namespace coral::platform
