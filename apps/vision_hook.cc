#include "apps/vision_hook.h"

namespace coral::apps {

VisionCameraHook& vision_camera_hook() {
  static VisionCameraHook hook;
  return hook;
}

}  // namespace coral::apps
