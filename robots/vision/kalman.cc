#include "robots/vision/kalman.h"

#include <cmath>

#include <Eigen/LU>

namespace coral::robots::vision {

void ConstantVelocityKalman::reset(double x, double y) {
  state_ << x, y, 0.0, 0.0;
  const double r = config_.measurement_stddev * config_.measurement_stddev;
  const double v = config_.initial_speed_stddev * config_.initial_speed_stddev;
  covariance_ = Eigen::Vector4d(r, r, v, v).asDiagonal();
  initialized_ = true;
}

void ConstantVelocityKalman::predict(double dt) {
  if (!initialized_ || dt <= 0) return;
  Eigen::Matrix4d f = Eigen::Matrix4d::Identity();
  f(0, 2) = f(1, 3) = dt;
  const double q = config_.acceleration_density;
  const double a = q * dt * dt * dt / 3.0, b = q * dt * dt / 2.0, c = q * dt;
  Eigen::Matrix4d noise = Eigen::Matrix4d::Zero();
  noise(0, 0) = noise(1, 1) = a;
  noise(0, 2) = noise(2, 0) = noise(1, 3) = noise(3, 1) = b;
  noise(2, 2) = noise(3, 3) = c;
  state_ = f * state_;
  covariance_ = f * covariance_ * f.transpose() + noise;
}

void ConstantVelocityKalman::update(double x, double y) {
  if (!initialized_) {
    reset(x, y);
    return;
  }
  const double r = config_.measurement_stddev * config_.measurement_stddev;
  // H selects the position: S = P[0:2,0:2] + R, K = P[:,0:2] S⁻¹.
  Eigen::Matrix2d s = covariance_.topLeftCorner<2, 2>();
  s(0, 0) += r;
  s(1, 1) += r;
  const Eigen::Matrix<double, 4, 2> gain = covariance_.leftCols<2>() * s.inverse();
  const Eigen::Vector2d innovation(x - state_(0), y - state_(1));
  state_ += gain * innovation;
  const Eigen::Matrix4d kh = gain * Eigen::Matrix<double, 2, 4>::Identity();
  covariance_ = (Eigen::Matrix4d::Identity() - kh) * covariance_;
  covariance_ = 0.5 * (covariance_ + covariance_.transpose());
}

double ConstantVelocityKalman::mahalanobis2(double x, double y) const {
  Eigen::Matrix2d s = covariance_.topLeftCorner<2, 2>();
  const double r = config_.measurement_stddev * config_.measurement_stddev;
  s(0, 0) += r;
  s(1, 1) += r;
  const Eigen::Vector2d d(x - state_(0), y - state_(1));
  return d.dot(s.inverse() * d);
}

double ConstantVelocityKalman::position_stddev() const {
  return std::sqrt(0.5 * (covariance_(0, 0) + covariance_(1, 1)));
}

}  // namespace coral::robots::vision
