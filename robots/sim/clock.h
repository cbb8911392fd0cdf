#pragma once
/// \file
/// Clocks for the robot side. Time is a duration since the clock's start. `VirtualClock` moves
/// only when told to (tests: faster than real time and deterministic); `ScaledSteadyClock` follows
/// `std::chrono::steady_clock` times a speed factor (the demo: 1 = real time).

#include <chrono>
#include <condition_variable>
#include <mutex>

namespace coral::robots::sim {

/// Time since a clock's start.
using SimTime = std::chrono::nanoseconds;

/// A monotonic clock that components share (links, simulator, camera).
class Clock {
 public:
  virtual ~Clock() = default;
  /// The current time.
  virtual SimTime now() const = 0;
  /// Returns once `now() >= t` (at once if it already is).
  virtual void sleep_until(SimTime t) = 0;
  /// Returns once `duration` has passed on this clock.
  void sleep_for(SimTime duration) { sleep_until(now() + duration); }
};

/// A clock that moves only when advanced. In the self-advancing mode (default) `sleep_until(t)`
/// moves the clock to `t` itself, so a single-threaded test runs as fast as the CPU allows; in
/// the driven mode it waits until another thread advances the clock past `t`.
class VirtualClock : public Clock {
 public:
  /// `self_advancing`: whether a sleeper moves the clock (true) or waits for `advance` (false).
  explicit VirtualClock(bool self_advancing = true) : self_advancing_(self_advancing) {}
  SimTime now() const override;
  void sleep_until(SimTime t) override;
  /// Moves the clock forward by `duration` (negative durations are ignored).
  void advance(SimTime duration);
  /// Moves the clock to `t` if that is later than now.
  void advance_to(SimTime t);

 private:
  mutable std::mutex mutex_;
  std::condition_variable moved_;
  SimTime now_{0};
  bool self_advancing_;
};

/// `steady_clock` since construction, times `speed` (2 = twice as fast as real time).
class ScaledSteadyClock : public Clock {
 public:
  /// Throws `core::Error` unless `speed` > 0.
  explicit ScaledSteadyClock(double speed = 1.0);
  /// Time 0 at `start` (processes on one host share steady_clock: give them the same start and
  /// they share the simulated time).
  ScaledSteadyClock(double speed, std::chrono::steady_clock::time_point start);
  std::chrono::steady_clock::time_point start() const { return start_; }
  SimTime now() const override;
  void sleep_until(SimTime t) override;
  double speed() const { return speed_; }

 private:
  std::chrono::steady_clock::time_point start_;
  double speed_;
};

/// Milliseconds as a `SimTime`.
constexpr SimTime milliseconds(double ms) { return SimTime(static_cast<std::int64_t>(ms * 1e6)); }
/// A `SimTime` in seconds.
constexpr double seconds(SimTime t) { return static_cast<double>(t.count()) * 1e-9; }

}  // namespace coral::robots::sim
