#pragma once
/// \file
/// The showcase of `coral web --showcase`: the mission of SPEC §6 (mission.h) over and over, with
/// all of its parts — the broker and the robot agents talking FIPA-ACL through the DF, the
/// simulated robots, the camera over UDP — on the real-time clock. Each run is a fresh Mission
/// (a fresh platform: the configuration's on_platform_start / on_platform_end attach and detach a
/// dashboard); the next run starts with the next seed, success or not.

#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <thread>

#include "robots/agents/mission.h"

namespace coral::robots::agents {

/// Runs missions one after the other on a thread of its own until destroyed.
class Showcase {
 public:
  /// Starts at once; `config` is the template of every run (its seed grows by one per run). Throws
  /// core::Error for a configuration no mission accepts.
  Showcase(policy::TeamPolicy landmarks, policy::TeamPolicy stations, MissionConfig config);
  /// Cancels the running mission and waits for it to end.
  ~Showcase();
  Showcase(const Showcase&) = delete;
  Showcase& operator=(const Showcase&) = delete;

  /// Missions that have ended so far, and how many of them succeeded (thread-safe).
  int runs() const;
  int successes() const;

 private:
  void loop();

  policy::TeamPolicy landmarks_, stations_;
  MissionConfig config_;
  mutable std::mutex mutex_;
  bool stopping_ = false;
  Mission* current_ = nullptr;
  int runs_ = 0, successes_ = 0;
  std::thread thread_;
};

}  // namespace coral::robots::agents
