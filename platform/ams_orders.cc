#include "platform/ams_orders.h"

#include "acl/sl_expression.h"
#include "core/error.h"
#include "platform/agent_management.h"
#include "platform/platform.h"

namespace coral::platform {

const char* to_string(AmsOrder order) {
  switch (order) {
    case AmsOrder::kKill:
      return "kill-agent";
    case AmsOrder::kSuspend:
      return "suspend";
    case AmsOrder::kResume:
      return "resume";
  }
  return "?";
}

acl::AclMessage ams_order_request(const Platform& platform, AmsOrder order,
                                  const std::string& agent) {
  using acl::SlExpression;
  const acl::AgentId ams = platform.ams_aid();
  const SlExpression target = acl::agent_id_to_sl(acl::AgentId(agent));
  SlExpression act;
  if (order == AmsOrder::kKill) {
    act = SlExpression::list({SlExpression::word("kill-agent")});
    act.add_slot("agent", target);
  } else {
    SlExpression description = SlExpression::list({SlExpression::word("ams-agent-description")});
    description.add_slot("name", target);
    description.add_slot("state",
                         SlExpression::word(order == AmsOrder::kSuspend ? "suspended" : "active"));
    act = SlExpression::list({SlExpression::word("modify"), description});
  }
  acl::AclMessage request = management_request(ams, act);
  request.sender = ams;
  return request;
}

ParsedAmsOrder parse_ams_order(const Platform& platform, const acl::AclMessage& request) {
  const ManagementAction parsed = parse_management_action(request);
  const acl::SlExpression& act = parsed.act();
  const bool modify = parsed.verb == "modify" && act.items.size() > 1;
  if (parsed.verb != "kill-agent" && !modify)
    throw core::Error("an AMS order must be kill-agent or modify, not " + parsed.verb);
  const acl::SlExpression* target = modify ? act.items[1].slot("name") : act.slot("agent");
  if (!target) throw core::Error("the AMS order " + parsed.verb + " names no agent");
  ParsedAmsOrder order;
  order.agent =
      target->is_atom() ? platform.full_name(target->text) : acl::agent_id_from_sl(*target).name;
  if (!modify) return order;
  const acl::SlExpression* state = act.items[1].slot("state");
  const std::string value = state ? state->text : "";
  if (value == "suspended") {
    order.order = AmsOrder::kSuspend;
  } else if (value == "active") {
    order.order = AmsOrder::kResume;
  } else {
    throw core::Error("the AMS order modify asks for the state \"" + value + "\"",
                      "only suspended and active can be ordered");
  }
  return order;
}

std::string carry_out_ams_order(Platform& platform, const acl::AclMessage& request) {
  return carry_out_ams_order(platform, parse_ams_order(platform, request));
}

std::string carry_out_ams_order(Platform& platform, const ParsedAmsOrder& order) {
  auto agent = platform.find_agent(order.agent);
  if (!agent)
    throw core::Error("the AMS ordered " + std::string(to_string(order.order)) + " for " +
                      order.agent + ", which is not hosted here");
  switch (order.order) {
    case AmsOrder::kKill:
      agent->kill();
      break;
    case AmsOrder::kSuspend:
      agent->suspend();
      break;
    case AmsOrder::kResume:
      agent->resume();
      break;
  }
  return "the AMS ordered " + std::string(to_string(order.order)) + " for " + order.agent;
}

}  // namespace coral::platform
