// coral camera render: footage of the simulated robots seen by a rendered camera, with its
// calibration and its ground truth (robots/vision/footage_clip.h), for tests and for trying the
// tracker without a rig.

#include <cstdio>

#include "apps/camera_options.h"
#include "apps/command.h"
#include "robots/vision/footage_clip.h"

namespace coral::apps {
namespace {

struct RenderOptions {
  int robots = 2, width = 640, height = 480;
  double seconds = 10, fps = 30;
  std::uint64_t seed = 0;
  std::string out, pose = "overhead", noise = "low", motion = "wander", colors, size = "640x480";
  bool json = false;
};

void run_render(RenderOptions o) {
  if (std::sscanf(o.size.c_str(), "%dx%d", &o.width, &o.height) != 2 || o.width < 64 ||
      o.height < 48 || o.width > 4096 || o.height > 4096)
    throw CLI::ValidationError("--size",
                               "\"" + o.size + "\" is not WIDTHxHEIGHT (64x48 to 4096x4096)");
  using namespace robots::vision;
  ClipConfig c;
  c.robots = o.robots;
  c.seconds = o.seconds;
  c.fps = o.fps;
  c.motion = o.motion;
  c.seed = o.seed;
  c.scene.pose = camera_pose(o.pose);
  c.scene.size = {o.width, o.height};
  c.scene.noise = footage_noises().at(o.noise)();
  c.scene.colors = led_colors(o.colors, o.robots);
  c.scene.seed = o.seed;
  const auto truth = render_clip(c, o.out);
  std::size_t hidden = 0;
  for (const auto& r : truth) hidden += r.detected ? 0 : 1;
  const std::filesystem::path folder(o.out);
  const int frames = static_cast<int>(truth.size()) / o.robots;
  if (o.json) {
    std::printf(
        "{\"frames\": %d, \"width\": %d, \"height\": %d, \"fps\": %g, \"robots\": %d, \"hidden\": "
        "%zu, "
        "\"video\": \"%s\", \"calibration\": \"%s\", \"truth\": \"%s\"}\n",
        frames, o.width, o.height, o.fps, o.robots, hidden, (folder / "video.avi").string().c_str(),
        (folder / "calibration.json").string().c_str(), (folder / "truth.csv").string().c_str());
    return;
  }
  std::printf("rendered %d frames, %dx%d at %g fps, %d robots (%s), pose %s, noise %s, motion %s\n",
              frames, o.width, o.height, o.fps, o.robots,
              o.colors.empty() ? "default colours" : o.colors.c_str(), o.pose.c_str(),
              o.noise.c_str(), o.motion.c_str());
  std::printf("  %s (Motion-JPEG in AVI)\n  %s\n  %s (%zu robot-frames hidden)\n",
              (folder / "video.avi").string().c_str(),
              (folder / "calibration.json").string().c_str(),
              (folder / "truth.csv").string().c_str(), hidden);
}

void setup_render(CLI::App& root) {
  CLI::App& group =
      command_group(root, "camera", "the camera PC: LED tracker, calibration, rendered footage");
  auto o = std::make_shared<RenderOptions>();
  CLI::App* render = group.add_subcommand(
      "render", "render footage of simulated robots with its calibration and ground truth");
  render->add_option("--robots", o->robots, "robots (default 2)")->check(CLI::Range(1, 8));
  render->add_option("--seconds", o->seconds, "length of the clip (default 10)")
      ->check(CLI::Range(0.1, 3600.0));
  render->add_option("--seed", o->seed, "seed of the robots' motion and the noise (default 0)");
  render->add_option("--out", o->out, "folder for video.avi, calibration.json and truth.csv")
      ->required();
  render->add_option("--pose", o->pose, "camera pose: " + camera_pose_names().described_text())
      ->check(camera_pose_names().check());
  render
      ->add_option("--noise", o->noise,
                   "imperfections: " + footage_noises().described_text() + " (default low)")
      ->check(footage_noises().check());
  render->add_option("--motion", o->motion, "how the robots move: wander (default) or cross")
      ->check(CLI::IsMember(robots::vision::motion_names()));
  render->add_option("--size", o->size, "frame size WIDTHxHEIGHT (default 640x480)");
  render->add_option("--fps", o->fps, "frames per second (default 30)")
      ->check(CLI::Range(1.0, 240.0));
  render->add_option("--colors", o->colors,
                     "LED colours, robot 0 first: names or #rrggbb (default palette)");
  render->add_flag("--json", o->json, "print JSON");
  render->callback([o] { run_render(*o); });
}

CORAL_REGISTER_COMMAND("camera render", setup_render);

}  // namespace
}  // namespace coral::apps
