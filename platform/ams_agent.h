#pragma once
/// \file
/// The AMS agent ("ams"): white pages and life cycle over ACL, in FIPA-Agent-Management /
/// fipa-sl. It answers `request`s whose action is search (ams-agent-description template and
/// search-constraints), get-description, modify (`:state suspended` / `active`), deregister,
/// and JADE's create-agent (`:agent-name :class-name`, a type registered with
/// Platform::register_agent_type) and kill-agent (`:agent <AID>`). Results come as `inform`
/// directly (agree is optional in fipa-request); errors as refuse/failure with the SC00023
/// propositions; unreadable contents as not-understood.

#include "platform/agent.h"

namespace coral::platform {

/// The platform's AMS. Created by the Platform in its main container.
class AmsAgent : public Agent {
 protected:
  void setup() override;

 private:
  void handle(const acl::AclMessage& request);
};

/// Sends `performative` in reply to `request` from `agent`, in FIPA-Agent-Management / fipa-sl.
void reply_management(Agent& agent, const acl::AclMessage& request, acl::Performative performative,
                      std::string content);

}  // namespace coral::platform
