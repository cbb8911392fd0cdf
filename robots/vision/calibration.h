#pragma once
/// \file
/// The camera's calibration: where a pixel lies in the arena. A homography maps undistorted
/// image points to arena units on the plane of the LEDs; when the lens is known (a camera matrix
/// and distortion coefficients, OpenCV's model k1 k2 p1 p2 k3), image points are undistorted
/// first. The homography is fitted from four or more known points (least squares over all of
/// them), given as `u,v=x,y` pairs or found from ArUco markers (aruco_calibration.h).
///
/// Mark the points on the plane of the LEDs (e.g. put robots at known arena positions and take
/// their LEDs' pixels): a point h above that plane, seen d units from the point below a camera
/// H high, is off by h·d/H.
///
/// The file (`calibration.json`):
///   {"format": "coral-camera-calibration", "version": 1,
///    "image": {"width": W, "height": H},
///    "homography": [[h00, h01, h02], [h10, h11, h12], [h20, h21, h22]],
///    "camera_matrix": [[fx, 0, cx], [0, fy, cy], [0, 0, 1]],   (optional, with distortion)
///    "distortion": [k1, k2, p1, p2, k3],                          (optional)
///    "markers": [{"id": 0, "x": …, "y": …}, …]}                   (optional: ArUco layout)
/// Reading checks every field and throws core::Error naming the file and the field.

#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

namespace coral::robots::vision {

/// A pixel and the arena point it shows.
struct PointPair {
  cv::Point2d image;  ///< pixels
  cv::Point2d arena;  ///< arena units
};

/// An ArUco marker's id and the arena position of its centre.
struct MarkerPosition {
  int id = 0;
  cv::Point2d arena;
};

/// The camera's lens: a pinhole camera matrix and OpenCV's distortion coefficients.
struct Lens {
  cv::Matx33d camera_matrix = cv::Matx33d::eye();
  std::array<double, 5> distortion{};  ///< k1 k2 p1 p2 k3
};

/// Where the lens puts the undistorted pixel `pixel` (OpenCV's distortion model).
cv::Point2d distort_pixel(const Lens& lens, cv::Point2d pixel);
/// The undistorted pixel of `pixel`: OpenCV's fixed-point inversion of the model (as
/// cv::undistortPoints, without allocating).
cv::Point2d undistort_pixel(const Lens& lens, cv::Point2d pixel);

class Calibration {
 public:
  Calibration() = default;
  /// `homography` maps undistorted pixels to arena units.
  Calibration(cv::Size image_size, cv::Matx33d homography, std::optional<Lens> lens = std::nullopt);

  /// The homography of `pairs` (at least 4, not three on a line) by least squares over every
  /// pair; throws core::Error when there are fewer than 4 or they are degenerate.
  static Calibration from_points(cv::Size image_size, const std::vector<PointPair>& pairs,
                                 std::optional<Lens> lens = std::nullopt);
  /// Reads `path`; throws core::Error naming the file and the field that is wrong.
  static Calibration load(const std::filesystem::path& path);
  /// Writes the file; throws core::Error naming the file when it cannot be written.
  void save(const std::filesystem::path& path) const;

  /// The arena point of pixel `pixel` (undistorted first when the lens is known).
  cv::Point2d to_arena(cv::Point2d pixel) const;
  /// The undistorted pixel of `pixel` (itself without a lens).
  cv::Point2d undistort(cv::Point2d pixel) const;
  /// The (undistorted) pixel of arena point `arena`: the inverse homography.
  cv::Point2d to_undistorted_image(cv::Point2d arena) const;
  /// Arena units per pixel near arena point `arena` (the mean of the two axes' scales).
  double units_per_pixel(cv::Point2d arena) const;
  /// The root-mean-square distance, in arena units, between the pairs' arena points and where
  /// the calibration puts their pixels.
  double rms_error(const std::vector<PointPair>& pairs) const;

  cv::Size image_size() const { return image_size_; }
  const cv::Matx33d& homography() const { return homography_; }
  const std::optional<Lens>& lens() const { return lens_; }
  std::vector<MarkerPosition> markers;  ///< the ArUco layout it was made from (may be empty)

 private:
  cv::Size image_size_;
  cv::Matx33d homography_ = cv::Matx33d::eye(), inverse_ = cv::Matx33d::eye();
  std::optional<Lens> lens_;
};

/// Parses `"u,v=x,y;u,v=x,y;…"` (pixels = arena units; white space allowed); throws
/// core::Error naming the pair that is malformed.
std::vector<PointPair> parse_point_pairs(const std::string& text);
/// Parses `"id=x,y;…"` (marker id = arena position of its centre); throws core::Error naming the
/// entry that is malformed.
std::vector<MarkerPosition> parse_marker_positions(const std::string& text);
/// The inverse of parse_marker_positions.
std::string format_marker_positions(const std::vector<MarkerPosition>& markers);

}  // namespace coral::robots::vision
