#include "platform/permissions.h"

#include <chrono>
#include <sstream>

#include <nlohmann/json.hpp>

#include "acl/date_time.h"
#include "acl/sl_expression.h"
#include "core/error.h"
#include "platform/agent_management.h"

namespace coral::platform {

namespace {

using nlohmann::json;

std::vector<std::string> strings(const json& j, const std::string& field, const std::string& where,
                                 const std::string& origin) {
  if (!j.is_array() || j.empty())
    throw core::Error(origin + ": " + where + "." + field + " is not a list of texts",
                      "give e.g. [\"*\"]");
  std::vector<std::string> out;
  for (const auto& item : j) {
    if (!item.is_string())
      throw core::Error(origin + ": " + where + "." + field + " holds " + item.dump() +
                        ", not a text");
    out.push_back(item.get<std::string>());
  }
  return out;
}

void check_from(const std::string& pattern, const std::string& where, const std::string& origin) {
  if (pattern == "*") return;
  for (const char* kind : {"platform:", "agent:", "subject:"})
    if (pattern.starts_with(kind) && pattern.size() > std::string(kind).size()) return;
  throw core::Error(origin + ": " + where + ".from holds \"" + pattern + "\"",
                    "give *, platform:NAME, agent:NAME@PLATFORM or subject:DN");
}

PermissionRule read_rule(const json& j, std::size_t index, const std::string& origin) {
  const std::string where = "rules[" + std::to_string(index) + "]";
  if (!j.is_object()) throw core::Error(origin + ": " + where + " is not an object");
  PermissionRule rule;
  rule.name = j.value("name", where);
  for (const auto& [key, value] : j.items()) {
    if (key == "name") continue;
    if (key == "from") {
      rule.from = strings(value, key, where, origin);
    } else if (key == "performatives") {
      rule.performatives = strings(value, key, where, origin);
    } else if (key == "to") {
      rule.to = strings(value, key, where, origin);
    } else if (key == "effect") {
      const std::string effect = value.is_string() ? value.get<std::string>() : value.dump();
      if (effect != "allow" && effect != "deny")
        throw core::Error(origin + ": " + where + ".effect is " + effect, "give allow or deny");
      rule.allow = effect == "allow";
    } else {
      throw core::Error(origin + ": " + where + " has an unknown field \"" + key + "\"",
                        "a rule has name, from, performatives, to and effect");
    }
  }
  for (const char* field : {"from", "performatives", "to"}) {
    if (!j.contains(field)) throw core::Error(origin + ": " + where + " has no " + field);
  }
  for (const auto& f : rule.from) check_from(f, where, origin);
  for (const auto& p : rule.performatives) {
    if (p != "*" && !acl::performative_from_string(p))
      throw core::Error(origin + ": " + where + ".performatives holds \"" + p + "\"",
                        "give FIPA performatives (request, cfp, …) or *");
  }
  return rule;
}

bool any_match(const std::vector<std::string>& patterns, std::string_view text) {
  for (const auto& p : patterns)
    if (glob_match(p, text)) return true;
  return false;
}

// `sender` and `platform` are the message's sender and its platform, read once per check.
bool from_matches(const std::vector<std::string>& patterns, std::string_view sender,
                  std::string_view platform, const std::string& subject) {
  for (const auto& p : patterns) {
    if (p == "*") return true;
    if (p.starts_with("platform:") && glob_match(std::string_view(p).substr(9), platform))
      return true;
    if (p.starts_with("agent:") && glob_match(std::string_view(p).substr(6), sender)) return true;
    if (p.starts_with("subject:") && !subject.empty() &&
        glob_match(std::string_view(p).substr(8), subject))
      return true;
  }
  return false;
}

}  // namespace

bool glob_match(std::string_view pattern, std::string_view text) {
  // Iterative wildcard match: '*' is any run (backtracking to the last star).
  std::size_t p = 0, t = 0, star = std::string_view::npos, mark = 0;
  while (t < text.size()) {
    if (p < pattern.size() && pattern[p] == '*') {
      star = p++;
      mark = t;
    } else if (p < pattern.size() && pattern[p] == text[t]) {
      ++p, ++t;
    } else if (star != std::string_view::npos) {
      p = star + 1;
      t = ++mark;
    } else {
      return false;
    }
  }
  while (p < pattern.size() && pattern[p] == '*') ++p;
  return p == pattern.size();
}

Permissions::Permissions(Permissions&& other) noexcept
    : rules_(std::move(other.rules_)),
      default_allow_(other.default_allow_),
      audit_file_(std::move(other.audit_file_)),
      audit_to_(std::move(other.audit_to_)),
      opened_(std::move(other.opened_)),
      audit_(std::move(other.audit_)),
      permitted_(other.permitted_.load()),
      refused_(other.refused_.load()) {}

Permissions Permissions::read_file(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw core::Error("cannot read the permissions file " + path.string());
  std::stringstream text;
  text << in.rdbuf();
  return parse(text.str(), path.string());
}

Permissions Permissions::parse(const std::string& text, const std::string& origin) {
  json j;
  try {
    j = json::parse(text);
  } catch (const json::parse_error& e) {
    throw core::Error(origin + " is not JSON: " + e.what());
  }
  if (!j.is_object()) throw core::Error(origin + ": not a JSON object");
  Permissions p;
  for (const auto& [key, value] : j.items()) {
    if (key == "default") {
      const std::string d = value.is_string() ? value.get<std::string>() : value.dump();
      if (d != "allow" && d != "deny")
        throw core::Error(origin + ": default is " + d, "give allow or deny");
      p.default_allow_ = d == "allow";
    } else if (key == "rules") {
      if (!value.is_array()) throw core::Error(origin + ": rules is not a list");
      for (std::size_t i = 0; i < value.size(); ++i)
        p.rules_.push_back(read_rule(value[i], i, origin));
    } else if (key == "audit") {
      if (!value.is_object() || !value.contains("file") || !value["file"].is_string())
        throw core::Error(origin + ": audit is not {\"file\": …, \"to\": […]}");
      p.audit_file_ = value["file"].get<std::string>();
      p.audit_to_ = value.contains("to") ? strings(value["to"], "to", "audit", origin)
                                         : std::vector<std::string>{"*"};
      p.audit_.open(p.audit_file_, std::ios::app);
      if (!p.audit_)
        throw core::Error(origin + ": cannot open the audit file " + p.audit_file_.string());
    } else {
      throw core::Error(origin + ": unknown field \"" + key + "\"",
                        "a permissions file has default, rules and audit");
    }
  }
  return p;
}

void Permissions::opened(const acl::AclMessage& message) {
  if (!message.sender || message.conversation_id.empty()) return;
  const std::string& name = message.sender->name;
  std::lock_guard lock(opened_mutex_);
  opened_.insert(name.substr(0, name.find('@')) + '\n' + message.conversation_id);
}

bool Permissions::answers_own(const acl::AclMessage& message, const std::string& receiver) {
  using acl::Performative;
  switch (message.performative) {
    case Performative::kAgree:
    case Performative::kRefuse:
    case Performative::kInform:
    case Performative::kInformIf:
    case Performative::kInformRef:
    case Performative::kFailure:
    case Performative::kNotUnderstood:
    case Performative::kPropose:
    case Performative::kConfirm:
    case Performative::kDisconfirm:
      break;
    default:
      return false;
  }
  if (message.conversation_id.empty()) return false;
  std::lock_guard lock(opened_mutex_);
  return opened_.contains(receiver + '\n' + message.conversation_id);
}

Permissions::Decision Permissions::check(const acl::AclMessage& message,
                                         const std::string& receiver, const std::string& subject) {
  if (answers_own(message, receiver)) {
    ++permitted_;
    return Decision{true, "answer", ""};
  }
  const std::string performative(acl::to_string(message.performative));
  const std::string_view sender = message.sender ? std::string_view(message.sender->name) : "";
  const std::string_view platform = message.sender ? message.sender->platform() : "";
  Decision d{default_allow_, "default", ""};
  for (const auto& rule : rules_) {
    if (!from_matches(rule.from, sender, platform, subject) ||
        !any_match(rule.performatives, performative) || !any_match(rule.to, receiver))
      continue;
    d = Decision{rule.allow, rule.name, ""};
    break;
  }
  if (!d.allowed) {
    const std::string who = message.sender ? message.sender->name : "a sender without a name";
    d.reason = (d.rule == "default" ? std::string("no rule lets ") : "rule " + d.rule + ": ") +
               who + (d.rule == "default" ? " send " : " may not send ") + performative + " to " +
               receiver;
    ++refused_;
    return d;
  }
  if (const std::string why = ownership(message, receiver); !why.empty()) {
    ++refused_;
    return Decision{false, "ownership", why};
  }
  ++permitted_;
  if (!audit_file_.empty() && any_match(audit_to_, receiver))
    audit(message, receiver, subject, d.rule);
  return d;
}

std::string Permissions::ownership(const acl::AclMessage& message, const std::string& receiver) {
  if (message.performative != acl::Performative::kRequest || !message.sender) return "";
  if (receiver != "df" && receiver != "ams") return "";
  ManagementAction parsed;
  try {
    parsed = parse_management_action(message);
  } catch (const std::exception&) {
    return "";  // the agent answers not-understood itself
  }
  const std::string& sender = message.sender->name;
  const std::string_view platform = message.sender->platform();
  const auto& verb = parsed.verb;
  if (receiver == "ams") {
    if (verb != "modify" && verb != "kill-agent" && verb != "deregister" && verb != "create-agent")
      return "";
    return "rule ownership: " + sender + " may not " + verb +
           " in the ams: its agents are this platform's own";
  }
  if (verb != "register" && verb != "modify" && verb != "deregister") return "";
  std::string owned;
  try {
    const acl::SlExpression& act = parsed.act();
    if (act.items.size() < 2) return "";
    owned = df_description_from_sl(act.items[1]).name.name;
  } catch (const std::exception&) {
    return "";  // the DF refuses it itself
  }
  const auto at = owned.find('@');
  if (at != std::string::npos && std::string_view(owned).substr(at + 1) == platform) return "";
  return "rule ownership: " + sender + " may not " + verb + " " + owned +
         " in the df: an agent of another platform";
}

void Permissions::audit(const acl::AclMessage& message, const std::string& receiver,
                        const std::string& subject, const std::string& rule) {
  json line = {{"time", acl::DateTime::relative(std::chrono::milliseconds(0)).to_string()},
               {"sender", message.sender ? message.sender->name : ""},
               {"platform", message.sender ? std::string(message.sender->platform()) : ""},
               {"subject", subject},
               {"performative", std::string(acl::to_string(message.performative))},
               {"receiver", receiver},
               {"conversation_id", message.conversation_id},
               {"rule", rule}};
  std::lock_guard lock(audit_mutex_);
  audit_ << line.dump() << '\n';
  audit_.flush();
}

acl::AclMessage refusal(const acl::AclMessage& message, const acl::AgentId& receiver,
                        const Permissions::Decision& decision) {
  acl::AclMessage refuse = message.create_reply(acl::Performative::kRefuse);
  refuse.sender = receiver;
  refuse.content = acl::SlExpression::list(
                       {acl::SlExpression::list({acl::SlExpression::word("unauthorised"),
                                                 acl::SlExpression::string(decision.reason)})})
                       .to_string();
  return refuse;
}

}  // namespace coral::platform
