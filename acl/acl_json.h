#pragma once
/// \file
/// JSON view of ACL messages (for `coral acl parse --json`, the sniffer, logs).

#include <nlohmann/json.hpp>

#include "acl/acl_message.h"

namespace coral::acl {

/// `{"name": …, "addresses": […], "resolvers": […], "user_defined": {…}}` (empty parts left out).
nlohmann::json to_json(const AgentId& aid);
/// `{"performative": "inform", "sender": …, "receivers": […], "content": …, …}`; parameters that
/// are not set are left out; reply_by is the SC00070 text.
nlohmann::json to_json(const AclMessage& message);

}  // namespace coral::acl
