#pragma once
/// \file
/// The platform's clock: every timer, deadline and timed behaviour of a platform reads this one
/// clock, chosen when the platform is made.
/// - `SteadyClock`: real time (std::chrono::steady_clock), the default.
/// - `ScaledClock`: real time times a speed (2 = twice as fast), e.g. `coral demo --speed 4`.
/// - `VirtualClock`: discrete-event (lock-step) time. It stands still while anything on the
///   platform is busy — an agent ready or running, or an outside source that said it has work in
///   flight (`hold`) — and, once all is quiet, jumps to the earliest timer and fires it. A mission
///   in virtual time runs the same agents and messages as in real time, as fast as the CPU allows,
///   and no thread ever waits on it.
///
/// Times are durations since the clock was made (time 0), so a clock's time is also the simulated
/// time of the robots that share it. Timers (`call_at`) belong to an owner; `cancel(owner)` drops
/// the owner's timers and returns only when none of its callbacks is running, so an owner (a
/// scheduler) can go away while the clock lives on.

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

namespace coral::platform {

/// Base of the platform's clocks (thread-safe).
class Clock {
 public:
  using duration = std::chrono::nanoseconds;
  using rep = duration::rep;
  using period = duration::period;
  using time_point = std::chrono::time_point<Clock, duration>;
  static constexpr bool is_steady = true;

  Clock() = default;
  virtual ~Clock() = default;
  Clock(const Clock&) = delete;
  Clock& operator=(const Clock&) = delete;

  /// The time now (time 0 = when the clock was made).
  virtual time_point now() const = 0;
  /// Calls `fire` once `now() >= deadline` — on the clock's timer thread (real-time clocks) or on
  /// the thread that let virtual time move there. Timers with the same deadline fire in the order
  /// they were added. `fire` must be short; it may set timers, and must not cancel its own owner.
  void call_at(time_point deadline, const void* owner, std::function<void()> fire);
  /// Drops every timer of `owner`, also those its callbacks running now set; once it returns,
  /// none of the owner's callbacks runs (not to be called from one of them).
  void cancel(const void* owner);
  /// Something is busy: virtual time does not move until it calls release() (no-op for real time).
  virtual void hold() {}
  /// The work a hold() announced is done.
  virtual void release() {}
  /// Virtual: true for `VirtualClock`.
  virtual bool is_virtual() const { return false; }
  /// Timers pending (for tests and statistics).
  std::size_t pending_timers() const;

 protected:
  struct Timer {
    time_point deadline;
    std::uint64_t order;
    const void* owner;
    std::function<void()> fire;
  };
  struct Later {
    bool operator()(const Timer& a, const Timer& b) const {
      return a.deadline != b.deadline ? a.deadline > b.deadline : a.order > b.order;
    }
  };
  /// A timer was added whose deadline is now the earliest.
  virtual void earliest_changed() {}
  /// Removes and returns the timers due at `t` (deadline <= t), earliest first, and marks their
  /// owners firing (call with mutex_ held).
  std::vector<Timer> take_due_locked(time_point t);
  /// Runs the timers take_due_locked returned (mutex_ not held), then clears their firing marks.
  void fire(std::vector<Timer>& due);
  /// The earliest deadline, if any (call with mutex_ held).
  bool earliest_locked(time_point& deadline) const;

  mutable std::mutex mutex_;
  std::vector<Timer> timers_;  // a heap ordered by Later (earliest at the front)
  std::uint64_t next_order_ = 0;
  std::vector<const void*> firing_;  // owners whose callbacks run now (cancel waits them out)
  std::condition_variable fired_;
};

/// Real time, or real time times `speed`, with one timer thread.
class ScaledClock : public Clock {
 public:
  /// Throws core::Error unless `speed` > 0 (1 = real time).
  explicit ScaledClock(double speed = 1.0);
  /// Time 0 at `start` (processes on one host share steady_clock: give them the same start and
  /// they share the time).
  ScaledClock(double speed, std::chrono::steady_clock::time_point start);
  /// Stops the timer thread (pending timers never fire).
  ~ScaledClock() override;
  time_point now() const override;
  double speed() const { return speed_; }
  /// Time 0 of this clock on the steady clock (processes on one host that share it share time).
  std::chrono::steady_clock::time_point start() const { return start_; }
  /// The steady-clock instant at which this clock reads `t`.
  std::chrono::steady_clock::time_point real_time(time_point t) const;

 private:
  void earliest_changed() override;
  void run();

  std::chrono::steady_clock::time_point start_;
  double speed_;
  bool stopping_ = false;
  std::condition_variable changed_;
  std::thread thread_;
};

/// Real time.
class SteadyClock : public ScaledClock {
 public:
  SteadyClock() : ScaledClock(1.0) {}
};

/// Discrete-event time (see the file comment). No thread of its own: the thread whose release()
/// leaves the platform quiet moves time and fires the due timers.
class VirtualClock : public Clock {
 public:
  time_point now() const override;
  void hold() override;
  void release() override;
  bool is_virtual() const override { return true; }
  /// Holds now (for tests and statistics).
  int holds() const;
  /// Times virtual time moved.
  std::uint64_t advances() const;

 private:
  void earliest_changed() override;
  void advance_while_quiet(std::unique_lock<std::mutex>& lock);

  time_point now_{};
  int holds_ = 0;
  bool advancing_ = false;
  std::uint64_t advances_ = 0;
};

/// The clock for `speed`: 1 = real time (SteadyClock), > 0 = ScaledClock, 0 = VirtualClock.
/// Throws core::Error for a negative speed.
std::shared_ptr<Clock> make_clock(double speed);

/// Holds `clock` for this object's life (outside sources of work in virtual time).
class ClockHold {
 public:
  explicit ClockHold(Clock& clock) : clock_(&clock) { clock_->hold(); }
  ~ClockHold() {
    if (clock_) clock_->release();
  }
  ClockHold(ClockHold&& other) noexcept : clock_(other.clock_) { other.clock_ = nullptr; }
  ClockHold(const ClockHold&) = delete;
  ClockHold& operator=(const ClockHold&) = delete;
  ClockHold& operator=(ClockHold&&) = delete;

 private:
  Clock* clock_;
};

}  // namespace coral::platform
