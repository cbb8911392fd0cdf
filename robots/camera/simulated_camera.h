#pragma once
/// \file
/// A simulated overhead camera that observes the `sim::RobotSimulator`: frames at a fixed rate,
/// seeded Gaussian position and heading noise, latency with jitter (frames may overtake each
/// other), random drops and bursts of drops (a two-state Gilbert–Elliott channel), missed
/// detections, and identity swaps when two robots are close (as a colour tracker confuses them).
/// `CameraNoise::none()` gives exact positions with no latency and no loss.

#include <cstdint>
#include <memory>
#include <vector>

#include "core/rng.h"
#include "robots/camera/frame_codec.h"
#include "robots/camera/frame_source.h"
#include "robots/camera/udp.h"
#include "robots/sim/robot_simulator.h"

namespace coral::robots::camera {

/// Imperfections of the camera; every probability is per frame (per robot for misses).
struct CameraNoise {
  double position_stddev = 0.0;    ///< arena units, per coordinate
  double heading_stddev = 0.0;     ///< degrees
  sim::SimTime latency{0};         ///< mean capture-to-delivery delay
  sim::SimTime latency_jitter{0};  ///< standard deviation of the delay (truncated at 0)
  double drop_probability = 0.0;   ///< independent drop of a frame
  double burst_start = 0.0;        ///< probability of entering a burst of drops
  double burst_end = 1.0;          ///< probability of leaving it (mean burst length 1 / burst_end)
  double miss_probability = 0.0;   ///< a robot is not detected in a frame
  double swap_distance = 0.0;      ///< robots closer than this may swap identities
  double swap_probability = 0.0;   ///< chance of a swap per frame for such a pair

  static CameraNoise none() { return {}; }
  /// About a centimetre of noise, a few lost frames.
  static CameraNoise low();
  /// Noisy, late and lossy.
  static CameraNoise high();
};

/// Options of the simulated camera.
struct SimulatedCameraConfig {
  sim::SimTime frame_interval = sim::milliseconds(1000.0 / 30.0);  ///< 30 frames a second
  CameraNoise noise;
  std::uint64_t seed = 0;
  /// Robot ids in the frames, by simulator index (default 0, 1, 2, …; the legacy format sends 0
  /// as green, 1 second).
  std::vector<std::uint16_t> ids;
};

/// A frame and when it reaches the receivers.
struct TimedFrame {
  sim::SimTime deliver_at{0};
  CameraFrame frame;
};

/// The camera.
class SimulatedCamera : public FrameSource {
 public:
  SimulatedCamera(sim::RobotSimulator& simulator, SimulatedCameraConfig config = {});
  /// Captures a frame at `t` (advancing the simulator to `t`); nothing if the frame is dropped.
  std::optional<TimedFrame> capture(sim::SimTime t);
  /// The time of the next capture (captures are at multiples of the frame interval).
  sim::SimTime next_capture() const override { return next_capture_; }
  /// Captures every frame due up to `t` and returns those delivered by then, in delivery order;
  /// later ones stay queued.
  std::vector<CameraFrame> run_until(sim::SimTime t) override;
  /// Frames captured (sequence numbers used) and dropped so far.
  std::uint32_t captured() const override { return sequence_; }
  std::uint32_t dropped() const override { return dropped_; }

 private:
  sim::RobotSimulator& simulator_;
  SimulatedCameraConfig config_;
  core::Rng rng_;
  std::uint32_t sequence_ = 0, dropped_ = 0;
  bool in_burst_ = false;
  sim::SimTime next_capture_{0};
  std::vector<TimedFrame> in_flight_;
};

/// Sends a camera's frames (any FrameSource) as UDP datagrams (binary or legacy) when they are due.
class CameraBroadcaster {
 public:
  /// With `key`, binary datagrams are authenticated (the legacy format cannot be).
  CameraBroadcaster(FrameSource& camera, const std::string& address, std::uint16_t port,
                    bool legacy = false, std::optional<CameraKey> key = std::nullopt);
  /// Sends every frame delivered up to `t`; returns how many were sent.
  std::size_t run_until(sim::SimTime t);

 private:
  FrameSource& camera_;
  UdpSender sender_;
  bool legacy_;
  std::optional<CameraKey> key_;
};

}  // namespace coral::robots::camera
