#pragma once
/// \file
/// Agent: identity, life cycle (initiated → active ⇄ suspended/waiting → deleted), behaviours
/// and a message queue with template-matching receive. Subclass it and override setup() and
/// take_down(), as in JADE. All of an agent's code runs on one worker at a time, so behaviours
/// need no locks; other threads reach it only through thread-safe entry points (deliver, post,
/// do_delete, suspend/resume) that queue an event and wake it.

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "acl/acl_message.h"
#include "acl/message_template.h"
#include "platform/behaviour.h"

namespace coral::platform {

class Container;
class Platform;
class Scheduler;

/// Life-cycle states (FIPA SC00023 AMS states; transit is unused in one process).
enum class AgentState { kInitiated, kActive, kSuspended, kWaiting, kDeleted };

/// The FIPA name of a state: "initiated", "active", "suspended", "waiting", "deleted".
const char* to_string(AgentState state);

/// Base class of every agent.
class Agent : public std::enable_shared_from_this<Agent> {
 public:
  Agent();
  virtual ~Agent();
  Agent(const Agent&) = delete;
  Agent& operator=(const Agent&) = delete;

  /// The agent's identifier (name@platform with the platform's addresses).
  const acl::AgentId& aid() const { return aid_; }
  /// The local part of the name.
  std::string local_name() const { return std::string(aid_.local_name()); }
  /// Current life-cycle state (thread-safe).
  AgentState state() const { return state_.load(std::memory_order_acquire); }
  /// The platform (valid once the agent is started).
  Platform& platform() const { return *platform_; }
  /// The container that runs this agent.
  Container& container() const { return *container_; }
  /// The platform's clock (valid once the agent is started).
  Clock& clock() const;

  // ---- for the agent's own code (setup, behaviours, take_down) ----

  /// Adds a behaviour; the agent owns it. Returns it.
  Behaviour* add_behaviour(std::unique_ptr<Behaviour> behaviour);
  /// Removes (and destroys) a behaviour of this agent after its current step.
  void remove_behaviour(Behaviour* behaviour);
  /// Sends a message; sets the sender to this agent when it has none.
  void send(acl::AclMessage message);
  /// Takes the first queued message that matches `tpl` (nullopt when there is none).
  std::optional<acl::AclMessage> receive(const acl::MessageTemplate& tpl = {});
  /// A conversation-id unique on this platform ("<name>-C<n>").
  std::string new_conversation_id();
  /// Number of behaviours still running.
  size_t behaviour_count() const { return behaviours_.size(); }

  // ---- thread-safe, from anywhere ----

  /// Ends the agent: its behaviours stop, take_down() runs, it leaves the platform.
  void do_delete();
  /// Suspends the agent: it keeps receiving messages but runs nothing until resumed.
  void do_suspend();
  /// Resumes a suspended agent.
  void do_activate();
  /// The platform's life-cycle orders (AMS kill-agent and modify, Platform::kill_agent …):
  /// do_delete(), do_suspend(), do_activate(). An agent that stands in for one hosted
  /// elsewhere overrides them to pass the order on.
  virtual void kill() { do_delete(); }
  virtual void suspend() { do_suspend(); }
  virtual void resume() { do_activate(); }
  /// Runs `task` on the agent's thread, soon.
  void post(std::function<void()> task);
  /// Puts a message into the queue and wakes the agent (the MTS calls this).
  void deliver(acl::AclMessage message);
  /// Messages waiting in the queue.
  size_t queue_size() const;
  /// Waits up to `timeout` for the agent to reach `state`; true if it did.
  bool wait_for_state(AgentState state, std::chrono::milliseconds timeout) const;
  /// This agent's behaviour steps that ran longer than the scheduler's slow_step bound.
  std::uint64_t slow_steps() const { return slow_steps_.load(std::memory_order_relaxed); }

 protected:
  /// Called once, on the agent's thread, when it starts.
  virtual void setup() {}
  /// Called once, on the agent's thread, when it is deleted.
  virtual void take_down() {}

 private:
  friend class Behaviour;
  friend class Container;
  friend class Scheduler;

  // Called by the container when the agent starts (before the first step).
  void bind(Platform* platform, Container* container, Scheduler* scheduler, acl::AgentId aid);
  // Registers a timer for `behaviour`; returns its token.
  std::uint64_t schedule_timer(Behaviour* behaviour, Clock::time_point deadline);
  // The timer thread reports a deadline.
  void timer_fired(std::uint64_t token);
  // Marks the agent ready and queues it unless it is already queued or running.
  void wake();
  // One scheduling step on a worker; true when the agent should run again.
  bool run_step();
  void process_events();
  bool run_behaviours();
  void report_slow_step(const Behaviour& behaviour, std::chrono::nanoseconds took);
  void finish_deletion();
  void set_state(AgentState state);

  acl::AgentId aid_;
  Platform* platform_ = nullptr;
  Container* container_ = nullptr;
  Scheduler* scheduler_ = nullptr;

  // Agent-thread state.
  std::vector<std::unique_ptr<Behaviour>> behaviours_;
  std::vector<Behaviour*> to_remove_;
  std::unordered_map<std::uint64_t, Behaviour*> timers_;
  std::uint64_t next_timer_token_ = 0;
  std::uint64_t conversation_counter_ = 0;
  std::uint64_t seen_arrivals_ = 0;
  bool set_up_ = false;

  // Shared state (guarded by mutex_).
  mutable std::mutex mutex_;
  std::deque<acl::AclMessage> inbox_;
  std::vector<std::uint64_t> fired_timers_;
  std::vector<std::function<void()>> posted_;
  std::uint64_t arrivals_ = 0;
  bool delete_requested_ = false;
  bool suspend_requested_ = false;
  mutable std::condition_variable state_cv_;

  std::atomic<AgentState> state_{AgentState::kInitiated};
  // kIdle / kScheduled / kDirty: see wake() and run_step().
  std::atomic<int> schedule_state_{0};
  std::atomic<std::uint64_t> slow_steps_{0};
};

}  // namespace coral::platform
