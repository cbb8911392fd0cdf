#pragma once
/// \file
/// The cooperative, event-driven scheduler: a pool of worker threads runs agents that are
/// ready (have a message, a fired timer or a runnable behaviour); the platform's clock turns
/// deadlines into wake-ups. An agent that waits is in no queue and costs no CPU. Every agent
/// that is queued or running holds the clock, so virtual time stands still while any agent has
/// work (platform/clock.h).

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

#include "platform/behaviour.h"
#include "platform/clock.h"

namespace coral::platform {

class Agent;

/// Scheduler settings.
struct SchedulerOptions {
  /// Worker threads; 0 means one per hardware thread.
  size_t threads = 0;
  /// How long an idle worker polls for new work before it sleeps (lowers wake-up latency at
  /// the price of that much CPU after each burst of work; 0 sleeps at once).
  std::chrono::microseconds spin{50};
  /// A behaviour whose one step runs longer than this (real time) is reported: logged, naming
  /// the agent and the behaviour, and counted (slow_steps()). A behaviour must never sleep or
  /// block; this finds the ones that do. On by default in debug builds; 0 = off.
#ifdef NDEBUG
  std::chrono::microseconds slow_step{0};
#else
  std::chrono::microseconds slow_step{std::chrono::milliseconds(100)};
#endif
};

/// Runs ready agents on a thread pool.
class Scheduler {
 public:
  /// Timers run on `clock` (nullptr: a SteadyClock of its own).
  explicit Scheduler(SchedulerOptions options = {}, std::shared_ptr<Clock> clock = nullptr);
  /// Stops the threads (agents still queued are not run again).
  ~Scheduler();
  Scheduler(const Scheduler&) = delete;
  Scheduler& operator=(const Scheduler&) = delete;

  /// Queues an agent to run (called by Agent::wake when it becomes ready); it holds the clock
  /// until it is idle again.
  void enqueue(std::shared_ptr<Agent> agent);
  /// Asks the clock to call agent->timer_fired(token) at `deadline` (unless the agent is gone
  /// by then, or this scheduler stopped).
  void add_timer(Clock::time_point deadline, std::weak_ptr<Agent> agent, std::uint64_t token);
  /// Stops the workers and drops this scheduler's timers; idempotent.
  void stop();
  /// Number of worker threads.
  size_t thread_count() const { return workers_.size(); }
  /// The clock of every timer.
  Clock& clock() const { return *clock_; }
  const SchedulerOptions& options() const { return options_; }
  /// Behaviour steps reported as longer than options().slow_step.
  std::uint64_t slow_steps() const { return slow_steps_.load(std::memory_order_relaxed); }
  /// Counts a slow step (Agent calls it).
  void count_slow_step() { slow_steps_.fetch_add(1, std::memory_order_relaxed); }

 private:
  void work();
  // Queues an agent that is already counted as holding the clock; false when stopping.
  bool push(std::shared_ptr<Agent> agent);
  // Only virtual time counts holds (a real clock's are no-ops: skip the calls on the hot path).
  void hold_clock() {
    if (virtual_) clock_->hold();
  }
  void release_clock() {
    if (virtual_) clock_->release();
  }

  SchedulerOptions options_;
  std::shared_ptr<Clock> clock_;
  bool virtual_;
  std::atomic<std::uint64_t> slow_steps_{0};
  std::mutex mutex_;
  std::condition_variable ready_cv_;
  std::deque<std::shared_ptr<Agent>> ready_;
  std::atomic<size_t> ready_count_{0};
  size_t sleeping_ = 0;
  bool stopping_ = false;
  std::vector<std::thread> workers_;
};

}  // namespace coral::platform
