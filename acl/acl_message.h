#pragma once
/// \file
/// The FIPA ACL message (SC00061): a performative plus the 13 standard parameters and any
/// user-defined `X-` parameters. Vocabulary as in JADE's ACLMessage.

#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "acl/agent_id.h"
#include "acl/date_time.h"
#include "acl/performative.h"

namespace coral::acl {

/// One ACL message. Expression-valued parameters (reply-with, language, …) are kept as text,
/// as JADE does: a word or string is its value, a nested expression its source text.
struct AclMessage {
  Performative performative = Performative::kNotUnderstood;
  std::optional<AgentId> sender;
  std::vector<AgentId> receivers;
  std::vector<AgentId> reply_to;
  std::string content;
  std::string language;
  std::string encoding;
  std::string ontology;
  std::string protocol;
  std::string conversation_id;
  std::string reply_with;
  std::string in_reply_to;
  std::optional<DateTime> reply_by;
  /// User-defined parameters: name (starting with "X-", without the colon) and value.
  std::vector<std::pair<std::string, std::string>> user_defined;

  AclMessage() = default;
  /// A message with the given act and nothing else.
  explicit AclMessage(Performative act) : performative(act) {}

  /// The value of the user-defined parameter `name` (compared case-insensitively), if any.
  std::optional<std::string_view> user_parameter(std::string_view name) const;
  /// Sets (or replaces) the user-defined parameter `name`, which must start with "X-".
  void set_user_parameter(std::string name, std::string value);

  /// JADE's createReply(): the reply goes to reply-to if set, else to the sender; it keeps
  /// conversation-id, protocol, language, ontology and encoding, and sets in-reply-to to this
  /// message's reply-with. The caller sets the reply's sender.
  AclMessage create_reply(Performative act) const;

  bool operator==(const AclMessage& other) const = default;
};

}  // namespace coral::acl
