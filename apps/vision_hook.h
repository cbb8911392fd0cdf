#pragma once
/// \file
/// `coral demo --camera vision` (issue 18): the LED tracker in the loop, each camera frame
/// rendered from the simulator and tracked, its fixes broadcast as the simulated camera's are.
/// OpenCV is only in the executable that has the camera commands (coral-vision, issue 26):
/// apps/demo_vision.cc, one of its sources, installs the hook below at start; in `coral` it stays
/// empty, and main.cc hands `demo --camera vision` to coral-vision before the demo runs.

#include <cstdint>
#include <functional>
#include <string>

#include "robots/agents/mission.h"

namespace coral::apps {

/// Sets the mission's camera source and LED colours to the tracker watching rendered footage
/// with `noise` (footage_noises()) for `robots` robots from `seed`; returns what prints the
/// tracker's score once the mission is over.
using VisionCameraHook =
    std::function<std::function<void()>(robots::agents::MissionConfig& config,
                                        const std::string& noise, int robots, std::uint64_t seed)>;

/// The hook (empty where the executable has no vision).
VisionCameraHook& vision_camera_hook();

}  // namespace coral::apps
