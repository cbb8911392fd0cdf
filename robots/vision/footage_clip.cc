#include "robots/vision/footage_clip.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include <opencv2/videoio.hpp>

#include "core/error.h"
#include "core/rng.h"

namespace coral::robots::vision {

namespace {

constexpr int kRollSpeed = 25;          // Sphero speed units (about 80 arena units/s)
constexpr double kControlPeriod = 0.1;  // seconds between steering commands
constexpr double kCrossOffset = 6.0;    // half the sideways distance of the crossing robots

double uniform(std::uint64_t seed, std::uint64_t index, double lo, double hi) {
  return core::Rng::stream(seed, "footage-motion", index).uniform(lo, hi);
}

}  // namespace

const std::vector<ClipCase>& test_clips() {
  static const std::vector<ClipCase> clips = {
      {"two_overhead_low", 2, "overhead", "low", "wander", 10},
      {"eight_oblique_high", 8, "oblique", "high", "wander", 10},
      {"two_cross_overhead_high", 2, "overhead", "high", "cross", 8},
      {"eight_cross_oblique_low", 8, "oblique", "low", "cross", 8}};
  return clips;
}

FootageNoise footage_noise(const std::string& name) {
  if (name == "none") return FootageNoise::none();
  if (name == "low") return FootageNoise::low();
  if (name == "high") return FootageNoise::high();
  throw core::Error("unknown footage noise \"" + name + "\"", "use none, low or high");
}

ClipConfig clip_config(const ClipCase& clip, cv::Size size) {
  ClipConfig c;
  c.robots = clip.robots;
  c.seconds = clip.seconds;
  c.motion = clip.motion;
  c.seed = 11;
  c.scene.pose = camera_pose(clip.pose);
  c.scene.noise = footage_noise(clip.noise);
  c.scene.colors = palette_for(clip.robots);
  c.scene.size = size;
  c.scene.seed = 11;
  return c;
}

const std::vector<std::string>& motion_names() {
  static const std::vector<std::string> names = {"wander", "cross"};
  return names;
}

std::vector<sim::Vec2> MotionScript::starts(const ClipConfig& config) {
  std::vector<sim::Vec2> out;
  core::Rng rng = core::Rng::stream(config.seed, "footage-starts");
  for (int k = 0; k < config.robots; ++k) {
    if (config.motion == "cross" && k < 2) {
      out.push_back(k == 0 ? sim::Vec2{60, 200 - kCrossOffset}
                           : sim::Vec2{340, 200 + kCrossOffset});
      continue;
    }
    for (int attempt = 0;; ++attempt) {
      const sim::Vec2 p{rng.uniform(30, 370), rng.uniform(30, 370)};
      bool apart = std::fabs(p.y - 200) > 25 || config.motion != "cross";
      for (const auto& q : out) apart = apart && (p - q).norm() > 40;
      if (apart || attempt > 1000) {
        out.push_back(p);
        break;
      }
    }
  }
  return out;
}

MotionScript::MotionScript(const ClipConfig& config, sim::RobotSimulator& simulator)
    : config_(config), simulator_(simulator), robots_(static_cast<std::size_t>(config.robots)) {
  bool known = false;
  for (const auto& name : motion_names()) known = known || name == config.motion;
  if (!known) throw core::Error("unknown motion \"" + config.motion + "\"", "use wander or cross");
  for (std::size_t k = 0; k < robots_.size(); ++k)
    robots_[k].waypoint = simulator.state(static_cast<int>(k)).position;
}

void MotionScript::steer(int robot, double time) {
  Robot& r = robots_[static_cast<std::size_t>(robot)];
  const sim::Vec2 at = simulator_.state(robot).position;
  const sim::SimTime now = sim::SimTime(static_cast<std::int64_t>(time * 1e9));
  if (config_.motion == "cross" && robot < 2) {
    // Head-on along y = 200 ∓ offset; turn at the ends.
    const double y = 200 + (robot == 0 ? -kCrossOffset : kCrossOffset);
    if (r.waypoint.y != y || (at - r.waypoint).norm() < 10)
      r.waypoint = {at.x < 200 ? 340.0 : 60.0, y};
  } else {
    if (time < r.pause_until) {
      simulator_.stop(robot, now);
      return;
    }
    if ((at - r.waypoint).norm() < 12) {
      r.waypoint = {uniform(config_.seed, ++draws_, 25, 375),
                    uniform(config_.seed, ++draws_, 25, 375)};
      if (uniform(config_.seed, ++draws_, 0, 1) < 0.3) {
        r.pause_until = time + uniform(config_.seed, ++draws_, 0.3, 0.9);
        simulator_.stop(robot, now);
        return;
      }
    }
  }
  simulator_.roll(robot, kRollSpeed, sim::heading_of(r.waypoint - at), now);
}

void MotionScript::run_until(double time) {
  while (next_control_ <= time) {
    for (int k = 0; k < config_.robots; ++k) steer(k, next_control_);
    next_control_ += kControlPeriod;
  }
  simulator_.advance_to(sim::SimTime(static_cast<std::int64_t>(time * 1e9)));
}

std::vector<TruthRow> render_clip(const ClipConfig& config, const std::filesystem::path& folder) {
  core::require(config.robots >= 1 && config.robots <= static_cast<int>(config.scene.colors.size()),
                "render: " + std::to_string(config.robots) + " robots but " +
                    std::to_string(config.scene.colors.size()) + " LED colours");
  core::require(config.seconds > 0 && config.fps > 0, "render: seconds and fps must be positive");
  std::error_code error;
  std::filesystem::create_directories(folder, error);
  if (error) throw core::Error(folder.string() + ": cannot create the folder: " + error.message());
  sim::RobotSimulator simulator({}, MotionScript::starts(config));
  MotionScript script(config, simulator);
  FootageRenderer renderer(config.scene);
  renderer.calibration().save(folder / "calibration.json");

  const auto video_path = folder / "video.avi";
  cv::VideoWriter writer(video_path.string(), cv::CAP_OPENCV_MJPEG,
                         cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), config.fps,
                         config.scene.size);
  if (!writer.isOpened())
    throw core::Error(video_path.string() + ": OpenCV cannot write Motion-JPEG AVI here");
  writer.set(cv::VIDEOWRITER_PROP_QUALITY, 95);
  const auto truth_path = folder / "truth.csv";
  std::ofstream truth(truth_path);
  if (!truth) throw core::Error(truth_path.string() + ": cannot be written");
  truth << "frame,robot,x,y,detected\n";

