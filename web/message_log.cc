#include "web/message_log.h"

#include <set>

#include "acl/performative.h"

namespace coral::web {
namespace {

constexpr size_t kMaxContent = 300;

bool names_agent(const nlohmann::json& name, const std::string& agent) {
  const auto& full = name.get_ref<const std::string&>();
  if (full == agent) return true;
  auto at = full.find('@');
  return at != std::string::npos && full.compare(0, at, agent) == 0 && at == agent.size();
}

}  // namespace

MessageLog::MessageLog(size_t capacity)
    : capacity_(capacity), start_(std::chrono::steady_clock::now()) {}

nlohmann::json MessageLog::record(const acl::AclMessage& message) {
  nlohmann::json row;
  row["performative"] = std::string(acl::to_string(message.performative));
  row["sender"] = message.sender ? message.sender->name : std::string();
  row["receivers"] = nlohmann::json::array();
  for (const auto& receiver : message.receivers) row["receivers"].push_back(receiver.name);
  row["conversation_id"] = message.conversation_id;
  row["protocol"] = message.protocol;
  row["in_reply_to"] = message.in_reply_to;
  row["content"] = message.content.size() > kMaxContent
                       ? message.content.substr(0, kMaxContent) + "…"
                       : message.content;
  row["time_ms"] = std::chrono::duration_cast<std::chrono::milliseconds>(
                       std::chrono::steady_clock::now() - start_)
                       .count();
  std::lock_guard lock(mutex_);
  row["seq"] = ++next_;
  rows_.push_back(row);
  while (rows_.size() > capacity_) rows_.pop_front();
  return row;
}

std::vector<nlohmann::json> MessageLog::query(const MessageFilter& filter) const {
  std::vector<nlohmann::json> out;
  std::lock_guard lock(mutex_);
  for (auto it = rows_.rbegin(); it != rows_.rend() && out.size() < filter.limit; ++it) {
    const auto& row = *it;
    if (row["seq"].get<std::uint64_t>() <= filter.after) break;
    if (!filter.conversation.empty() && row["conversation_id"] != filter.conversation) continue;
    if (!filter.agent.empty()) {
      bool involved = names_agent(row["sender"], filter.agent);
      for (const auto& receiver : row["receivers"])
        involved = involved || names_agent(receiver, filter.agent);
      if (!involved) continue;
    }
    out.push_back(row);
  }
  return {out.rbegin(), out.rend()};
}

nlohmann::json MessageLog::index() const {
  std::set<std::string> agents, conversations;
  std::lock_guard lock(mutex_);
  for (const auto& row : rows_) {
    agents.insert(row["sender"].get<std::string>());
    for (const auto& receiver : row["receivers"]) agents.insert(receiver.get<std::string>());
    if (!row["conversation_id"].get<std::string>().empty()) {
      conversations.insert(row["conversation_id"].get<std::string>());
    }
  }
  return {{"agents", agents}, {"conversations", conversations}};
}

}  // namespace coral::web
