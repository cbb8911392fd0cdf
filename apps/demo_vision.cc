// `coral demo --camera vision` in coral-vision (apps/vision_hook.h): installs the tracker-in-the-
// loop camera when the executable starts.
#include <cstdio>
#include <memory>

#include "apps/camera_options.h"
#include "apps/vision_hook.h"
#include "robots/vision/led_color.h"
#include "robots/vision/vision_camera.h"

namespace coral::apps {
namespace {

std::function<void()> install_vision_camera(robots::agents::MissionConfig& config,
                                            const std::string& noise, int robots,
                                            std::uint64_t seed) {
  // --noise picks the footage's imperfections.
  robots::vision::SceneConfig scene;
  scene.pose = robots::vision::camera_pose("overhead");
  scene.noise = footage_noises().at(noise)();
  scene.colors = robots::vision::palette_for(robots);
  scene.seed = seed;
  for (const auto& c : scene.colors) config.led_colors.push_back({c.red, c.green, c.blue});
  auto score = std::make_shared<robots::vision::VisionScore>();
  config.camera_source = [scene, score](robots::sim::RobotSimulator& simulator) {
    return std::make_unique<robots::vision::VisionCamera>(
        simulator, scene, robots::sim::milliseconds(1000.0 / 30.0), score);
  };
  return [score] {
    std::printf(
        "tracker: %zu fixes, mean error %.2f units (largest %.2f), %zu visible robot-frames "
        "missed, %zu hidden (%zu reported detected)\n",
        score->fixes, score->mean_error(), score->max_error, score->missed, score->hidden,
        score->false_fixes);
  };
}

const bool installed = [] {
  vision_camera_hook() = install_vision_camera;
  return true;
}();

}  // namespace
}  // namespace coral::apps
