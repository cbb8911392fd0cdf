#include "robots/sim/clock.h"

#include <thread>

#include "core/error.h"

namespace coral::robots::sim {

SimTime VirtualClock::now() const {
  std::lock_guard lock(mutex_);
  return now_;
}

void VirtualClock::sleep_until(SimTime t) {
  std::unique_lock lock(mutex_);
  if (self_advancing_) {
    if (t > now_) {
      now_ = t;
      moved_.notify_all();
    }
    return;
  }
  moved_.wait(lock, [&] { return now_ >= t; });
}

void VirtualClock::advance(SimTime duration) {
  if (duration.count() <= 0) return;
  std::lock_guard lock(mutex_);
  now_ += duration;
  moved_.notify_all();
}

void VirtualClock::advance_to(SimTime t) {
  std::lock_guard lock(mutex_);
  if (t > now_) {
    now_ = t;
    moved_.notify_all();
  }
}

ScaledSteadyClock::ScaledSteadyClock(double speed)
    : ScaledSteadyClock(speed, std::chrono::steady_clock::now()) {}

ScaledSteadyClock::ScaledSteadyClock(double speed, std::chrono::steady_clock::time_point start)
    : start_(start), speed_(speed) {
  core::require(speed > 0, "clock speed factor " + std::to_string(speed) + " is not positive");
}

SimTime ScaledSteadyClock::now() const {
  const auto real = std::chrono::steady_clock::now() - start_;
  return SimTime(static_cast<std::int64_t>(
      static_cast<double>(std::chrono::nanoseconds(real).count()) * speed_));
}

void ScaledSteadyClock::sleep_until(SimTime t) {
  const auto real =
      std::chrono::nanoseconds(static_cast<std::int64_t>(static_cast<double>(t.count()) / speed_));
  std::this_thread::sleep_until(start_ + real);
}

}  // namespace coral::robots::sim
