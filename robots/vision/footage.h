#pragma once
/// \file
/// Rendered camera footage of the simulated robots, with known answers: the arena floor (grid,
/// border tape, four ArUco markers DICT_4X4_50 at known positions) seen through a CameraModel,
/// each robot's LED as a glowing disc in its colour, and what makes a real camera hard —
/// motion blur over the exposure, defocus, sensor noise, lighting and exposure that drift and
/// jump, and a hand that reaches in over the robots and hides them.
///
/// The LED centres lie on the plane z = led_height (default 0: the plane of the markers), the
/// plane calibration() maps. A frame's time is the middle of its exposure, so the blur is
/// centred on the true position. A robot whose LED centre is under the hand is occluded: the
/// truth says not detected, and the tracker must say so too.

#include <cstdint>
#include <vector>

#include <opencv2/core.hpp>

#include "robots/sim/robot_simulator.h"
#include "robots/vision/calibration.h"
#include "robots/vision/camera_model.h"
#include "robots/vision/led_color.h"

namespace coral::robots::vision {

/// What makes the footage hard.
struct FootageNoise {
  double pixel_stddev = 0;     ///< sensor noise, grey levels per channel
  double defocus = 0;          ///< Gaussian blur σ, pixels (0: sharp)
  double exposure_time = 0;    ///< seconds of motion blur (0: none)
  double light_amplitude = 0;  ///< relative drift of the ambient light and the exposure
  bool light_jumps = false;    ///< the lights also switch between two levels every few seconds
  bool hand = false;           ///< a hand reaches in over one robot after another

  static FootageNoise none() { return {}; }
  /// A lab camera: light noise, 1/60 s exposure, ±12 % light, the hand.
  static FootageNoise low();
  /// A poor one: strong noise, defocus, 1/30 s exposure, ±30 % light that also jumps, the hand.
  static FootageNoise high();
};

struct SceneConfig {
  CameraPose pose;
  cv::Size size{640, 480};
  FootageNoise noise;
  std::vector<LedColor> colors;  ///< robot k's LED
  double led_height = 0;         ///< the plane of the LED centres
  double led_radius = 5;         ///< arena units: the glowing ball
  std::uint64_t seed = 0;
};

/// The ArUco layout of the rendered arena: ids 0–3 at the corners, just outside the arena.
std::vector<MarkerPosition> rendered_marker_layout();

class FootageRenderer {
 public:
  explicit FootageRenderer(SceneConfig config);

  /// Renders the scene at `time` seconds with the robots in `robots` (position and velocity,
  /// robot k in colour k) into `frame` (8-bit BGR, reallocated only if its size differs);
  /// `visible[k]` says whether robot k's LED centre is in view and not under the hand.
  void render(double time, const std::vector<sim::RobotState>& robots, cv::Mat& frame,
              std::vector<bool>& visible);

  /// The calibration of this camera: the homography of the LED plane, the lens, the markers.
  Calibration calibration() const;
  const CameraModel& camera() const { return camera_; }
  const SceneConfig& config() const { return config_; }

 private:
  struct HandShape;
  HandShape hand_at(double time, const std::vector<sim::RobotState>& robots) const;
  void add_led(cv::Mat& light, cv::Point2d centre, double radius_pixels, const LedColor& color,
               double weight, double exposure) const;

  SceneConfig config_;
  CameraModel camera_;
  cv::Mat background_;  ///< the lit floor, CV_32FC3
  cv::Mat light_;       ///< the frame being composed, CV_32FC3
  cv::Mat noise_;
  cv::RNG rng_;
};

}  // namespace coral::robots::vision
