#include "acl/acl_json.h"

#include <array>
#include <set>

#include "acl/lexer.h"
#include "core/error.h"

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

// Throws unless `json` is an object whose keys are all in `known`.
void require_keys(const nlohmann::json& json, const std::set<std::string>& known,
                  const std::string& context) {
  core::require(json.is_object(), context + " must be an object (a dict)");
  for (const auto& [key, value] : json.items()) {
    if (known.count(key)) continue;
    std::string names;
    for (const auto& name : known) names += (names.empty() ? "" : ", ") + name;
    throw core::Error(context + " has an unknown key \"" + key + "\"", "the keys are " + names);
  }
}

std::string text_of(const nlohmann::json& json, const std::string& key,
                    const std::string& context) {
  const auto& value = json.at(key);
  core::require(value.is_string(), context + "." + key + " must be a string");
  return value.get<std::string>();
}

std::vector<std::string> texts_of(const nlohmann::json& json, const std::string& key,
                                  const std::string& context) {
  std::vector<std::string> out;
  if (!json.contains(key)) return out;
  core::require(json[key].is_array(), context + "." + key + " must be a list of strings");
  for (const auto& value : json[key]) {
    core::require(value.is_string(), context + "." + key + " must be a list of strings");
    out.push_back(value.get<std::string>());
  }
  return out;
}

std::vector<std::pair<std::string, std::string>> user_defined_of(const nlohmann::json& json,
                                                                 const std::string& context) {
  std::vector<std::pair<std::string, std::string>> out;
  if (!json.contains("user_defined")) return out;
  const auto& slots = json["user_defined"];
  core::require(slots.is_object(), context + ".user_defined must be an object of strings");
  for (const auto& [name, value] : slots.items()) {
    core::require(value.is_string(), context + ".user_defined." + name + " must be a string");
    out.emplace_back(name, value.get<std::string>());
  }
  return out;
}

std::vector<AgentId> aids_of(const nlohmann::json& json, const std::string& key,
                             const std::string& context) {
  std::vector<AgentId> out;
  if (!json.contains(key)) return out;
  core::require(json[key].is_array(), context + "." + key + " must be a list of AIDs");
  for (std::size_t k = 0; k < json[key].size(); ++k) {
    out.push_back(
        agent_id_from_json(json[key][k], context + "." + key + "[" + std::to_string(k) + "]"));
  }
  return out;
}

}  // namespace

AgentId agent_id_from_json(const nlohmann::json& json, const std::string& context) {
  require_keys(json, {"name", "addresses", "resolvers", "user_defined"}, context);
  core::require(json.contains("name"), context + " has no \"name\"");
  AgentId aid(text_of(json, "name", context), texts_of(json, "addresses", context));
  aid.resolvers = aids_of(json, "resolvers", context);
  aid.user_defined = user_defined_of(json, context);
  return aid;
}

AclMessage message_from_json(const nlohmann::json& json, const std::string& context) {
  static constexpr std::array<std::pair<const char*, std::string AclMessage::*>, 8> kTexts = {{
      {"content", &AclMessage::content},
      {"language", &AclMessage::language},
      {"encoding", &AclMessage::encoding},
      {"ontology", &AclMessage::ontology},
      {"protocol", &AclMessage::protocol},
      {"conversation_id", &AclMessage::conversation_id},
      {"reply_with", &AclMessage::reply_with},
      {"in_reply_to", &AclMessage::in_reply_to},
  }};
  std::set<std::string> known = {"performative", "sender",   "receivers",
                                 "reply_to",     "reply_by", "user_defined"};
  for (const auto& [key, field] : kTexts) known.insert(key);
  require_keys(json, known, context);
  core::require(json.contains("performative"), context + " has no \"performative\"");
  const std::string name = text_of(json, "performative", context);
  const auto performative = performative_from_string(name);
  core::require(performative.has_value(),
                context + ".performative \"" + name + "\" is not a FIPA communicative act",
                "e.g. inform, request, agree, not-understood");
  AclMessage m;
  m.performative = *performative;
  if (json.contains("sender")) m.sender = agent_id_from_json(json["sender"], context + ".sender");
  m.receivers = aids_of(json, "receivers", context);
  m.reply_to = aids_of(json, "reply_to", context);
  for (const auto& [key, field] : kTexts) {
    if (json.contains(key)) m.*field = text_of(json, key, context);
  }
  if (json.contains("reply_by")) {
    const std::string text = text_of(json, "reply_by", context);
    m.reply_by = DateTime::parse(text);
    core::require(m.reply_by.has_value(),
                  context + ".reply_by \"" + text + "\" is not an SC00070 date",
                  "e.g. 20240131T235959000Z");
  }
  m.user_defined = user_defined_of(json, context);
  return m;
}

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
