#pragma once
/// \file
/// The choices the camera commands (`coral camera render|track|calibrate`) and `coral demo
/// --camera vision` share: the rendered footage's noises and camera poses, and the LED colours.

#include <string>
#include <vector>

#include "apps/registry.h"
#include "robots/vision/camera_model.h"
#include "robots/vision/footage.h"
#include "robots/vision/footage_clip.h"
#include "robots/vision/led_color.h"

namespace coral::apps {

/// The footage noises of `--noise` (robots/vision/footage.h).
inline const Registry<robots::vision::FootageNoise (*)()>& footage_noises() {
  using robots::vision::FootageNoise;
  static const Registry<FootageNoise (*)()> noises(
      "footage noise",
      {{"none", "a perfect camera", &FootageNoise::none},
       {"low", "light noise, 1/60 s blur, ±12 % light, a hand", &FootageNoise::low},
       {"high", "strong noise, defocus, 1/30 s blur, ±30 % light with jumps, a hand",
        &FootageNoise::high}});
  return noises;
}

/// The camera poses of `--pose`.
inline Registry<std::string> camera_pose_names() {
  std::vector<Registry<std::string>::Entry> entries;
  for (const auto& p : robots::vision::camera_poses())
    entries.push_back({p.name, p.description, p.name});
  return Registry<std::string>("camera pose", entries);
}

/// The LED colours of `robots` robots: `list` (comma-separated names or #rrggbb) when given,
/// else the default palette; throws CLI::ValidationError naming `--colors`.
inline std::vector<robots::vision::LedColor> led_colors(const std::string& list, int robots) {
  try {
    if (list.empty()) return robots::vision::palette_for(robots);
    auto colors = robots::vision::parse_led_colors(list);
    if (static_cast<int>(colors.size()) != robots)
      throw core::Error(std::to_string(colors.size()) + " colours for " + std::to_string(robots) +
                        " robots");
    return colors;
  } catch (const core::Error& e) {
    throw CLI::ValidationError("--colors", e.what());
  }
}

}  // namespace coral::apps
