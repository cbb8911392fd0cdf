#pragma once
/// \file
/// The live feed behind the dashboard's server-sent events: producers publish named JSON
/// events; each client reads them in order from its own cursor. The last `capacity` events are
/// kept; a client that falls further behind skips ahead (and is told how many it missed).

#include <condition_variable>
#include <cstdint>
#include <deque>
#include <mutex>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace coral::web {

/// One event: its sequence number, SSE event name and JSON data.
struct StreamEvent {
  std::uint64_t sequence = 0;
  std::string name;
  std::string data;
};

/// A bounded, thread-safe event log that readers wait on.
class EventStream {
 public:
  /// Keeps the last `capacity` events.
  explicit EventStream(size_t capacity = 2048) : capacity_(capacity) {}

  /// Appends an event (thread-safe); wakes every waiting reader.
  void publish(const std::string& name, const nlohmann::json& data);
  /// Waits until an event after `cursor` exists, the stream is closed or `timeout` passed;
  /// moves the events after `cursor` into `out` and advances `cursor`. Returns how many events
  /// the reader missed because they had been dropped (0 normally).
  std::uint64_t wait_after(std::uint64_t& cursor, std::vector<StreamEvent>& out,
                           std::chrono::milliseconds timeout);
  /// The sequence number of the last event published (0 before any).
  std::uint64_t last_sequence() const;
  /// Wakes every reader for good; wait_after returns at once from now on.
  void close();
  /// True once close() was called.
  bool closed() const;

 private:
  size_t capacity_;
  mutable std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<StreamEvent> events_;
  std::uint64_t last_ = 0;
  bool closed_ = false;
};

/// The SSE wire form of an event: "id: N\nevent: NAME\ndata: JSON\n\n".
std::string to_sse(const StreamEvent& event);

}  // namespace coral::web
