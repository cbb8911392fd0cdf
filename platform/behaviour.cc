#include "platform/behaviour.h"

#include "platform/agent.h"
#include "platform/composite_behaviour.h"

namespace coral::platform {

void Behaviour::block() {
  runnable_ = false;
  timer_token_ = 0;
}

void Behaviour::block(Clock::duration timeout) { block_until(Clock::now() + timeout); }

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

void TickerBehaviour::on_start() { next_ = Clock::now() + period_; }

void TickerBehaviour::action() {
  auto now = Clock::now();
  if (now >= next_) {
    ++ticks_;
    on_tick();
    // Keep the schedule (no drift); skip missed ticks rather than bursting.
    next_ += period_;
    if (next_ <= now) next_ = now + period_;
  }
  if (!stopped_) block_until(next_);
}

void TickerBehaviour::reset() {
  Behaviour::reset();
  ticks_ = 0;
  stopped_ = false;
}

void WakerBehaviour::on_start() { wake_at_ = Clock::now() + delay_; }

void WakerBehaviour::action() {
  if (Clock::now() >= wake_at_) {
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
