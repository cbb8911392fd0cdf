#pragma once
// Test helpers: agents built from lambdas and a latch to wait on with a timeout.

#include <chrono>
#include <condition_variable>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

#include "platform/agent.h"
#include "platform/platform.h"

namespace coral::platform::testing {

/// Polls `condition` (every 5 ms) until it holds or `timeout` passes; for states that have no
/// event to wait on (a counter of another thread, a remote container's view). A deadline, never a
/// sleep as synchronization.
inline bool eventually(const std::function<bool()>& condition,
                       std::chrono::milliseconds timeout = std::chrono::seconds(10)) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (!condition()) {
    if (std::chrono::steady_clock::now() > deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return true;
}

/// Options of a test platform: its name, worker threads and addresses (real time).
inline PlatformOptions options(std::string name, size_t threads,
                               std::vector<std::string> addresses = {}) {
  PlatformOptions o;
  o.name = std::move(name);
  o.scheduler.threads = threads;
  o.addresses = std::move(addresses);
  return o;
}

/// Counts events and lets a test wait (with a timeout, never a sleep) until enough happened.
class Counter {
 public:
  // Notifies under the lock, so a waiter that returns may destroy the counter at once.
  void add(int n = 1) {
    std::lock_guard lock(mutex_);
    count_ += n;
    cv_.notify_all();
  }
  int value() const {
    std::lock_guard lock(mutex_);
    return count_;
  }
  bool wait_for(int at_least, std::chrono::milliseconds timeout = std::chrono::seconds(10)) const {
    std::unique_lock lock(mutex_);
    return cv_.wait_for(lock, timeout, [&] { return count_ >= at_least; });
  }

 private:
  mutable std::mutex mutex_;
  mutable std::condition_variable cv_;
  int count_ = 0;
};

/// Keeps messages that a test agent received, thread-safe.
class Inbox {
 public:
  void push(acl::AclMessage m) {
    std::lock_guard lock(mutex_);
    messages_.push_back(std::move(m));
    cv_.notify_all();
  }
  bool wait_for(size_t count, std::chrono::milliseconds timeout = std::chrono::seconds(10)) const {
    std::unique_lock lock(mutex_);
    return cv_.wait_for(lock, timeout, [&] { return messages_.size() >= count; });
  }
  std::vector<acl::AclMessage> messages() const {
    std::lock_guard lock(mutex_);
    return messages_;
  }

 private:
  mutable std::mutex mutex_;
  mutable std::condition_variable cv_;
  std::vector<acl::AclMessage> messages_;
};

/// An agent whose setup() is a function.
class LambdaAgent : public Agent {
 public:
  explicit LambdaAgent(std::function<void(Agent&)> on_setup,
                       std::function<void(Agent&)> on_take_down = {})
      : on_setup_(std::move(on_setup)), on_take_down_(std::move(on_take_down)) {}

 protected:
  void setup() override {
    if (on_setup_) on_setup_(*this);
  }
  void take_down() override {
    if (on_take_down_) on_take_down_(*this);
  }

 private:
  std::function<void(Agent&)> on_setup_, on_take_down_;
};

/// An agent that puts every message it receives into `inbox`.
inline std::function<void(Agent&)> collect_into(Inbox& inbox) {
  return [&inbox](Agent& agent) {
    agent.add_behaviour(std::make_unique<LambdaCyclic>([&inbox, &agent](Behaviour& self) {
      while (auto m = agent.receive()) inbox.push(std::move(*m));
      self.block();
    }));
  };
}

}  // namespace coral::platform::testing
