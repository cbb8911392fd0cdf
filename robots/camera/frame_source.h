#pragma once
/// \file
/// Where a camera's frames come from, as the mission's camera timer and CameraBroadcaster see it:
/// the simulated camera (exact positions with seeded imperfections, simulated_camera.h) or the
/// tracker watching rendered footage (robots/vision/vision_camera.h). Captures happen at fixed
/// times; a frame may be delivered later than its capture (latency) or never (a drop).

#include <cstdint>
#include <vector>

#include "robots/camera/frame_codec.h"
#include "robots/sim/clock.h"

namespace coral::robots::camera {

class FrameSource {
 public:
  virtual ~FrameSource() = default;
  /// Captures every frame due up to `t` and returns those delivered by then, in delivery order.
  virtual std::vector<CameraFrame> run_until(sim::SimTime t) = 0;
  /// The time of the next capture.
  virtual sim::SimTime next_capture() const = 0;
  /// Frames captured (sequence numbers used) and dropped so far.
  virtual std::uint32_t captured() const = 0;
  virtual std::uint32_t dropped() const = 0;
};

}  // namespace coral::robots::camera
