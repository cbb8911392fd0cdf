#pragma once
/// \file
/// A FIFO experience-replay buffer of fixed capacity (thesis §2.3.5: 30 000 transitions; Lin 1992,
/// Sutton & Barto §16.5): once full, each new item replaces the oldest. Storage is allocated at
/// construction; pushing and sampling allocate nothing.

#include <cstddef>
#include <vector>

#include "core/error.h"
#include "core/rng.h"

namespace coral::policy {

template <class Item>
class ReplayBuffer {
 public:
  explicit ReplayBuffer(std::size_t capacity) : items_(capacity) {
    core::require(capacity > 0, "replay buffer: the capacity must be positive");
  }
  std::size_t capacity() const { return items_.size(); }
  std::size_t size() const { return size_; }
  bool full() const { return size_ == items_.size(); }
  /// Adds `item`, replacing the oldest one when full.
  void push(const Item& item) {
    items_[next_] = item;
    next_ = next_ + 1 == items_.size() ? 0 : next_ + 1;
    if (size_ < items_.size()) ++size_;
  }
  /// The k-th item in insertion order (0 = the oldest still held).
  const Item& at_age(std::size_t k) const {
    const std::size_t start = full() ? next_ : 0;
    const std::size_t index = start + k;
    return items_[index >= items_.size() ? index - items_.size() : index];
  }
  /// A uniformly drawn item (with replacement); the buffer must not be empty.
  const Item& sample(core::Rng& rng) const { return items_[rng.below(size_)]; }

 private:
  std::vector<Item> items_;
  std::size_t next_ = 0;
  std::size_t size_ = 0;
};

}  // namespace coral::policy
