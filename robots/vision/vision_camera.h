#pragma once
/// \file
/// The camera PC in the loop of a simulated mission (`coral demo --camera vision`): at every
/// capture time it renders the simulator's robots as the camera would see them (footage.h),
/// runs the tracker on the picture (led_tracker.h) and hands on the tracker's frame — the
/// positions the robot agents then steer by are what the tracker found, with its errors and its
/// not-detected robots. Frames are delivered at their capture time (no extra latency).
/// It also keeps score against the truth it rendered.

#include <cstdint>
#include <memory>
#include <mutex>
#include <vector>

#include "robots/camera/frame_source.h"
#include "robots/sim/robot_simulator.h"
#include "robots/vision/footage.h"
#include "robots/vision/led_tracker.h"

namespace coral::robots::vision {

/// How well the tracker did in a mission.
struct VisionScore {
  std::size_t fixes = 0;                  ///< robot-frames detected
  std::size_t missed = 0;                 ///< visible robot-frames reported not detected
  std::size_t hidden = 0;                 ///< robot-frames under the hand (truth: not visible)
  std::size_t false_fixes = 0;            ///< hidden robot-frames reported detected
  double total_error = 0, max_error = 0;  ///< arena units, over the fixes
  double mean_error() const { return fixes ? total_error / static_cast<double>(fixes) : 0.0; }
};

class VisionCamera : public camera::FrameSource {
 public:
  /// `scene.colors` are the robots' LEDs (the tracker looks for the same ones).
  /// `shared_score`, when given, is kept up to date with score() (read it once the mission's
  /// threads have ended).
  VisionCamera(sim::RobotSimulator& simulator, SceneConfig scene,
               sim::SimTime frame_interval = sim::milliseconds(1000.0 / 30.0),
               std::shared_ptr<VisionScore> shared_score = nullptr);
  std::vector<camera::CameraFrame> run_until(sim::SimTime t) override;
  sim::SimTime next_capture() const override { return next_capture_; }
  std::uint32_t captured() const override { return sequence_; }
  std::uint32_t dropped() const override { return 0; }
  /// The tracker's score so far (thread-safe with run_until).
  VisionScore score() const;

 private:
  sim::RobotSimulator& simulator_;
  FootageRenderer renderer_;
  LedTracker tracker_;
  sim::SimTime frame_interval_;
  sim::SimTime next_capture_{0};
  std::uint32_t sequence_ = 0;
  std::vector<sim::RobotState> states_;
  std::vector<bool> visible_;
  cv::Mat frame_;
  mutable std::mutex mutex_;
  VisionScore score_;
  std::shared_ptr<VisionScore> shared_score_;
};

}  // namespace coral::robots::vision
