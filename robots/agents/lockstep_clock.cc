#include "robots/agents/lockstep_clock.h"

#include <algorithm>

namespace coral::robots::agents {

sim::SimTime LockstepClock::now() const {
  std::lock_guard lock(mutex_);
  return now_;
}

void LockstepClock::maybe_advance_locked() {
  if (drivers_.empty() || sleeping_.size() < drivers_.size() + followers_.size()) return;
  sim::SimTime earliest = sleeping_.begin()->second;
  for (const auto& [id, deadline] : sleeping_) earliest = std::min(earliest, deadline);
  if (earliest > now_) {
    now_ = earliest;
    moved_.notify_all();
  }
}

void LockstepClock::sleep_until(sim::SimTime t) {
  std::unique_lock lock(mutex_);
  if (shut_down_) {
    now_ = std::max(now_, t);
    return;
  }
  if (t <= now_) return;
  const auto id = std::this_thread::get_id();
  const bool registered = drivers_.count(id) || followers_.count(id);
  if (registered) {
    sleeping_[id] = t;
    maybe_advance_locked();
  }
  moved_.wait(lock, [&] { return now_ >= t || shut_down_; });
  if (shut_down_) now_ = std::max(now_, t);
  if (registered) sleeping_.erase(id);
}

void LockstepClock::join() {
  std::lock_guard lock(mutex_);
  drivers_.insert(std::this_thread::get_id());
}

void LockstepClock::leave() {
  std::lock_guard lock(mutex_);
  drivers_.erase(std::this_thread::get_id());
  maybe_advance_locked();
}

void LockstepClock::follow() {
  std::lock_guard lock(mutex_);
  followers_.insert(std::this_thread::get_id());
}

void LockstepClock::unfollow() {
  std::lock_guard lock(mutex_);
  followers_.erase(std::this_thread::get_id());
  maybe_advance_locked();
}

void LockstepClock::shutdown() {
  std::lock_guard lock(mutex_);
  shut_down_ = true;
  moved_.notify_all();
}

int LockstepClock::drivers() const {
  std::lock_guard lock(mutex_);
  return static_cast<int>(drivers_.size());
}

}  // namespace coral::robots::agents
