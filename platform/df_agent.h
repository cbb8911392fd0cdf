#pragma once
/// \file
/// The DF agent ("df"): the yellow pages over ACL, in FIPA-Agent-Management / fipa-sl. It
/// answers `request`s to register, deregister, modify (a df-agent-description) and search
/// (template + search-constraints) with `inform` (done or result, as JADE does), errors with
/// failure/refuse, and unreadable contents with not-understood. A `subscribe` whose content
/// holds a search action is agreed, answered at once with the current matches, then told by
/// `inform` of every new or modified matching registration until a `cancel` in the same
/// conversation ends it.

#include <map>
#include <string>

#include "platform/agent.h"

namespace coral::platform {

/// The platform's DF. Created by the Platform in its main container.
class DfAgent : public Agent {
 protected:
  void setup() override;
  void take_down() override;

 private:
  void handle_request(const acl::AclMessage& request);
  void handle_subscribe(const acl::AclMessage& subscribe);
  void handle_cancel(const acl::AclMessage& cancel);
  // Subscriptions by "<subscriber name> <conversation-id>".
  std::map<std::string, std::uint64_t> subscriptions_;
};

}  // namespace coral::platform
