#pragma once
/// \file
/// The newest `capacity` texts seen, as a set: the search-ids a DF has served
/// (platform/df_federation.h), the conversations an agent opened (platform/permissions.h). Not
/// thread-safe.

#include <cstddef>
#include <deque>
#include <set>
#include <string>

namespace coral::core {

class RecentSet {
 public:
  explicit RecentSet(std::size_t capacity = 1024) : capacity_(capacity) {}
  /// Remembers `text`; true when it was not in the set (the oldest is forgotten past capacity).
  bool insert(const std::string& text) {
    if (!texts_.insert(text).second) return false;
    order_.push_back(text);
    if (order_.size() > capacity_) {
      texts_.erase(order_.front());
      order_.pop_front();
    }
    return true;
  }
  bool contains(const std::string& text) const { return texts_.count(text) > 0; }

 private:
  std::size_t capacity_;
  std::deque<std::string> order_;
  std::set<std::string> texts_;
};

}  // namespace coral::core
