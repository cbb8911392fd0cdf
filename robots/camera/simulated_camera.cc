#include "robots/camera/simulated_camera.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"

namespace coral::robots::camera {

CameraNoise CameraNoise::low() {
  CameraNoise n;
  n.position_stddev = 1.0;
  n.heading_stddev = 2.0;
  n.latency = sim::milliseconds(30);
  n.latency_jitter = sim::milliseconds(5);
  n.drop_probability = 0.02;
  n.burst_start = 0.005;
  n.burst_end = 0.5;
  n.miss_probability = 0.01;
  n.swap_distance = 12.0;
  n.swap_probability = 0.02;
  return n;
}

CameraNoise CameraNoise::high() {
  CameraNoise n;
  n.position_stddev = 3.0;
  n.heading_stddev = 8.0;
  n.latency = sim::milliseconds(80);
  n.latency_jitter = sim::milliseconds(25);
  n.drop_probability = 0.10;
  n.burst_start = 0.02;
  n.burst_end = 0.25;
  n.miss_probability = 0.05;
  n.swap_distance = 20.0;
  n.swap_probability = 0.1;
  return n;
}

SimulatedCamera::SimulatedCamera(sim::RobotSimulator& simulator, SimulatedCameraConfig config)
    : simulator_(simulator),
      config_(std::move(config)),
      rng_(core::Rng::stream(config_.seed, "camera")) {
  core::require(config_.frame_interval.count() > 0, "camera frame interval must be positive");
  const CameraNoise& n = config_.noise;
  for (double p :
       {n.drop_probability, n.burst_start, n.burst_end, n.miss_probability, n.swap_probability}) {
    core::require(p >= 0.0 && p <= 1.0,
                  "camera noise probability " + std::to_string(p) + " is outside 0..1");
  }
  core::require(n.position_stddev >= 0 && n.heading_stddev >= 0 && n.latency.count() >= 0 &&
                    n.latency_jitter.count() >= 0,
                "camera noise magnitudes must not be negative");
}

std::optional<TimedFrame> SimulatedCamera::capture(sim::SimTime t) {
  simulator_.advance_to(t);
  const CameraNoise& n = config_.noise;
  const std::uint32_t sequence = ++sequence_;
  // Every random draw happens whatever the outcome, so one seed gives one sequence of events.
  in_burst_ = in_burst_ ? !rng_.bernoulli(n.burst_end) : rng_.bernoulli(n.burst_start);
  const bool dropped = rng_.bernoulli(n.drop_probability) || in_burst_;
  const double jitter = n.latency_jitter.count() > 0
                            ? rng_.normal(0.0, static_cast<double>(n.latency_jitter.count()))
                            : 0.0;

  const int count = simulator_.robot_count();
  std::vector<sim::RobotState> states;
  for (int i = 0; i < count; ++i) states.push_back(simulator_.state(i));
  std::vector<int> identity(static_cast<std::size_t>(count));
  for (int i = 0; i < count; ++i) identity[static_cast<std::size_t>(i)] = i;
  for (int i = 0; i < count; ++i) {
    for (int j = i + 1; j < count; ++j) {
      const bool close = (states[i].position - states[j].position).norm() < n.swap_distance;
      if (rng_.bernoulli(n.swap_probability) && close) std::swap(identity[i], identity[j]);
    }
  }
  CameraFrame frame;
  frame.sequence = sequence;
  frame.capture_time_ns = t.count();
  for (int i = 0; i < count; ++i) {
    const sim::RobotState& s = states[static_cast<std::size_t>(i)];
    const int who = identity[static_cast<std::size_t>(i)];
    RobotObservation r;
    r.id = static_cast<std::size_t>(who) < config_.ids.size()
               ? config_.ids[static_cast<std::size_t>(who)]
               : static_cast<std::uint16_t>(who);
    const double dx = n.position_stddev > 0 ? rng_.normal(0.0, n.position_stddev) : 0.0;
    const double dy = n.position_stddev > 0 ? rng_.normal(0.0, n.position_stddev) : 0.0;
    const double dh = n.heading_stddev > 0 ? rng_.normal(0.0, n.heading_stddev) : 0.0;
    const bool missed = rng_.bernoulli(n.miss_probability);
    r.status = missed ? DetectionStatus::kNotDetected : DetectionStatus::kDetected;
    if (!missed) {
      r.x = s.position.x + dx;
      r.y = s.position.y + dy;
      const double moving_heading =
          s.velocity.norm() > 1e-9 ? sim::heading_of(s.velocity) : s.heading;
      r.heading = std::fmod(moving_heading + dh + 360.0, 360.0);
      r.uncertainty = n.position_stddev;
    }
    frame.robots.push_back(r);
  }
  if (dropped) {
    ++dropped_;
    return std::nullopt;
  }
  const auto delay =
      std::max<std::int64_t>(0, n.latency.count() + static_cast<std::int64_t>(jitter));
  return TimedFrame{t + sim::SimTime(delay), std::move(frame)};
}

std::vector<CameraFrame> SimulatedCamera::run_until(sim::SimTime t) {
  while (next_capture_ <= t) {
    if (auto f = capture(next_capture_)) in_flight_.push_back(std::move(*f));
    next_capture_ += config_.frame_interval;
  }
  std::stable_sort(
      in_flight_.begin(), in_flight_.end(),
      [](const TimedFrame& a, const TimedFrame& b) { return a.deliver_at < b.deliver_at; });
  std::vector<CameraFrame> due;
  auto it = in_flight_.begin();
  for (; it != in_flight_.end() && it->deliver_at <= t; ++it) due.push_back(std::move(it->frame));
  in_flight_.erase(in_flight_.begin(), it);
  return due;
}

CameraBroadcaster::CameraBroadcaster(FrameSource& camera, const std::string& address,
                                     std::uint16_t port, bool legacy, std::optional<CameraKey> key)
    : camera_(camera), sender_(address, port), legacy_(legacy), key_(std::move(key)) {
  core::require(!(legacy_ && key_), "the legacy camera format cannot be authenticated",
                "use the binary format with a camera key");
}

std::size_t CameraBroadcaster::run_until(sim::SimTime t) {
  const std::vector<CameraFrame> frames = camera_.run_until(t);
  for (const CameraFrame& f : frames)
    sender_.send(legacy_ ? encode_legacy(f) : encode_binary(f, key_ ? &*key_ : nullptr));
  return frames.size();
}

}  // namespace coral::robots::camera
