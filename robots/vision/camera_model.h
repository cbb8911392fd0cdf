#pragma once
/// \file
/// A camera looking at the arena, for rendered footage (footage.h): a pinhole at a pose (its
/// position and the arena point it looks at, image-down towards the near side), a focal length
/// chosen so that the arena and its markers fill the image, and radial lens distortion (OpenCV's
/// k1, k2). World coordinates are arena units: the floor is z = 0, the arena [0, 400]².

#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "robots/vision/calibration.h"

namespace coral::robots::vision {

/// Where the camera is and its lens.
struct CameraPose {
  std::string name;
  std::string description;
  cv::Point3d position;   ///< arena units, z above the floor
  cv::Point3d target;     ///< the point it looks at
  double k1 = 0, k2 = 0;  ///< radial distortion (negative: barrel)
};

/// The poses of `coral camera render --pose`: "overhead" (straight down from 600 units, mild
/// barrel distortion) and "oblique" (from beyond the near edge, tilted about 30°, stronger
/// distortion: the far side is seen at two thirds of the near side's scale).
const std::vector<CameraPose>& camera_poses();
/// The pose `name`; throws core::Error listing the names.
const CameraPose& camera_pose(const std::string& name);

class CameraModel {
 public:
  /// The camera at `pose` making `size` images in which [-extent, 400 + extent]² fills the frame.
  CameraModel(const CameraPose& pose, cv::Size size, double extent = 60.0);

  /// The (distorted) pixel of world point `p`.
  cv::Point2d project(cv::Point3d p) const;
  /// The pixel of `p` without lens distortion.
  cv::Point2d project_undistorted(cv::Point3d p) const;
  /// Where the ray through the (distorted) pixel `pixel` meets the plane z = `height`.
  cv::Point2d ray_to_plane(cv::Point2d pixel, double height) const;
  /// The homography from undistorted pixels to arena units on the plane z = `height`.
  cv::Matx33d homography(double height) const;
  /// Pixels per arena unit near world point `p` (along x).
  double pixels_per_unit(cv::Point3d p) const;

  const Lens& lens() const { return lens_; }
  cv::Size size() const { return size_; }

 private:
  cv::Size size_;
  cv::Point3d position_;
  cv::Matx33d rotation_;  ///< world → camera (rows: the camera's x, y, z axes)
  Lens lens_;
};

}  // namespace coral::robots::vision
