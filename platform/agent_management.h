#pragma once
/// \file
/// The FIPA-Agent-Management ontology (SC00023) in fipa-sl: conversion between the typed
/// descriptions and SL terms, and the shapes of request contents and their answers
/// (`((action <actor> (<verb> …)))`, `((done <action>))`, `((result <action> <value>))`,
/// `((<action>) (<error> …))`).

#include <string>
#include <vector>

#include "acl/acl_message.h"
#include "acl/sl_expression.h"
#include "platform/df_directory.h"

namespace coral::platform {

struct AmsAgentDescription;
struct PlatformDescription;

/// Ontology name.
inline constexpr const char* kAgentManagementOntology = "FIPA-Agent-Management";
/// Content language.
inline constexpr const char* kSlLanguage = "fipa-sl";

/// A word when `text` is one, else a string.
acl::SlExpression sl_text(const std::string& text);
/// A `(set …)` of words/strings.
acl::SlExpression sl_set(const std::vector<std::string>& items);

/// `(df-agent-description :name … :services (set …) …)`.
acl::SlExpression to_sl(const DfAgentDescription& description);
/// `(sequence (df-agent-description …) …)`: the value of a DF search's result.
acl::SlExpression to_sl(const std::vector<DfAgentDescription>& descriptions);
/// Reads a df-agent-description term; throws core::Error naming the faulty slot.
DfAgentDescription df_description_from_sl(const acl::SlExpression& term);
/// `(search-constraints :max-depth … :max-results …)`.
acl::SlExpression to_sl(const SearchConstraints& constraints);
/// Reads a search-constraints term; throws core::Error.
SearchConstraints search_constraints_from_sl(const acl::SlExpression& term);
/// `(ams-agent-description :name … :state active)`.
acl::SlExpression to_sl(const AmsAgentDescription& description);
/// `(platform-description :name … :ap-services (set …))`.
acl::SlExpression to_sl(const PlatformDescription& description);

/// A request for agent management, taken apart.
struct ManagementAction {
  /// The whole `(action <actor> (<verb> …))` term.
  acl::SlExpression action;
  /// The lower-case verb, e.g. "register".
  std::string verb;
  /// The `(<verb> …)` term.
  const acl::SlExpression& act() const { return action.items.at(2); }
};

/// Reads the content `((action <actor> (<verb> …)))` of `message`; throws core::Error (the
/// caller answers not-understood) when it is not of that shape or not valid SL.
ManagementAction parse_management_action(const acl::AclMessage& message);
/// `((action <actor> (<verb> …)))`, the content of a management request.
std::string action_content(const acl::AgentId& actor, const acl::SlExpression& act);
/// A request to the management agent `actor` (a DF, an AMS) to carry out `act`: fipa-request in
/// fipa-sl with the agent-management ontology (JADE's DF and AMS ignore any other).
acl::AclMessage management_request(const acl::AgentId& actor, const acl::SlExpression& act);
/// `((done <action>))`.
std::string done_content(const acl::SlExpression& action);
/// `((result <action> <value>))`.
std::string result_content(const acl::SlExpression& action, const acl::SlExpression& value);
/// `(<action> (<proposition> "<detail>"))`, the content of refuse and failure.
std::string error_content(const acl::SlExpression& action, const std::string& proposition,
                          const std::string& detail = "");

}  // namespace coral::platform
