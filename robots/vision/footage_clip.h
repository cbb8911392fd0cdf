#pragma once
/// \file
/// `coral camera render`: a clip of the robot simulator seen by a rendered camera (footage.h),
/// with its answers. Writes into a folder:
///   video.avi         Motion-JPEG in AVI, which OpenCV writes and reads with its own built-in
///                     codec (no FFmpeg or GStreamer needed), quality 95;
///   calibration.json  the camera's calibration (calibration.h), lens and ArUco layout included;
///   truth.csv         `frame,robot,x,y,detected`: every robot's true position at every frame,
///                     detected 0 when its LED is hidden (under the hand or out of view).
/// The robots move as the simulator moves them under a script: "wander" (each rolls towards
/// random waypoints and pauses now and then) or "cross" (robots 0 and 1 drive head-on along
/// the middle of the arena, 12 units apart sideways, and pass each other again and again; the
/// others wander). The same seed gives the same clip.

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "robots/sim/robot_simulator.h"
#include "robots/vision/footage.h"

namespace coral::robots::vision {

struct ClipConfig {
  SceneConfig scene;
  int robots = 2;
  double seconds = 10;
  double fps = 30;
  std::string motion = "wander";  ///< "wander" or "cross"
  std::uint64_t seed = 0;
};

/// A named clip of the test suite (robots/vision/vision_test.cc) and the benchmark.
struct ClipCase {
  std::string name;
  int robots = 2;
  std::string pose, noise, motion;  ///< camera_pose(), FootageNoise none|low|high, motion
  double seconds = 10;
};

/// The test clips: 2 and 8 robots, both poses, low and high noise, robots crossing.
const std::vector<ClipCase>& test_clips();
/// The configuration of `clip` (seed 11 for the motion and the noise) at frame size `size`.
ClipConfig clip_config(const ClipCase& clip, cv::Size size = {640, 480});
/// The footage noise `name` (none, low, high); throws core::Error for another name.
FootageNoise footage_noise(const std::string& name);

/// One frame's truth for one robot.
struct TruthRow {
  int frame = 0, robot = 0;
  double x = 0, y = 0;
  bool detected = true;
};

/// Moves the simulated robots of a clip (the script of ClipConfig::motion).
class MotionScript {
 public:
  MotionScript(const ClipConfig& config, sim::RobotSimulator& simulator);
  /// Where the robots start.
  static std::vector<sim::Vec2> starts(const ClipConfig& config);
  /// Sends the roll and stop commands due up to `time` seconds and advances the simulator.
  void run_until(double time);

 private:
  struct Robot {
    sim::Vec2 waypoint;
    double pause_until = 0;
  };
  void steer(int robot, double time);

  const ClipConfig& config_;
  sim::RobotSimulator& simulator_;
  std::vector<Robot> robots_;
  double next_control_ = 0;
  std::uint64_t draws_ = 0;
};

/// The script names of ClipConfig::motion.
const std::vector<std::string>& motion_names();

/// Renders the clip into `folder` (created); returns the truth it wrote. Throws core::Error
/// naming the file when one cannot be written.
std::vector<TruthRow> render_clip(const ClipConfig& config, const std::filesystem::path& folder);

/// Reads a truth.csv (or a tracker's CSV: the same columns; rows not detected may leave x and y
/// empty); throws core::Error naming the file and the line that is malformed.
std::vector<TruthRow> read_fixes_csv(const std::filesystem::path& path);

}  // namespace coral::robots::vision
