#include "platform/scheduler.h"

#include "platform/agent.h"

namespace coral::platform {

Scheduler::Scheduler(SchedulerOptions options, std::shared_ptr<Clock> clock)
    : options_(options),
      clock_(clock ? std::move(clock) : std::make_shared<SteadyClock>()),
      virtual_(clock_->is_virtual()) {
  size_t threads =
      options_.threads ? options_.threads : std::max(1u, std::thread::hardware_concurrency());
  for (size_t i = 0; i < threads; ++i) workers_.emplace_back([this] { work(); });
}

Scheduler::~Scheduler() { stop(); }

void Scheduler::stop() {
  {
    std::lock_guard lock(mutex_);
    if (stopping_ && workers_.empty()) return;
    stopping_ = true;
  }
  ready_cv_.notify_all();
  clock_->cancel(this);
  for (auto& w : workers_) {
    if (w.joinable()) w.join();
  }
  workers_.clear();
  std::deque<std::shared_ptr<Agent>> left;
  {
    std::lock_guard lock(mutex_);
    left.swap(ready_);
    ready_count_.store(0, std::memory_order_release);
  }
  // Agents that will not run again no longer hold the clock.
  for (size_t i = 0; i < left.size(); ++i) release_clock();
}

void Scheduler::enqueue(std::shared_ptr<Agent> agent) {
  hold_clock();
  if (!push(std::move(agent))) release_clock();
}

bool Scheduler::push(std::shared_ptr<Agent> agent) {
  bool wake;
  {
    std::lock_guard lock(mutex_);
    if (stopping_) return false;
    ready_.push_back(std::move(agent));
    ready_count_.store(ready_.size(), std::memory_order_release);
    wake = sleeping_ > 0;
  }
  if (wake) ready_cv_.notify_one();
  return true;
}

void Scheduler::work() {
  using Steady = std::chrono::steady_clock;
  for (;;) {
    std::shared_ptr<Agent> agent;
    // Poll briefly before sleeping: a reply often arrives within microseconds.
    auto spin_until = Steady::now() + options_.spin;
    while (ready_count_.load(std::memory_order_acquire) == 0 && Steady::now() < spin_until) {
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
      if (!again) {
        agent.reset();
        release_clock();  // may move virtual time and fire timers on this thread
        break;
      }
      if (ready_count_.load(std::memory_order_acquire) != 0) {
        if (!push(std::move(agent))) release_clock();
        break;
      }
    }
  }
}

void Scheduler::add_timer(Clock::time_point deadline, std::weak_ptr<Agent> agent,
                          std::uint64_t token) {
  clock_->call_at(deadline, this, [agent = std::move(agent), token] {
    if (auto a = agent.lock()) a->timer_fired(token);
  });
}

}  // namespace coral::platform
