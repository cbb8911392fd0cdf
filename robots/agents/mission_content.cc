#include "robots/agents/mission_content.h"

#include <algorithm>

#include <spdlog/spdlog.h>

#include "core/error.h"
#include "platform/agent_management.h"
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

namespace {

acl::AclMessage df_request(const acl::AgentId& df, const SlExpression& act) {
  acl::AclMessage m(acl::Performative::kRequest);
  m.receivers = {df};
  m.protocol = platform::kFipaRequest;
  m.language = platform::kSlLanguage;
  m.ontology = platform::kAgentManagementOntology;
  m.content = platform::action_content(df, act);
  return m;
}

}  // namespace

acl::AclMessage df_register_request(const acl::AgentId& df,
                                    const platform::DfAgentDescription& description) {
  return df_request(
      df, SlExpression::list({SlExpression::word("register"), platform::to_sl(description)}));
}

acl::AclMessage df_search_request(const acl::AgentId& df, const std::string& service_type) {
  platform::DfAgentDescription tpl;
  platform::ServiceDescription service;
  service.type = service_type;
  tpl.services.push_back(service);
  return df_request(df, SlExpression::list({SlExpression::word("search"), platform::to_sl(tpl),
                                            platform::to_sl(platform::SearchConstraints{})}));
}

std::vector<acl::AgentId> df_search_result(const acl::AclMessage& inform) {
  const auto content = acl::parse_sl_sequence(inform.content);
  const SlExpression* result = nullptr;
  if (content.size() == 1 && content[0].head() == "result") result = &content[0];
  if (content.size() == 1 && content[0].is_list() && content[0].items.size() == 1 &&
      content[0].items[0].head() == "result")
    result = &content[0].items[0];
  if (!result || result->items.size() != 3)
    throw core::Error("DF answer is not ((result <action> <value>)): " +
                      inform.content.substr(0, 80));
  std::vector<acl::AgentId> found;
  const SlExpression& value = result->items[2];
  for (size_t i = 1; i < value.items.size(); ++i)
    found.push_back(platform::df_description_from_sl(value.items[i]).name);
  return found;
}

std::optional<std::vector<acl::AgentId>> sorted_search_result(const std::string& reader,
                                                              const acl::AclMessage& inform) {
  std::vector<acl::AgentId> found;
  try {
    found = df_search_result(inform);
  } catch (const std::exception& e) {
    spdlog::error("{}: unreadable DF search result: {}", reader, e.what());
    return std::nullopt;
  }
  std::sort(found.begin(), found.end(),
            [](const auto& a, const auto& b) { return a.name < b.name; });
  return found;
}

}  // namespace coral::robots::agents
