#include "robots/vision/vision_camera.h"

#include <cmath>

#include "core/error.h"

namespace coral::robots::vision {

namespace {

TrackerConfig tracker_config(const SceneConfig& scene) {
  TrackerConfig c;
  c.colors = scene.colors;
  return c;
}

}  // namespace

VisionCamera::VisionCamera(sim::RobotSimulator& simulator, SceneConfig scene,
                           sim::SimTime frame_interval, std::shared_ptr<VisionScore> shared_score)
    : simulator_(simulator),
      renderer_(scene),
      tracker_(renderer_.calibration(), tracker_config(scene)),
      frame_interval_(frame_interval),
      shared_score_(std::move(shared_score)) {
  core::require(frame_interval.count() > 0, "vision camera: the frame interval must be positive");
  core::require(simulator.robot_count() <= static_cast<int>(scene.colors.size()),
                "vision camera: " + std::to_string(simulator.robot_count()) + " robots but " +
                    std::to_string(scene.colors.size()) + " LED colours");
}

std::vector<camera::CameraFrame> VisionCamera::run_until(sim::SimTime t) {
  std::vector<camera::CameraFrame> frames;
  while (next_capture_ <= t) {
    const sim::SimTime at = next_capture_;
    next_capture_ += frame_interval_;
    simulator_.advance_to(at);
    states_.resize(static_cast<std::size_t>(simulator_.robot_count()));
    for (int k = 0; k < simulator_.robot_count(); ++k)
      states_[static_cast<std::size_t>(k)] = simulator_.state(k);
    renderer_.render(sim::seconds(at), states_, frame_, visible_);
    const auto& robots = tracker_.track(frame_, sim::seconds(at));
    frames.push_back(tracker_.camera_frame(++sequence_, at.count()));
    std::lock_guard lock(mutex_);
    for (std::size_t k = 0; k < states_.size(); ++k) {
      const bool visible = visible_[k];
      const TrackedRobot& r = robots[k];
      if (!visible) ++score_.hidden;
      if (r.detected && !visible) ++score_.false_fixes;
      if (!r.detected && visible) ++score_.missed;
      if (r.detected) {
        const double e = std::hypot(r.x - states_[k].position.x, r.y - states_[k].position.y);
        ++score_.fixes;
        score_.total_error += e;
        score_.max_error = std::max(score_.max_error, e);
      }
    }
    if (shared_score_) *shared_score_ = score_;
  }
  return frames;
}

VisionScore VisionCamera::score() const {
  std::lock_guard lock(mutex_);
  return score_;
}

}  // namespace coral::robots::vision
