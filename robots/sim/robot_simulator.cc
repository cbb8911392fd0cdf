#include "robots/sim/robot_simulator.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"

namespace coral::robots::sim {

void RobotSimulator::integrate(const SimulatorConfig& c, RobotState& r, double dt) {
  if (r.rolling && r.speed > 0) {
    const Vec2 target = heading_direction(r.heading) * (r.speed * c.speed_scale);
    const Vec2 dv = target - r.velocity;
    const double limit = c.acceleration * dt;
    const double n = dv.norm();
    r.velocity = n <= limit ? target : r.velocity + dv * (limit / n);
  } else {
    const double v = r.velocity.norm();
    const double slowed = std::max(0.0, v - c.friction * dt);
    r.velocity = v > 0.0 ? r.velocity * (slowed / v) : Vec2{};
  }
  r.position = r.position + r.velocity * dt;
}

double RobotSimulator::reference_displacement(const SimulatorConfig& config, double speed_scale) {
  SimulatorConfig c = config;
  c.speed_scale = speed_scale;
  RobotState r;
  r.rolling = true;
  r.speed = c.reference_speed;
  const double dt = seconds(c.step);
  const std::int64_t drive_steps = c.reference_duration / c.step;
  for (std::int64_t i = 0; i < drive_steps; ++i) integrate(c, r, dt);
  r.rolling = false;
  for (int i = 0; i < 1000000 && r.velocity.norm() > 0.0; ++i) integrate(c, r, dt);
  return r.position.norm();
}

RobotSimulator::RobotSimulator(const SimulatorConfig& config, const std::vector<Vec2>& starts)
    : config_(config) {
  core::require(config_.width > 0 && config_.height > 0, "simulator arena size must be positive");
  core::require(config_.radius > 0, "simulator robot radius must be positive");
  core::require(config_.acceleration > 0 && config_.friction > 0,
                "simulator acceleration and friction must be positive");
  core::require(config_.step.count() > 0, "simulator step must be positive");
  core::require(config_.speed_scale >= 0, "simulator speed scale must not be negative");
  if (config_.speed_scale == 0.0) {
    core::require(config_.reference_speed > 0 && config_.reference_distance > 0 &&
                      config_.reference_duration >= config_.step,
                  "simulator calibration needs a positive reference speed, distance and duration");
    // The displacement grows with the scale: bisect for the reference distance.
    double lo = 0.0, hi = 1.0;
    for (int i = 0; i < 60 && reference_displacement(config_, hi) < config_.reference_distance; ++i)
      hi *= 2;
    core::require(reference_displacement(config_, hi) >= config_.reference_distance,
                  "simulator cannot be calibrated",
                  "raise the acceleration or the reference duration");
    for (int i = 0; i < 60; ++i) {
      const double mid = 0.5 * (lo + hi);
      (reference_displacement(config_, mid) < config_.reference_distance ? lo : hi) = mid;
    }
    config_.speed_scale = 0.5 * (lo + hi);
  }
  for (const Vec2& s : starts) add_robot(s);
}

int RobotSimulator::add_robot(Vec2 position) {
  std::lock_guard lock(mutex_);
  core::require(position.x >= 0 && position.x <= config_.width && position.y >= 0 &&
                    position.y <= config_.height,
                "robot start (" + std::to_string(position.x) + ", " + std::to_string(position.y) +
                    ") is outside the arena");
  for (const auto& r : robots_) {
    core::require((r.position - position).norm() >= 2 * config_.radius,
                  "robot start (" + std::to_string(position.x) + ", " + std::to_string(position.y) +
                      ") overlaps another robot");
  }
  RobotState r;
  r.position = position;
  robots_.push_back(r);
  return static_cast<int>(robots_.size()) - 1;
}

int RobotSimulator::robot_count() const {
  std::lock_guard lock(mutex_);
  return static_cast<int>(robots_.size());
}

void RobotSimulator::check_index(int robot) const {
  core::require(robot >= 0 && robot < static_cast<int>(robots_.size()),
                "no simulated robot " + std::to_string(robot),
                "there are " + std::to_string(robots_.size()));
}

void RobotSimulator::step_locked() {
  const double dt = seconds(config_.step);
  for (auto& r : robots_) {
    integrate(config_, r, dt);
    // Walls: the centre stays inside; the velocity into the wall is lost.
    if (r.position.x < 0) r.position.x = 0, r.velocity.x = std::max(0.0, r.velocity.x);
    if (r.position.x > config_.width)
      r.position.x = config_.width, r.velocity.x = std::min(0.0, r.velocity.x);
    if (r.position.y < 0) r.position.y = 0, r.velocity.y = std::max(0.0, r.velocity.y);
    if (r.position.y > config_.height)
      r.position.y = config_.height, r.velocity.y = std::min(0.0, r.velocity.y);
  }
  time_ += config_.step;
  const double contact = 2 * config_.radius;
  const int n = static_cast<int>(robots_.size());
  for (int i = 0; i < n; ++i) {
    for (int j = i + 1; j < n; ++j) {
      RobotState& a = robots_[i];
      RobotState& b = robots_[j];
      const Vec2 d = b.position - a.position;
      const double dist = d.norm();
      const auto pair = std::make_pair(i, j);
      if (dist >= contact + 1e-9) {
        touching_.erase(pair);
        continue;
      }
      const Vec2 normal = dist > 0 ? d * (1.0 / dist) : Vec2{1.0, 0.0};
      const double closing = -(b.velocity - a.velocity).dot(normal);
      if (dist < contact) {  // separate them: each moves half the overlap
        const double overlap = contact - dist;
        a.position = a.position - normal * (overlap / 2);
        b.position = b.position + normal * (overlap / 2);
      }
      if (closing > 0) {  // perfectly inelastic along the normal (equal masses)
        a.velocity = a.velocity - normal * (closing / 2);
        b.velocity = b.velocity + normal * (closing / 2);
      }
      if (touching_.insert(pair).second) {
        Contact c{time_, i, j, (a.position + b.position) * 0.5, std::max(0.0, closing)};
        contacts_.push_back(c);
        for (const auto& listener : listeners_) listener(c);
      }
    }
  }
}

void RobotSimulator::advance_to(SimTime t) {
  std::lock_guard lock(mutex_);
  while (time_ + config_.step <= t) step_locked();
}

SimTime RobotSimulator::time() const {
  std::lock_guard lock(mutex_);
  return time_;
}

void RobotSimulator::roll(int robot, int speed, int heading, SimTime at) {
  advance_to(at);
  std::lock_guard lock(mutex_);
  check_index(robot);
  core::require(speed >= 0 && speed <= 255,
                "roll speed " + std::to_string(speed) + " is out of range 0..255");
  RobotState& r = robots_[static_cast<std::size_t>(robot)];
  r.speed = speed;
  r.heading = heading;
  r.rolling = true;
}

void RobotSimulator::stop(int robot, SimTime at) {
  advance_to(at);
  std::lock_guard lock(mutex_);
  check_index(robot);
  robots_[static_cast<std::size_t>(robot)].rolling = false;
  robots_[static_cast<std::size_t>(robot)].speed = 0;
}

void RobotSimulator::place(int robot, Vec2 position) {
  std::lock_guard lock(mutex_);
  check_index(robot);
  RobotState& r = robots_[static_cast<std::size_t>(robot)];
  r = RobotState{};
  r.position = position;
}

RobotState RobotSimulator::state(int robot) const {
  std::lock_guard lock(mutex_);
  check_index(robot);
  return robots_[static_cast<std::size_t>(robot)];
}

std::vector<Contact> RobotSimulator::contacts() const {
  std::lock_guard lock(mutex_);
  return contacts_;
}

void RobotSimulator::on_contact(std::function<void(const Contact&)> listener) {
  std::lock_guard lock(mutex_);
  listeners_.push_back(std::move(listener));
}

}  // namespace coral::robots::sim
