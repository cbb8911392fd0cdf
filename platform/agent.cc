#include "platform/agent.h"

#include <algorithm>
#include <typeinfo>

#include <spdlog/spdlog.h>

#include "core/error.h"
#include "platform/composite_behaviour.h"
#include "platform/container.h"
#include "platform/platform.h"
#include "platform/scheduler.h"

namespace coral::platform {
namespace {

constexpr int kIdle = 0;
constexpr int kScheduled = 1;
constexpr int kDirty = 2;

}  // namespace

const char* to_string(AgentState state) {
  switch (state) {
    case AgentState::kInitiated:
      return "initiated";
    case AgentState::kActive:
      return "active";
    case AgentState::kSuspended:
      return "suspended";
    case AgentState::kWaiting:
      return "waiting";
    case AgentState::kDeleted:
      return "deleted";
  }
  return "unknown";
}

Agent::Agent() = default;
Agent::~Agent() = default;

void Agent::bind(Platform* platform, Container* container, Scheduler* scheduler, acl::AgentId aid) {
  platform_ = platform;
  container_ = container;
  scheduler_ = scheduler;
  aid_ = std::move(aid);
}

Behaviour* Agent::add_behaviour(std::unique_ptr<Behaviour> behaviour) {
  core::require(behaviour != nullptr, "add_behaviour was given a null behaviour");
  behaviour->attach(this);
  behaviours_.push_back(std::move(behaviour));
  return behaviours_.back().get();
}

void Agent::remove_behaviour(Behaviour* behaviour) { to_remove_.push_back(behaviour); }

void Agent::send(acl::AclMessage message) {
  if (!message.sender) message.sender = aid_;
  platform_->send(std::move(message));
}

std::optional<acl::AclMessage> Agent::receive(const acl::MessageTemplate& tpl) {
  std::lock_guard lock(mutex_);
  for (auto it = inbox_.begin(); it != inbox_.end(); ++it) {
    if (tpl.match(*it)) {
      acl::AclMessage message = std::move(*it);
      inbox_.erase(it);
      return message;
    }
  }
  return std::nullopt;
}

std::string Agent::new_conversation_id() {
  return local_name() + "-C" + std::to_string(++conversation_counter_);
}

void Agent::do_delete() {
  {
    std::lock_guard lock(mutex_);
    delete_requested_ = true;
  }
  wake();
}

void Agent::do_suspend() {
  {
    std::lock_guard lock(mutex_);
    suspend_requested_ = true;
  }
  wake();
}

void Agent::do_activate() {
  {
    std::lock_guard lock(mutex_);
    suspend_requested_ = false;
  }
  wake();
}

void Agent::post(std::function<void()> task) {
  {
    std::lock_guard lock(mutex_);
    posted_.push_back(std::move(task));
  }
  wake();
}

void Agent::deliver(acl::AclMessage message) {
  {
    std::lock_guard lock(mutex_);
    inbox_.push_back(std::move(message));
    ++arrivals_;
  }
  wake();
}

size_t Agent::queue_size() const {
  std::lock_guard lock(mutex_);
  return inbox_.size();
}

bool Agent::wait_for_state(AgentState wanted, std::chrono::milliseconds timeout) const {
  std::unique_lock lock(mutex_);
  return state_cv_.wait_for(lock, timeout, [&] { return state() == wanted; });
}

void Agent::set_state(AgentState state) {
  if (state_.load(std::memory_order_relaxed) == state) return;
  {
    std::lock_guard lock(mutex_);
    state_.store(state, std::memory_order_release);
  }
  state_cv_.notify_all();
}

Clock& Agent::clock() const { return scheduler_->clock(); }

std::uint64_t Agent::schedule_timer(Behaviour* behaviour, Clock::time_point deadline) {
  std::uint64_t token = ++next_timer_token_;
  timers_[token] = behaviour;
  scheduler_->add_timer(deadline, weak_from_this(), token);
  return token;
}

void Agent::timer_fired(std::uint64_t token) {
  {
    std::lock_guard lock(mutex_);
    fired_timers_.push_back(token);
  }
  wake();
}

void Agent::wake() {
  if (scheduler_ == nullptr) return;
  int s = schedule_state_.load();
  for (;;) {
    if (s == kIdle) {
      if (schedule_state_.compare_exchange_weak(s, kScheduled)) {
        scheduler_->enqueue(shared_from_this());
        return;
      }
    } else if (s == kScheduled) {
      if (schedule_state_.compare_exchange_weak(s, kDirty)) return;
    } else {
      return;
    }
  }
}

bool Agent::run_step() {
  schedule_state_.store(kScheduled);
  if (state() == AgentState::kDeleted) return false;
  bool deleting, suspending;
  {
    std::lock_guard lock(mutex_);
    deleting = delete_requested_;
    suspending = suspend_requested_;
  }
  if (deleting) {
    finish_deletion();
    return false;
  }
  if (!set_up_) {
    set_up_ = true;
    set_state(AgentState::kActive);
    try {
      setup();
    } catch (const std::exception& e) {
      spdlog::error("agent {}: setup failed: {}", aid_.name, e.what());
      finish_deletion();
      return false;
    }
  }
  bool more = false;
  if (suspending) {
    set_state(AgentState::kSuspended);
  } else {
    process_events();
    more = run_behaviours();
    set_state(more ? AgentState::kActive : AgentState::kWaiting);
  }
  if (more) return true;
  int expected = kScheduled;
  if (schedule_state_.compare_exchange_strong(expected, kIdle)) return false;
  return true;  // Woken while running: look again.
}

void Agent::process_events() {
  std::vector<std::uint64_t> fired;
  std::vector<std::function<void()>> tasks;
  bool new_messages;
  {
    std::lock_guard lock(mutex_);
    fired.swap(fired_timers_);
    tasks.swap(posted_);
    new_messages = arrivals_ != seen_arrivals_;
    seen_arrivals_ = arrivals_;
  }
  for (std::uint64_t token : fired) {
    auto it = timers_.find(token);
    if (it == timers_.end()) continue;
    Behaviour* behaviour = it->second;
    timers_.erase(it);
    if (behaviour->timer_token_ != token) continue;  // stale: re-blocked or unblocked since
    behaviour->timer_token_ = 0;
    if (!behaviour->is_runnable()) behaviour->restart();
  }
  for (auto& task : tasks) {
    try {
      task();
    } catch (const std::exception& e) {
      spdlog::error("agent {}: posted task failed: {}", aid_.name, e.what());
    }
  }
  if (new_messages) {
    for (auto& behaviour : behaviours_) {
      if (!behaviour->is_runnable()) behaviour->restart_all();
    }
  }
}

bool Agent::run_behaviours() {
  // One pass over the behaviours that were there at the start (new ones run next step).
  size_t count = behaviours_.size();
  bool removed = false;
  for (size_t i = 0; i < count; ++i) {
    Behaviour* behaviour = behaviours_[i].get();
    if (!behaviour->is_runnable()) continue;
    bool finished;
    const auto bound = scheduler_->options().slow_step;
    const auto started =
        bound.count() ? std::chrono::steady_clock::now() : std::chrono::steady_clock::time_point{};
    try {
      behaviour->run_action();
      finished = behaviour->done();
      if (finished) behaviour->on_end();
    } catch (const std::exception& e) {
      spdlog::error("agent {}: a behaviour failed and was removed: {}", aid_.name, e.what());
      finished = true;
    }
    if (bound.count()) report_slow_step(*behaviour, std::chrono::steady_clock::now() - started);
    if (finished) {
      to_remove_.push_back(behaviour);
    }
  }
  if (!to_remove_.empty()) {
    removed = true;
    for (Behaviour* gone : to_remove_) {
      std::erase_if(timers_, [&](const auto& entry) {
        for (Behaviour* b = entry.second; b != nullptr; b = static_cast<Behaviour*>(b->parent())) {
          if (b == gone) return true;
        }
        return false;
      });
      std::erase_if(behaviours_, [&](const auto& b) { return b.get() == gone; });
    }
    to_remove_.clear();
  }
  (void)removed;
  bool delete_now;
  {
    std::lock_guard lock(mutex_);
    delete_now = delete_requested_ || suspend_requested_;
  }
  if (delete_now) return true;
  return std::any_of(behaviours_.begin(), behaviours_.end(),
                     [](const auto& b) { return b->is_runnable(); });
}

void Agent::report_slow_step(const Behaviour& behaviour, std::chrono::nanoseconds took) {
  const auto bound = scheduler_->options().slow_step;
  if (took <= bound) return;
  scheduler_->count_slow_step();
  slow_steps_.fetch_add(1, std::memory_order_relaxed);
  spdlog::warn(
      "agent {}: a behaviour ({}) ran {:.1f} ms in one step, over the bound of {:.1f} ms: a "
      "behaviour must not sleep or block its worker; wait with block(timeout) instead",
      aid_.name, typeid(behaviour).name(), std::chrono::duration<double, std::milli>(took).count(),
      std::chrono::duration<double, std::milli>(bound).count());
}

void Agent::finish_deletion() {
  behaviours_.clear();
  timers_.clear();
  try {
    take_down();
  } catch (const std::exception& e) {
    spdlog::error("agent {}: take_down failed: {}", aid_.name, e.what());
  }
  {
    std::lock_guard lock(mutex_);
    inbox_.clear();
    posted_.clear();
  }
  container_->agent_deleted(*this);
  set_state(AgentState::kDeleted);
}

}  // namespace coral::platform
