#pragma once
/// \file
/// A virtual clock for several threads (robot agents, the camera) that must share one simulated
/// time and still run faster than real time: time stands still while any *driver* thread is
/// awake, and jumps to the earliest pending deadline once every driver and every *follower* is
/// asleep on the clock. Drivers are the robot agents while they drive (they join and leave);
/// followers (the camera) wake at their deadlines but never make time move on their own — so
/// with no driver active the clock stops and nothing spins. Threads are told apart by their id.

#include <condition_variable>
#include <map>
#include <mutex>
#include <set>
#include <thread>

#include "robots/sim/clock.h"

namespace coral::robots::agents {

/// The lock-step clock (thread-safe).
class LockstepClock : public sim::Clock {
 public:
  sim::SimTime now() const override;
  /// Sleeps until `t`: time moves there once every registered thread sleeps. A thread that is
  /// neither driver nor follower just waits for time to pass.
  void sleep_until(sim::SimTime t) override;
  /// The calling thread becomes a driver (idempotent).
  void join();
  /// The calling thread stops being a driver (idempotent).
  void leave();
  /// The calling thread becomes a follower.
  void follow();
  /// The calling thread is no longer a follower.
  void unfollow();
  /// Releases every sleeper and makes later sleeps return at once (time jumps to their deadline).
  void shutdown();
  /// Drivers now.
  int drivers() const;

 private:
  void maybe_advance_locked();

  mutable std::mutex mutex_;
  std::condition_variable moved_;
  sim::SimTime now_{0};
  std::set<std::thread::id> drivers_, followers_;
  std::map<std::thread::id, sim::SimTime> sleeping_;  // registered sleepers and their deadlines
  bool shut_down_ = false;
};

}  // namespace coral::robots::agents
