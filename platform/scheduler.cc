#include "platform/scheduler.h"

#include "platform/agent.h"

namespace coral::platform {

Scheduler::Scheduler(SchedulerOptions options) : options_(options) {
  size_t threads =
      options_.threads ? options_.threads : std::max(1u, std::thread::hardware_concurrency());
  for (size_t i = 0; i < threads; ++i) workers_.emplace_back([this] { work(); });
  timer_thread_ = std::thread([this] { run_timers(); });
}

Scheduler::~Scheduler() { stop(); }

void Scheduler::stop() {
  {
    std::lock_guard lock(mutex_);
    if (stopping_ && workers_.empty()) return;
    stopping_ = true;
  }
  ready_cv_.notify_all();
  {
    std::lock_guard lock(timer_mutex_);
    timers_stopping_ = true;
  }
  timer_cv_.notify_all();
  for (auto& w : workers_) {
    if (w.joinable()) w.join();
  }
  workers_.clear();
  if (timer_thread_.joinable()) timer_thread_.join();
  std::deque<std::shared_ptr<Agent>> left;
  {
    std::lock_guard lock(mutex_);
    left.swap(ready_);
  }
  std::lock_guard lock(timer_mutex_);
  while (!timers_.empty()) timers_.pop();
}

void Scheduler::enqueue(std::shared_ptr<Agent> agent) {
  bool wake;
  {
    std::lock_guard lock(mutex_);
    if (stopping_) return;
    ready_.push_back(std::move(agent));
    ready_count_.store(ready_.size(), std::memory_order_release);
    wake = sleeping_ > 0;
  }
  if (wake) ready_cv_.notify_one();
}

void Scheduler::work() {
  for (;;) {
    std::shared_ptr<Agent> agent;
    // Poll briefly before sleeping: a reply often arrives within microseconds.
    auto spin_until = Clock::now() + options_.spin;
    while (ready_count_.load(std::memory_order_acquire) == 0 && Clock::now() < spin_until) {
#if defined(__x86_64__) || defined(__i386__)
      __builtin_ia32_pause();
#endif
    }
    {
      std::unique_lock lock(mutex_);
      ++sleeping_;
      ready_cv_.wait(lock, [this] { return stopping_ || !ready_.empty(); });
      --sleeping_;
      if (stopping_) return;
      agent = std::move(ready_.front());
      ready_.pop_front();
      ready_count_.store(ready_.size(), std::memory_order_release);
    }
    // Run this agent, and keep running it while it stays ready and nobody else waits.
    for (;;) {
      bool again = agent->run_step();
      if (!again) break;
      if (ready_count_.load(std::memory_order_acquire) != 0) {
        enqueue(std::move(agent));
        break;
      }
    }
  }
}

void Scheduler::add_timer(Clock::time_point deadline, std::weak_ptr<Agent> agent,
                          std::uint64_t token) {
  bool earliest;
  {
    std::lock_guard lock(timer_mutex_);
    if (timers_stopping_) return;
    earliest = timers_.empty() || deadline < timers_.top().deadline;
    timers_.push(Timer{deadline, token, std::move(agent)});
  }
  if (earliest) timer_cv_.notify_one();
}

void Scheduler::run_timers() {
  std::unique_lock lock(timer_mutex_);
  for (;;) {
    if (timers_stopping_) return;
    if (timers_.empty()) {
      timer_cv_.wait(lock);
      continue;
    }
    auto deadline = timers_.top().deadline;
    if (Clock::now() < deadline) {
      timer_cv_.wait_until(lock, deadline);
      continue;
    }
    Timer timer = timers_.top();
    timers_.pop();
    lock.unlock();
    if (auto agent = timer.agent.lock()) agent->timer_fired(timer.token);
    lock.lock();
  }
}

}  // namespace coral::platform
