#include "platform/df_client.h"

#include "core/error.h"
#include "platform/agent_management.h"

namespace coral::platform {

using acl::SlExpression;

acl::AclMessage df_register_request(const acl::AgentId& df, const DfAgentDescription& description) {
  return management_request(
      df, SlExpression::list({SlExpression::word("register"), to_sl(description)}));
}

acl::AclMessage df_modify_request(const acl::AgentId& df, const DfAgentDescription& description) {
  return management_request(df,
                            SlExpression::list({SlExpression::word("modify"), to_sl(description)}));
}

acl::AclMessage df_deregister_request(const acl::AgentId& df, const acl::AgentId& name) {
  DfAgentDescription description;
  description.name = name;
  return management_request(
      df, SlExpression::list({SlExpression::word("deregister"), to_sl(description)}));
}

acl::AclMessage df_search_request(const acl::AgentId& df, const DfAgentDescription& tpl,
                                  const SearchConstraints& constraints) {
  return management_request(
      df, SlExpression::list({SlExpression::word("search"), to_sl(tpl), to_sl(constraints)}));
}

acl::AclMessage df_search_request(const acl::AgentId& df, const std::string& service_type,
                                  int max_depth) {
  DfAgentDescription tpl;
  ServiceDescription service;
  service.type = service_type;
  tpl.services.push_back(service);
  // Every one: without max-results a FIPA DF (JADE's) answers at most one (SC00023 §6.1.4).
  SearchConstraints every;
  every.max_results = -1;
  if (max_depth > 0) every.max_depth = max_depth;
  return df_search_request(df, tpl, every);
}

std::vector<DfAgentDescription> df_search_result(const acl::AclMessage& inform) {
  const auto content = acl::parse_sl_sequence(inform.content);
  const SlExpression* result = nullptr;
  if (content.size() == 1 && content[0].head() == "result") result = &content[0];
  if (content.size() == 1 && content[0].is_list() && content[0].items.size() == 1 &&
      content[0].items[0].head() == "result")
    result = &content[0].items[0];
  if (!result || result->items.size() != 3)
    throw core::Error("DF answer is not ((result <action> <value>)): " +
                      inform.content.substr(0, 80));
  const SlExpression& value = result->items[2];
  if (!value.is_list())
    throw core::Error("DF answer's result is not a sequence: " + value.to_string().substr(0, 80));
  std::vector<DfAgentDescription> found;
  for (size_t i = 1; i < value.items.size(); ++i)
    found.push_back(df_description_from_sl(value.items[i]));
  return found;
}

}  // namespace coral::platform
