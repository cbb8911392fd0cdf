#include "robots/vision/camera_model.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"

namespace coral::robots::vision {

const std::vector<CameraPose>& camera_poses() {
  static const std::vector<CameraPose> poses = {
      {"overhead",
       "straight down from 600 units above the centre, mild barrel distortion",
       {200, 200, 600},
       {200, 200, 0},
       -0.06,
       0.01},
      {"oblique",
       "from 150 units beyond the near edge, 520 up, tilted; stronger distortion",
       {200, -150, 520},
       {200, 185, 0},
       -0.14,
       0.03}};
  return poses;
}

const CameraPose& camera_pose(const std::string& name) {
  std::string names;
  for (const auto& p : camera_poses()) {
    if (p.name == name) return p;
    names += (names.empty() ? "" : " or ") + p.name;
  }
  throw core::Error("unknown camera pose \"" + name + "\"", "use " + names);
}

CameraModel::CameraModel(const CameraPose& pose, cv::Size size, double extent)
    : size_(size), position_(pose.position) {
  core::require(size.width >= 64 && size.height >= 48, "camera: images must be at least 64×48");
  cv::Vec3d forward = cv::Vec3d(pose.target - pose.position);
  forward /= cv::norm(forward);
  // Image-down points to the near side: (0, −1, −1) made orthogonal to the view direction.
  cv::Vec3d down = cv::Vec3d(0, -1, -1) - forward * forward.dot(cv::Vec3d(0, -1, -1));
  down /= cv::norm(down);
  const cv::Vec3d right = down.cross(forward);
  for (int c = 0; c < 3; ++c) {
    rotation_(0, c) = right[c];
    rotation_(1, c) = down[c];
    rotation_(2, c) = forward[c];
  }
  // The focal length that fits the extent's corners (undistorted; barrel distortion only pulls
  // them in), 4 % from the edges.
  double max_x = 0, max_y = 0;
  for (double x : {-extent, 400 + extent})
    for (double y : {-extent, 400 + extent}) {
      const cv::Vec3d c = rotation_ * cv::Vec3d(x - position_.x, y - position_.y, -position_.z);
      core::require(c[2] > 0, "camera: the arena is not in front of pose " + pose.name);
      max_x = std::max(max_x, std::fabs(c[0] / c[2]));
      max_y = std::max(max_y, std::fabs(c[1] / c[2]));
    }
  const double f = std::min(0.46 * size.width / max_x, 0.46 * size.height / max_y);
  lens_.camera_matrix =
      cv::Matx33d(f, 0, 0.5 * (size.width - 1), 0, f, 0.5 * (size.height - 1), 0, 0, 1);
  lens_.distortion = {pose.k1, pose.k2, 0, 0, 0};
}

cv::Point2d CameraModel::project_undistorted(cv::Point3d p) const {
  const cv::Vec3d c = rotation_ * cv::Vec3d(p - position_);
  const cv::Matx33d& k = lens_.camera_matrix;
  return {k(0, 0) * c[0] / c[2] + k(0, 2), k(1, 1) * c[1] / c[2] + k(1, 2)};
}

cv::Point2d CameraModel::project(cv::Point3d p) const {
  return distort_pixel(lens_, project_undistorted(p));
}

cv::Point2d CameraModel::ray_to_plane(cv::Point2d pixel, double height) const {
  const cv::Point2d u = undistort_pixel(lens_, pixel);
  const cv::Matx33d& k = lens_.camera_matrix;
  const cv::Vec3d ray_camera((u.x - k(0, 2)) / k(0, 0), (u.y - k(1, 2)) / k(1, 1), 1.0);
  const cv::Vec3d ray = rotation_.t() * ray_camera;
  const double s = (height - position_.z) / ray[2];
  return {position_.x + s * ray[0], position_.y + s * ray[1]};
}

cv::Matx33d CameraModel::homography(double height) const {
  // pixel ~ K [r1 r2 (h·r3 − R·C)] (x, y, 1)ᵀ, with r_i the columns of R.
  const cv::Vec3d t = rotation_ * cv::Vec3d(-position_.x, -position_.y, -position_.z);
  cv::Matx33d m;
  for (int r = 0; r < 3; ++r) {
    m(r, 0) = rotation_(r, 0);
    m(r, 1) = rotation_(r, 1);
    m(r, 2) = height * rotation_(r, 2) + t[r];
  }
  const cv::Matx33d to_image = lens_.camera_matrix * m;
  cv::Matx33d h = to_image.inv();
  return h * (1.0 / h(2, 2));
}

double CameraModel::pixels_per_unit(cv::Point3d p) const {
  return cv::norm(project(p + cv::Point3d(1, 0, 0)) - project(p));
}

}  // namespace coral::robots::vision
