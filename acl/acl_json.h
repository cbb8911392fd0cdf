#pragma once
/// \file
/// JSON view of ACL messages (for `coral acl parse --json`, the sniffer, logs, Python's
/// coral.acl), and back.

#include <nlohmann/json.hpp>

#include "acl/acl_message.h"

namespace coral::acl {

/// `{"name": …, "addresses": […], "resolvers": […], "user_defined": {…}}` (empty parts left out).
nlohmann::json to_json(const AgentId& aid);
/// `{"performative": "inform", "sender": …, "receivers": […], "content": …, …}`; parameters that
/// are not set are left out; reply_by is the SC00070 text.
nlohmann::json to_json(const AclMessage& message);

/// The AID of its JSON view (`to_json`'s keys; only "name" is required). Throws core::Error
/// naming `context` and the key that is missing, not of its type or unknown.
AgentId agent_id_from_json(const nlohmann::json& json, const std::string& context);
/// The message of its JSON view (`to_json`'s keys; only "performative" is required, any case),
/// so that message_from_json(to_json(m)) == m for a message whose texts are UTF-8. Throws
/// core::Error naming `context` and the key (an unknown performative, a reply_by that is not
/// an SC00070 date, an unknown key).
AclMessage message_from_json(const nlohmann::json& json, const std::string& context);

}  // namespace coral::acl
