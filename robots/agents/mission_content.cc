#include "robots/agents/mission_content.h"

#include <algorithm>

#include <spdlog/spdlog.h>

#include "core/error.h"
#include "platform/agent_management.h"
#include "platform/df_client.h"
#include "platform/protocols/request_initiator.h"
#include "platform/protocols/request_responder.h"

namespace coral::robots::agents {

using acl::SlExpression;

std::string navigate_content(const acl::AgentId& actor, const std::string& task) {
  return platform::action_content(
      actor, SlExpression::list({SlExpression::word("navigate"), SlExpression::word(":task"),
                                 SlExpression::word(task)}));
}

NavigateAction parse_navigate(const acl::AclMessage& request) {
  platform::ManagementAction parsed;
  try {
    parsed = platform::parse_management_action(request);
  } catch (const std::exception& e) {
    throw platform::NotUnderstood(std::string("not a navigate action: ") + e.what());
  }
  if (parsed.verb != "navigate")
    throw platform::NotUnderstood("unsupported action \"" + parsed.verb + "\" (expected navigate)");
  const SlExpression* task = parsed.act().slot("task");
  if (!task || !task->is_atom()) throw platform::NotUnderstood("navigate without :task");
  if (task->text != kLandmarksTask && task->text != kStationsTask) {
    throw platform::NotUnderstood("unknown task \"" + task->text +
                                  "\" (expected landmarks or stations)");
  }
  return {parsed.action, task->text};
}

std::optional<std::vector<acl::AgentId>> sorted_search_result(const std::string& reader,
                                                              const acl::AclMessage& inform) {
  std::vector<acl::AgentId> found;
  try {
    for (const auto& description : platform::df_search_result(inform))
      found.push_back(description.name);
  } catch (const std::exception& e) {
    spdlog::error("{}: unreadable DF search result: {}", reader, e.what());
    return std::nullopt;
  }
  std::sort(found.begin(), found.end(),
            [](const auto& a, const auto& b) { return a.name < b.name; });
  return found;
}

}  // namespace coral::robots::agents
