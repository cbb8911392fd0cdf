#include "platform/clock.h"

#include <algorithm>
#include <cassert>
#include <cmath>

#include "core/error.h"

namespace coral::platform {

void Clock::call_at(time_point deadline, const void* owner, std::function<void()> fire) {
  bool earliest;
  {
    std::lock_guard lock(mutex_);
    earliest = timers_.empty() || deadline < timers_.front().deadline;
    timers_.push_back(Timer{deadline, next_order_++, owner, std::move(fire)});
    std::push_heap(timers_.begin(), timers_.end(), Later{});
  }
  if (earliest) earliest_changed();
}

void Clock::cancel(const void* owner) {
  std::unique_lock lock(mutex_);
  auto mine = [owner](const Timer& t) { return t.owner == owner; };
  // A callback of the owner running now may set a timer: drop timers until none is left and
  // none of the owner's callbacks runs.
  do {
    std::erase_if(timers_, mine);
    std::make_heap(timers_.begin(), timers_.end(), Later{});
    fired_.wait(lock,
                [&] { return std::find(firing_.begin(), firing_.end(), owner) == firing_.end(); });
  } while (std::any_of(timers_.begin(), timers_.end(), mine));
}

std::size_t Clock::pending_timers() const {
  std::lock_guard lock(mutex_);
  return timers_.size();
}

bool Clock::earliest_locked(time_point& deadline) const {
  if (timers_.empty()) return false;
  deadline = timers_.front().deadline;
  return true;
}

std::vector<Clock::Timer> Clock::take_due_locked(time_point t) {
  std::vector<Timer> due;
  while (!timers_.empty() && timers_.front().deadline <= t) {
    std::pop_heap(timers_.begin(), timers_.end(), Later{});
    due.push_back(std::move(timers_.back()));
    timers_.pop_back();
    firing_.push_back(due.back().owner);
  }
  return due;
}

void Clock::fire(std::vector<Timer>& due) {
  for (auto& timer : due) timer.fire();
  std::lock_guard lock(mutex_);
  for (const auto& timer : due) {
    auto it = std::find(firing_.begin(), firing_.end(), timer.owner);
    if (it != firing_.end()) firing_.erase(it);
  }
  fired_.notify_all();
}

// ---- ScaledClock ----

ScaledClock::ScaledClock(double speed) : ScaledClock(speed, std::chrono::steady_clock::now()) {}

ScaledClock::ScaledClock(double speed, std::chrono::steady_clock::time_point start)
    : start_(start), speed_(speed) {
  if (!(speed > 0) || !std::isfinite(speed))
    throw core::Error("clock: speed must be a finite number > 0, not " + std::to_string(speed),
                      "use 1 for real time, 0 (VirtualClock) for virtual time");
  thread_ = std::thread([this] { run(); });
}

ScaledClock::~ScaledClock() {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  changed_.notify_all();
  thread_.join();
}

Clock::time_point ScaledClock::now() const {
  const auto elapsed = std::chrono::steady_clock::now() - start_;
  if (speed_ == 1.0) return time_point(std::chrono::duration_cast<duration>(elapsed));
  return time_point(duration(static_cast<rep>(static_cast<double>(elapsed.count()) * speed_)));
}

std::chrono::steady_clock::time_point ScaledClock::real_time(time_point t) const {
  if (speed_ == 1.0) return start_ + t.time_since_epoch();
  return start_ + std::chrono::nanoseconds(static_cast<std::int64_t>(
                      std::ceil(static_cast<double>(t.time_since_epoch().count()) / speed_)));
}

void ScaledClock::earliest_changed() {
  // Take the lock so that the notification cannot fall between the timer thread's look at the
  // heap and its wait.
  std::lock_guard lock(mutex_);
  changed_.notify_all();
}

void ScaledClock::run() {
  std::unique_lock lock(mutex_);
  for (;;) {
    if (stopping_) return;
    time_point deadline;
    if (!earliest_locked(deadline)) {
      changed_.wait(lock);
      continue;
    }
    const auto real = real_time(deadline);
    if (std::chrono::steady_clock::now() < real) {
      changed_.wait_until(lock, real);
      continue;
    }
    auto due = take_due_locked(std::max(now(), deadline));
    lock.unlock();
    fire(due);
    lock.lock();
  }
}

// ---- VirtualClock ----

Clock::time_point VirtualClock::now() const {
  std::lock_guard lock(mutex_);
  return now_;
}

void VirtualClock::hold() {
  std::lock_guard lock(mutex_);
  ++holds_;
}

void VirtualClock::release() {
  std::unique_lock lock(mutex_);
  assert(holds_ > 0);
  if (--holds_ == 0 && !advancing_) advance_while_quiet(lock);
}

void VirtualClock::earliest_changed() {
  std::unique_lock lock(mutex_);
  if (holds_ == 0 && !advancing_) advance_while_quiet(lock);
}

void VirtualClock::advance_while_quiet(std::unique_lock<std::mutex>& lock) {
  // Only one thread moves time; a release() meanwhile finds advancing_ set and leaves the look
  // at the holds to this loop, which checks them after every batch of callbacks.
  advancing_ = true;
  time_point deadline;
  while (holds_ == 0 && earliest_locked(deadline)) {
    if (deadline > now_) {
      now_ = deadline;
      ++advances_;
    }
    auto due = take_due_locked(now_);
    lock.unlock();
    fire(due);
    lock.lock();
  }
  advancing_ = false;
}

int VirtualClock::holds() const {
  std::lock_guard lock(mutex_);
  return holds_;
}

std::uint64_t VirtualClock::advances() const {
  std::lock_guard lock(mutex_);
  return advances_;
}

std::shared_ptr<Clock> make_clock(double speed) {
  if (speed == 0) return std::make_shared<VirtualClock>();
  if (speed == 1.0) return std::make_shared<SteadyClock>();
  if (speed < 0 || !std::isfinite(speed))
    throw core::Error("clock: speed must be > 0, or 0 for virtual time, not " +
                      std::to_string(speed));
  return std::make_shared<ScaledClock>(speed);
}

}  // namespace coral::platform
