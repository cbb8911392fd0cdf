#pragma once
/// \file
/// The requests an agent sends to a DF — its own platform's or another's, coral's or JADE's
/// (FIPA SC00023 §6.3: register, modify, deregister, search, in FIPA-Agent-Management), and
/// the reading of a search's answer `((result <action> (sequence <df-agent-description>…)))`.
/// Every request is a fipa-request in fipa-sl with the agent-management ontology: JADE's DF
/// ignores one that names another language or ontology.

#include <string>
#include <vector>

#include "acl/acl_message.h"
#include "acl/sl_expression.h"
#include "platform/df_directory.h"

namespace coral::platform {

/// `(register <description>)`.
acl::AclMessage df_register_request(const acl::AgentId& df, const DfAgentDescription& description);
/// `(modify <description>)`: replaces the registration of description.name.
acl::AclMessage df_modify_request(const acl::AgentId& df, const DfAgentDescription& description);
/// `(deregister (df-agent-description :name <name>))`.
acl::AclMessage df_deregister_request(const acl::AgentId& df, const acl::AgentId& name);
/// `(search <template> <constraints>)`.
acl::AclMessage df_search_request(const acl::AgentId& df, const DfAgentDescription& tpl,
                                  const SearchConstraints& constraints = {});
/// A search for every agent offering a service of `service_type` (max-results -1: the DF's cap);
/// `max_depth` ≥ 1 also searches the DFs federated with `df` (df_federation.h).
acl::AclMessage df_search_request(const acl::AgentId& df, const std::string& service_type,
                                  int max_depth = 0);
/// The descriptions in a search's answer; throws core::Error naming what is wrong when the
/// content is not `((result <action> (sequence …)))` or holds a bad description.
std::vector<DfAgentDescription> df_search_result(const acl::AclMessage& inform);

}  // namespace coral::platform
