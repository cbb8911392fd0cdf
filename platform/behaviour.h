#pragma once
/// \file
/// Behaviours: the units of work an agent runs, with JADE's vocabulary (action / done /
/// on_start / on_end, block / restart). A behaviour never blocks its thread: it calls block()
/// and returns; the scheduler runs it again when a message arrives, its timer fires or
/// something restarts it. So an agent that waits costs no CPU.

#include <chrono>
#include <cstdint>
#include <functional>

#include "platform/clock.h"

namespace coral::platform {

class Agent;
class CompositeBehaviour;

/// Base class of all behaviours. Only the agent's own thread touches a behaviour.
class Behaviour {
 public:
  Behaviour() = default;
  virtual ~Behaviour() = default;
  Behaviour(const Behaviour&) = delete;
  Behaviour& operator=(const Behaviour&) = delete;

  /// One step of work. Must return quickly; to wait, call block() and return.
  virtual void action() = 0;
  /// True once the behaviour has finished; it is then removed (after on_end()).
  virtual bool done() = 0;
  /// Called once before the first action().
  virtual void on_start() {}
  /// Called once after done() became true; the value is the FSM exit code.
  virtual int on_end() { return 0; }
  /// Makes the behaviour runnable again from scratch (used by FSM/sequential re-entry).
  virtual void reset() { started_ = false; }

  /// Stops running this behaviour until a message arrives for the agent or restart() is called.
  void block();
  /// The platform clock's time (valid once the behaviour has been added to a started agent).
  Clock::time_point now() const;
  /// Like block(), and also wakes it after `timeout` on the platform's clock.
  void block(Clock::duration timeout);
  /// Like block(), and also wakes it at `deadline`.
  void block_until(Clock::time_point deadline);
  /// Makes a blocked behaviour runnable again (and its parents).
  void restart();
  /// False while blocked.
  bool is_runnable() const { return runnable_; }

  /// The agent that runs this behaviour (valid once it has been added).
  Agent& agent() const { return *agent_; }
  /// The enclosing composite behaviour, or nullptr for a top-level one.
  CompositeBehaviour* parent() const { return parent_; }

 protected:
  /// The agent, or nullptr before the behaviour is added to one.
  Agent* attached_agent() const { return agent_; }

 private:
  friend class Agent;
  friend class CompositeBehaviour;
  // Runs on_start() the first time, then action(); used by the agent and by composites.
  void run_action();
  // Restarts this behaviour and, for composites, every descendant (on message arrival).
  virtual void restart_all();
  // Binds this behaviour (and, for composites, its children) to an agent.
  virtual void attach(Agent* agent) { agent_ = agent; }
  void set_runnable_upwards();

  Agent* agent_ = nullptr;
  CompositeBehaviour* parent_ = nullptr;
  bool runnable_ = true;
  bool started_ = false;
  // The pending timer (0 = none) and its deadline; a fired timer whose token is no longer
  // this one is stale and ignored.
  std::uint64_t timer_token_ = 0;
  Clock::time_point timer_deadline_;
};

/// Runs action() once.
class OneShotBehaviour : public Behaviour {
 public:
  bool done() override { return true; }
};

/// Runs action() forever (until the agent is deleted or the behaviour removed).
class CyclicBehaviour : public Behaviour {
 public:
  bool done() override { return false; }
};

/// Calls on_tick() every `period`, counting from when it starts; stop() ends it.
class TickerBehaviour : public Behaviour {
 public:
  explicit TickerBehaviour(Clock::duration period) : period_(period) {}
  /// Called once per period.
  virtual void on_tick() = 0;
  /// Ends the behaviour after the current tick.
  void stop() { stopped_ = true; }
  /// Ticks so far.
  std::uint64_t tick_count() const { return ticks_; }
  /// The period.
  Clock::duration period() const { return period_; }

  void on_start() override;
  void action() override;
  bool done() override { return stopped_; }
  void reset() override;

 private:
  Clock::duration period_;
  Clock::time_point next_;
  std::uint64_t ticks_ = 0;
  bool stopped_ = false;
};

/// Calls on_wake() once, `delay` after it starts.
class WakerBehaviour : public Behaviour {
 public:
  explicit WakerBehaviour(Clock::duration delay) : delay_(delay) {}
  /// Called once when the delay has passed.
  virtual void on_wake() = 0;

  void on_start() override;
  void action() override;
  bool done() override { return woken_; }
  void reset() override;

 private:
  Clock::duration delay_;
  Clock::time_point wake_at_;
  bool woken_ = false;
};

/// A one-shot behaviour from a function, for short inline work.
class LambdaOneShot : public OneShotBehaviour {
 public:
  explicit LambdaOneShot(std::function<void()> body) : body_(std::move(body)) {}
  void action() override { body_(); }

 private:
  std::function<void()> body_;
};

/// A cyclic behaviour from a function (the function calls block() to wait).
class LambdaCyclic : public CyclicBehaviour {
 public:
  explicit LambdaCyclic(std::function<void(Behaviour&)> body) : body_(std::move(body)) {}
  void action() override { body_(*this); }

 private:
  std::function<void(Behaviour&)> body_;
};

}  // namespace coral::platform
