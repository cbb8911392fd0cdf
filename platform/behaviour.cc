#include "platform/behaviour.h"

#include "platform/agent.h"
#include "platform/composite_behaviour.h"

namespace coral::platform {

void Behaviour::block() {
  runnable_ = false;
  timer_token_ = 0;
}

Clock::time_point Behaviour::now() const { return agent_->clock().now(); }

void Behaviour::block(Clock::duration timeout) { block_until(now() + timeout); }

void Behaviour::block_until(Clock::time_point deadline) {
  runnable_ = false;
  // Re-blocking until the same deadline (e.g. after a message that did not end the wait)
  // keeps the timer already queued instead of adding another.
  if (timer_token_ != 0 && timer_deadline_ == deadline) return;
  timer_deadline_ = deadline;
  timer_token_ = agent_->schedule_timer(this, deadline);
}

void Behaviour::restart() { set_runnable_upwards(); }

void Behaviour::set_runnable_upwards() {
  for (Behaviour* b = this; b != nullptr; b = b->parent_) {
    if (b->runnable_) break;
    b->runnable_ = true;
  }
}

void Behaviour::restart_all() { runnable_ = true; }

void Behaviour::run_action() {
  if (!started_) {
    started_ = true;
    on_start();
  }
  action();
}

void TickerBehaviour::on_start() { next_ = now() + period_; }

void TickerBehaviour::action() {
  const auto t = now();
  if (t >= next_) {
    ++ticks_;
    on_tick();
    // Keep the schedule (no drift); skip missed ticks rather than bursting.
    next_ += period_;
    if (next_ <= t) next_ = t + period_;
  }
  if (!stopped_) block_until(next_);
}

void TickerBehaviour::reset() {
  Behaviour::reset();
  ticks_ = 0;
  stopped_ = false;
}

void WakerBehaviour::on_start() { wake_at_ = now() + delay_; }

void WakerBehaviour::action() {
  if (now() >= wake_at_) {
    woken_ = true;
    on_wake();
  } else {
    block_until(wake_at_);
  }
}

void WakerBehaviour::reset() {
  Behaviour::reset();
  woken_ = false;
}

}  // namespace coral::platform
