#include "acl/acl_json.h"

#include "acl/lexer.h"

namespace coral::acl {
namespace {

// JSON strings must be UTF-8: text that is not (binary byte-length strings) is shown byte by
// byte as Latin-1.
std::string json_text(const std::string& value) {
  if (is_valid_utf8(value)) return value;
  std::string out;
  for (unsigned char c : value) {
    if (c < 0x80) {
      out.push_back(static_cast<char>(c));
    } else {
      out.push_back(static_cast<char>(0xC0 | (c >> 6)));
      out.push_back(static_cast<char>(0x80 | (c & 0x3F)));
    }
  }
  return out;
}

}  // namespace

nlohmann::json to_json(const AgentId& aid) {
  nlohmann::json j = {{"name", json_text(aid.name)}};
  for (const auto& a : aid.addresses) j["addresses"].push_back(json_text(a));
  if (!aid.resolvers.empty()) {
    j["resolvers"] = nlohmann::json::array();
    for (const auto& r : aid.resolvers) j["resolvers"].push_back(to_json(r));
  }
  for (const auto& [name, value] : aid.user_defined)
    j["user_defined"][json_text(name)] = json_text(value);
  return j;
}

nlohmann::json to_json(const AclMessage& m) {
  nlohmann::json j = {{"performative", std::string(to_string(m.performative))}};
  if (m.sender) j["sender"] = to_json(*m.sender);
  auto aids = [](const std::vector<AgentId>& list) {
    nlohmann::json a = nlohmann::json::array();
    for (const auto& aid : list) a.push_back(to_json(aid));
    return a;
  };
  if (!m.receivers.empty()) j["receivers"] = aids(m.receivers);
  if (!m.reply_to.empty()) j["reply_to"] = aids(m.reply_to);
  auto text = [&](const char* key, const std::string& value) {
    if (!value.empty()) j[key] = json_text(value);
  };
  text("content", m.content);
  text("language", m.language);
  text("encoding", m.encoding);
  text("ontology", m.ontology);
  text("protocol", m.protocol);
  text("conversation_id", m.conversation_id);
  text("reply_with", m.reply_with);
  text("in_reply_to", m.in_reply_to);
  if (m.reply_by) j["reply_by"] = m.reply_by->to_string();
  for (const auto& [name, value] : m.user_defined)
    j["user_defined"][json_text(name)] = json_text(value);
  return j;
}

}  // namespace coral::acl
