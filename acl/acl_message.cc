#include "acl/acl_message.h"

#include "acl/text.h"
#include "core/error.h"

namespace coral::acl {

std::optional<std::string_view> AclMessage::user_parameter(std::string_view name) const {
  for (const auto& [key, value] : user_defined) {
    if (equals_ignore_case(key, name)) return std::string_view(value);
  }
  return std::nullopt;
}

void AclMessage::set_user_parameter(std::string name, std::string value) {
  core::require(name.size() > 2 && (name[0] == 'X' || name[0] == 'x') && name[1] == '-',
                "user-defined ACL parameter \"" + name + "\" does not start with X-");
  for (auto& [key, existing] : user_defined) {
    if (equals_ignore_case(key, name)) {
      existing = std::move(value);
      return;
    }
  }
  user_defined.emplace_back(std::move(name), std::move(value));
}

AclMessage AclMessage::create_reply(Performative act) const {
  AclMessage reply(act);
  if (!reply_to.empty()) {
    reply.receivers = reply_to;
  } else if (sender) {
    reply.receivers.push_back(*sender);
  }
  reply.conversation_id = conversation_id;
  reply.protocol = protocol;
  reply.language = language;
  reply.ontology = ontology;
  reply.encoding = encoding;
  reply.in_reply_to = reply_with;
  return reply;
}

}  // namespace coral::acl
