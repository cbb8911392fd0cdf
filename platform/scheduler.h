#pragma once
/// \file
/// The cooperative, event-driven scheduler: a pool of worker threads runs agents that are
/// ready (have a message, a fired timer or a runnable behaviour); one timer thread turns
/// deadlines into wake-ups. An agent that waits is in no queue and costs no CPU.

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <memory>
#include <mutex>
#include <queue>
#include <thread>
#include <vector>

#include "platform/behaviour.h"

namespace coral::platform {

class Agent;

/// Scheduler settings.
struct SchedulerOptions {
  /// Worker threads; 0 means one per hardware thread.
  size_t threads = 0;
  /// How long an idle worker polls for new work before it sleeps (lowers wake-up latency at
  /// the price of that much CPU after each burst of work; 0 sleeps at once).
  std::chrono::microseconds spin{50};
};

/// Runs ready agents on a thread pool.
class Scheduler {
 public:
  explicit Scheduler(SchedulerOptions options = {});
  /// Stops the threads (agents still queued are not run again).
  ~Scheduler();
  Scheduler(const Scheduler&) = delete;
  Scheduler& operator=(const Scheduler&) = delete;

  /// Queues an agent to run (called by Agent::wake when it becomes ready).
  void enqueue(std::shared_ptr<Agent> agent);
  /// Asks the timer thread to call agent->timer_fired(token) at `deadline` (unless the agent
  /// is gone by then).
  void add_timer(Clock::time_point deadline, std::weak_ptr<Agent> agent, std::uint64_t token);
  /// Stops the workers and the timer thread; idempotent.
  void stop();
  /// Number of worker threads.
  size_t thread_count() const { return workers_.size(); }

 private:
  void work();
  void run_timers();

  struct Timer {
    Clock::time_point deadline;
    std::uint64_t token;
    std::weak_ptr<Agent> agent;
    bool operator>(const Timer& other) const { return deadline > other.deadline; }
  };

  SchedulerOptions options_;
  std::mutex mutex_;
  std::condition_variable ready_cv_;
  std::deque<std::shared_ptr<Agent>> ready_;
  std::atomic<size_t> ready_count_{0};
  size_t sleeping_ = 0;
  bool stopping_ = false;
  std::vector<std::thread> workers_;

  std::mutex timer_mutex_;
  std::condition_variable timer_cv_;
  std::priority_queue<Timer, std::vector<Timer>, std::greater<Timer>> timers_;
  bool timers_stopping_ = false;
  std::thread timer_thread_;
};

}  // namespace coral::platform
