#pragma once
/// \file
/// The showcase scene of `coral web --showcase` and of the dashboard's browser test: NOT the
/// mission of SPEC §6 (that is `coral demo`), but a small live scene that exercises every view
/// of the dashboard with real parts. A dispatcher agent in the main container finds robot agents
/// through the DF (service type "showcase-robot"), each in its own container, and sends one a
/// fipa-request "(go-to goal-N)" at a time; the robot answers agree, drives to the goal, answers
/// inform "(done goal-N)" and drives home, where it circles while idle. Frames of the arena are
/// handed to a callback a few times a second.

#include <chrono>
#include <condition_variable>
#include <functional>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

#include "platform/platform.h"
#include "web/arena_snapshot.h"

namespace coral::web {

/// Settings of the showcase scene.
struct ShowcaseOptions {
  /// Robot agents (each in its own container).
  int robots = 3;
  /// Time between arena frames and robot moves.
  std::chrono::milliseconds frame_period{200};
  /// Time between the dispatcher's requests.
  std::chrono::milliseconds request_period{1200};
  /// Distance a robot drives per frame, in arena units.
  double speed = 12;
};

class ShowcaseRobotAgent;

/// The running scene; stops on destruction (before the platform goes).
class ShowcaseScene {
 public:
  /// Starts the agents on `platform` and a thread that calls `publish` with each frame.
  ShowcaseScene(platform::Platform& platform, std::function<void(const ArenaSnapshot&)> publish,
                ShowcaseOptions options = {});
  /// Stops the frame thread and deletes the scene's agents.
  ~ShowcaseScene();
  ShowcaseScene(const ShowcaseScene&) = delete;
  ShowcaseScene& operator=(const ShowcaseScene&) = delete;

  /// The current frame.
  ArenaSnapshot snapshot() const;

 private:
  platform::Platform& platform_;
  ShowcaseOptions options_;
  std::vector<ArenaGoal> goals_;
  std::vector<std::shared_ptr<ShowcaseRobotAgent>> robots_;
  std::vector<std::string> agent_names_;
  std::function<void(const ArenaSnapshot&)> publish_;
  std::mutex mutex_;
  std::condition_variable wake_;
  bool stopping_ = false;
  std::thread frames_;
};

}  // namespace coral::web
