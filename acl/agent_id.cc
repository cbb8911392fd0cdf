#include "acl/agent_id.h"

namespace coral::acl {

std::string_view AgentId::local_name() const {
  auto at = name.rfind('@');
  return at == std::string::npos ? std::string_view(name) : std::string_view(name).substr(0, at);
}

std::string_view AgentId::platform() const {
  auto at = name.rfind('@');
  return at == std::string::npos ? std::string_view() : std::string_view(name).substr(at + 1);
}

}  // namespace coral::acl
