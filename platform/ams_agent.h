#pragma once
/// \file
/// The AMS agent ("ams"): white pages and life cycle over ACL, in FIPA-Agent-Management /
/// fipa-sl. It answers `request`s whose action is search (ams-agent-description template and
/// search-constraints), get-description, modify (`:state suspended` / `active`), deregister,
/// and JADE's create-agent (`:agent-name :class-name`, a type registered with
/// Platform::register_agent_type) and kill-agent (`:agent <AID>`). Results come as `inform`
/// directly (agree is optional in fipa-request); errors as refuse/failure with the SC00023
/// propositions; unreadable contents as not-understood.
///
/// Dead-agent subscriptions (fipa-subscribe, SC00035; what JADE's AMSSubscriber offers): a
/// `subscribe` whose content is the referential expression `((iota ?x (dead-agent ?x)))` is
/// answered `agree`, and from then on every agent that leaves the platform (deleted, killed, or
/// its container dead: transport/mqtt removes its proxy) is told to the subscriber as an `inform`
/// in the subscription's conversation, `((= (iota ?x (dead-agent ?x)) (agent-identifier :name
/// …)))`, until it sends `cancel` in that conversation (or leaves itself). Another subscription
/// content is refused with `unsupported-value`.

#include "platform/agent.h"

namespace coral::platform {

/// The platform's AMS. Created by the Platform in its main container.
class AmsAgent : public Agent {
 protected:
  void setup() override;
  void take_down() override;

 private:
  void handle(const acl::AclMessage& request);
  void subscribe(const acl::AclMessage& subscription);
  void agent_left(const acl::AgentId& aid);
  // not-understood, echoing the message and naming the error (SC00023).
  void reply_not_understood(const acl::AclMessage& request, const std::string& error);

  std::vector<acl::AclMessage> dead_agent_subscriptions_;
  std::uint64_t exit_observer_ = 0;
};

/// The content of a subscription to dead agents, and the agent an inform of one names (throws
/// core::Error for another content).
std::string dead_agent_subscription_content();
acl::AgentId dead_agent_from_inform(const acl::AclMessage& inform);

/// Sends `performative` in reply to `request` from `agent`, in FIPA-Agent-Management / fipa-sl.
void reply_management(Agent& agent, const acl::AclMessage& request, acl::Performative performative,
                      std::string content);

}  // namespace coral::platform