  std::vector<TruthRow> rows;
  const int frames = static_cast<int>(std::lround(config.seconds * config.fps));
  std::vector<sim::RobotState> states(static_cast<std::size_t>(config.robots));
  std::vector<bool> visible;
  cv::Mat frame;
  char line[96];
  for (int f = 0; f < frames; ++f) {
    const double t = f / config.fps;
    script.run_until(t);
    for (int k = 0; k < config.robots; ++k)
      states[static_cast<std::size_t>(k)] = simulator.state(k);
    renderer.render(t, states, frame, visible);
    writer.write(frame);
    for (int k = 0; k < config.robots; ++k) {
      const TruthRow row{f, k, states[static_cast<std::size_t>(k)].position.x,
                         states[static_cast<std::size_t>(k)].position.y,
                         static_cast<bool>(visible[static_cast<std::size_t>(k)])};
      std::snprintf(line, sizeof line, "%d,%d,%.3f,%.3f,%d\n", row.frame, row.robot, row.x, row.y,
                    row.detected ? 1 : 0);
      truth << line;
      rows.push_back(row);
    }
  }
  writer.release();
  truth.close();
  if (!truth) throw core::Error(truth_path.string() + ": writing failed");
  return rows;
}

std::vector<TruthRow> read_fixes_csv(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw core::Error(path.string() + ": cannot be read");
  std::string line;
  if (!std::getline(in, line) || line.rfind("frame,robot,x,y,detected", 0) != 0)
    throw core::Error(path.string() + ": line 1 is not the header frame,robot,x,y,detected");
  std::vector<TruthRow> rows;
  for (int number = 2; std::getline(in, line); ++number) {
    if (line.empty()) continue;
    std::vector<std::string> cells;
    std::stringstream s(line);
    std::string cell;
    while (std::getline(s, cell, ',')) cells.push_back(cell);
    if (cells.size() == 4) cells.emplace_back();  // "…,x,y," never: detected is last
    if (cells.size() != 5)
      throw core::Error(path.string() + ": line " + std::to_string(number) + " has " +
                        std::to_string(cells.size()) + " fields, not 5");
    try {
      TruthRow r;
      r.frame = std::stoi(cells[0]);
      r.robot = std::stoi(cells[1]);
      r.detected = std::stoi(cells[4]) != 0;
      if (!cells[2].empty()) r.x = std::stod(cells[2]);
      if (!cells[3].empty()) r.y = std::stod(cells[3]);
      rows.push_back(r);
    } catch (const std::exception&) {
      throw core::Error(path.string() + ": line " + std::to_string(number) +
                        " is not numbers: " + line);
    }
  }
  return rows;
}

}  // namespace coral::robots::vision
