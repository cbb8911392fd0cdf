#pragma once
/// \file
/// The robots' time is the platform's: links, the simulator and the camera read the platform
/// clock (platform/clock.h) through this `sim::Clock`, so a robot agent's timed steps, the
/// simulated robots and the camera frames share one time — real, scaled or virtual.

#include "platform/clock.h"
#include "robots/sim/clock.h"

namespace coral::robots::agents {

/// `sim::Clock` view of a platform clock (which must outlive it).
class PlatformSimClock : public sim::Clock {
 public:
  explicit PlatformSimClock(platform::Clock& clock) : clock_(clock) {}
  sim::SimTime now() const override { return clock_.now().time_since_epoch(); }
  /// Real or scaled time: sleeps the calling thread (never an agent's: agents wait with timed
  /// behaviours). Virtual time: returns at once — only the platform's timers move virtual time,
  /// and a thread that waited here while holding it would wait forever.
  void sleep_until(sim::SimTime t) override;
  platform::Clock& platform_clock() const { return clock_; }

 private:
  platform::Clock& clock_;
};

}  // namespace coral::robots::agents
