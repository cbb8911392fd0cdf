#pragma once
/// \file
/// The camera PC's tracker (SPEC §6.3): finds each robot's LED in a BGR frame by its colour,
/// keeps its identity by colour and motion, and maps it to the arena through the calibration.
///
/// A pixel is an LED pixel of robot k when it is bright (brightest channel ≥ min_value),
/// saturated ((max − min) / max ≥ min_saturation; the floor, the markers and a hand are not) and
/// its hue is within hue_tolerance of k's LED colour. Thresholds are relative to each pixel's own
/// brightness, so exposure changes move no boundary; an LED's over-exposed core keeps its hue for
/// primary and secondary colours, and where it does not (orange, violet) the ring around it does,
/// whose centre is the same.
///
/// Each robot has a constant-velocity Kalman filter (kalman.h). A tracked robot is looked for only
/// in a window around its predicted pixel (a few σ of the prediction plus its blob's size); its
/// blob is the 8-connected component of its colour nearest the prediction, and its centre the
/// chroma-weighted centroid (undistorted, then through the homography). A robot is reported not
/// detected — never at a predicted or made-up position — when no blob is found or the blob is
/// smaller than occluded_fraction of its usual area (a hand over more than about half of it).
/// After lost_after frames without a fix the whole frame is searched at a stride, skipping blobs
/// where another robot was found in this frame, so two robots passing close keep their identities.
///
/// Buffers are sized at construction: tracking a frame allocates nothing.

#include <cstdint>
#include <vector>

#include <opencv2/core.hpp>

#include "robots/camera/frame_codec.h"
#include "robots/vision/calibration.h"
#include "robots/vision/kalman.h"
#include "robots/vision/led_color.h"

namespace coral::robots::vision {

struct TrackerConfig {
  std::vector<LedColor> colors;  ///< robot id k has colors[k]
  double hue_tolerance = 14.0;   ///< degrees either side of the LED's hue
  double min_saturation = 0.40;  ///< (max − min) / max of a pixel
  int min_value = 70;            ///< brightest channel of a pixel, 0..255
  int min_area = 6;              ///< pixels of the smallest blob taken for an LED
  /// A blob smaller than this fraction of the robot's usual area is an occluded LED.
  double occluded_fraction = 0.6;
  double search_sigmas = 5.0;       ///< the window's half-size in σ of the predicted position …
  int search_margin = 8;            ///< … plus the blob's radius and this many pixels
  int max_search_radius = 96;       ///< pixels
  int lost_after = 3;               ///< frames without a fix before the whole frame is searched
  int scan_stride = 2;              ///< step of the whole-frame search, pixels
  double heading_min_speed = 10.0;  ///< units/s: slower, the heading is kept
  KalmanConfig kalman;
};

/// One robot in one frame.
struct TrackedRobot {
  std::uint16_t id = 0;
  bool detected = false;
  double x = 0, y = 0;     ///< arena units (only when detected)
  double vx = 0, vy = 0;   ///< units/s (only when detected)
  double heading = 0;      ///< degrees, from the motion (Sphero convention, geometry.h)
  double uncertainty = 0;  ///< 1-σ position, units
  cv::Point2d pixel;       ///< the blob's centre in the image (only when detected)
  double area = 0;         ///< the blob's pixels
};

class LedTracker {
 public:
  /// Throws core::Error for no colours or hues closer than twice hue_tolerance.
  LedTracker(Calibration calibration, TrackerConfig config);

  /// Tracks the robots in `frame` (8-bit BGR of the calibration's image size) captured at
  /// `time` seconds; the result is valid until the next call. Throws core::Error for a frame of
  /// another size or type.
  const std::vector<TrackedRobot>& track(const cv::Mat& frame, double time);
  /// The last result as a camera frame (robot ids, status, position, heading, uncertainty).
  camera::CameraFrame camera_frame(std::uint32_t sequence, std::int64_t capture_time_ns) const;

  const std::vector<TrackedRobot>& robots() const { return result_; }
  const Calibration& calibration() const { return calibration_; }
  const TrackerConfig& config() const { return config_; }
  int robot_count() const { return static_cast<int>(config_.colors.size()); }

 private:
  struct Blob {
    int area = 0;
    double x = 0, y = 0;  ///< chroma-weighted centre, frame pixels
  };
  struct Track {
    ConstantVelocityKalman filter;
    double time = 0;
    int missed = 0;
    bool seen = false;
    double usual_area = 0;
    double heading = 0;
    double hue = 0;
  };

  bool measure(const cv::Mat& frame, int robot, cv::Rect window, cv::Point2d expected,
               double gate_pixels, Blob& best);
  void scan(const cv::Mat& frame);
  void accept(int robot, const Blob& blob, double time, bool restart);

  Calibration calibration_;
  TrackerConfig config_;
  int saturation_256_ = 0;  ///< min_saturation × 256
  std::vector<Track> tracks_;
  std::vector<TrackedRobot> result_;
  // Preallocated work buffers.
  std::vector<std::uint8_t> mask_;
  std::vector<int> stack_;
  std::vector<Blob> blobs_;
  std::vector<std::vector<cv::Point>> hits_;
  std::vector<int> scanning_;
};

}  // namespace coral::robots::vision
