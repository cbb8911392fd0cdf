#pragma once
/// \file
/// The sniffer's memory: the last messages the platform routed, as JSON rows with a sequence
/// number, filterable by agent and conversation (as JADE's Sniffer shows them).

#include <chrono>
#include <cstdint>
#include <deque>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "acl/acl_message.h"

namespace coral::web {

/// Which messages a sniffer query wants; empty fields match everything.
struct MessageFilter {
  /// Only messages sent or received by this agent (local or full name).
  std::string agent;
  /// Only messages of this conversation-id.
  std::string conversation;
  /// Only messages with a sequence number greater than this.
  std::uint64_t after = 0;
  /// At most this many (the newest ones).
  size_t limit = 500;
};

/// A bounded, thread-safe log of routed messages.
class MessageLog {
 public:
  /// Keeps the last `capacity` messages.
  explicit MessageLog(size_t capacity = 5000);

  /// Records `message`; returns its row: {"seq", "time_ms", "performative", "sender",
  /// "receivers", "conversation_id", "protocol", "in_reply_to", "content"} (content cut at
  /// 300 characters).
  nlohmann::json record(const acl::AclMessage& message);
  /// The rows matching `filter`, oldest first.
  std::vector<nlohmann::json> query(const MessageFilter& filter) const;
  /// Every agent and conversation-id seen so far (for the page's filter menus).
  nlohmann::json index() const;

 private:
  size_t capacity_;
  std::chrono::steady_clock::time_point start_;
  mutable std::mutex mutex_;
  std::deque<nlohmann::json> rows_;
  std::uint64_t next_ = 0;
};

}  // namespace coral::web
