#include "web/event_stream.h"

namespace coral::web {

void EventStream::publish(const std::string& name, const nlohmann::json& data) {
  std::string text = data.dump();
  {
    std::lock_guard lock(mutex_);
    if (closed_) return;
    events_.push_back({++last_, name, std::move(text)});
    while (events_.size() > capacity_) events_.pop_front();
  }
  changed_.notify_all();
}

std::uint64_t EventStream::wait_after(std::uint64_t& cursor, std::vector<StreamEvent>& out,
                                      std::chrono::milliseconds timeout) {
  std::unique_lock lock(mutex_);
  changed_.wait_for(lock, timeout, [&] { return closed_ || last_ > cursor; });
  std::uint64_t missed = 0;
  if (!events_.empty() && events_.front().sequence > cursor + 1) {
    missed = events_.front().sequence - cursor - 1;
  }
  for (const auto& event : events_) {
    if (event.sequence > cursor) out.push_back(event);
  }
  cursor = last_;
  return missed;
}

std::uint64_t EventStream::last_sequence() const {
  std::lock_guard lock(mutex_);
  return last_;
}

void EventStream::close() {
  {
    std::lock_guard lock(mutex_);
    closed_ = true;
  }
  changed_.notify_all();
}

bool EventStream::closed() const {
  std::lock_guard lock(mutex_);
  return closed_;
}

std::string to_sse(const StreamEvent& event) {
  // JSON from nlohmann::json::dump() holds no raw newline, so one data line is enough.
  return "id: " + std::to_string(event.sequence) + "\nevent: " + event.name +
         "\ndata: " + event.data + "\n\n";
}

}  // namespace coral::web
