#pragma once
/// \file
/// A constant-velocity Kalman filter in the arena plane: state (x, y, vx, vy), position measured.
/// The process noise is white acceleration of spectral density `acceleration_density`
/// (units²/s³; the discrete Q of Bar-Shalom et al., *Estimation with Applications to Tracking and
/// Navigation*, §6.3.2); the measurement noise is isotropic, `measurement_stddev` per axis.
/// Sizes are fixed: nothing allocates.

#include <Eigen/Core>

namespace coral::robots::vision {

struct KalmanConfig {
  /// A Sphero reaches its speed within ~20 ms: the density must let the filter follow that.
  double acceleration_density = 2.0e5;  ///< units²/s³
  double measurement_stddev = 0.5;      ///< units, per axis
  double initial_speed_stddev = 100.0;  ///< units/s, per axis, at the first fix
};

class ConstantVelocityKalman {
 public:
  explicit ConstantVelocityKalman(KalmanConfig config = {}) : config_(config) {}

  /// Starts at `x`, `y` with zero velocity (uncertain by initial_speed_stddev).
  void reset(double x, double y);
  /// Moves the state `dt` seconds ahead (dt ≤ 0 does nothing).
  void predict(double dt);
  /// Takes a measured position.
  void update(double x, double y);
  /// The squared Mahalanobis distance of a measurement from the predicted position.
  double mahalanobis2(double x, double y) const;

  bool initialized() const { return initialized_; }
  double x() const { return state_(0); }
  double y() const { return state_(1); }
  double vx() const { return state_(2); }
  double vy() const { return state_(3); }
  /// The 1-σ position uncertainty, sqrt of the mean of the two position variances.
  double position_stddev() const;

 private:
  KalmanConfig config_;
  bool initialized_ = false;
  Eigen::Vector4d state_ = Eigen::Vector4d::Zero();
  Eigen::Matrix4d covariance_ = Eigen::Matrix4d::Identity();
};

}  // namespace coral::robots::vision
