// coral camera calibrate: the camera's homography to the arena from four or more known points
// or from ArUco markers at known positions (robots/vision/calibration.h), written as
// calibration.json for `coral camera track`.

#include <cstdio>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

#include "apps/command.h"
#include "core/error.h"
#include "robots/vision/aruco_calibration.h"
#include "robots/vision/calibration.h"
#include "robots/vision/footage.h"
#include "robots/vision/video_source.h"

namespace coral::apps {
namespace {

struct CalibrateOptions {
  std::string image, points, aruco, lens, out = "calibration.json";
  bool json = false;
};

/// The picture in `path`: an image file, or the first frame of a video; throws core::Error
/// naming the file.
cv::Mat read_picture(const std::string& path) {
  cv::Mat picture = cv::imread(path, cv::IMREAD_COLOR);
  if (picture.empty()) {
    cv::VideoCapture video = robots::vision::open_video_file(path);
    if (video.isOpened()) video.read(picture);
  }
  if (picture.empty())
    throw core::Error(path + ": cannot be read as an image (PNG, JPEG, …) or a video",
                      "give a picture the camera took");
  return picture;
}

void run_calibrate(const CalibrateOptions& o) {
  using namespace robots::vision;
  if (o.points.empty() == o.aruco.empty())
    throw CLI::ValidationError("--points", "give either --points or --aruco");
  std::vector<PointPair> pairs;
  std::vector<MarkerPosition> layout;
  if (!o.points.empty()) {
    try {
      pairs = parse_point_pairs(o.points);
    } catch (const core::Error& e) {
      throw CLI::ValidationError("--points", e.what());
    }
    if (pairs.size() < 4)
      throw CLI::ValidationError(
          "--points", std::to_string(pairs.size()) + " point pairs; a homography needs 4 or more");
  } else {
    try {
      layout = o.aruco == "rendered" ? rendered_marker_layout() : parse_marker_positions(o.aruco);
    } catch (const core::Error& e) {
      throw CLI::ValidationError("--aruco", e.what());
    }
  }
  const cv::Mat picture = read_picture(o.image);
  std::optional<Lens> lens;
  if (!o.lens.empty()) {
    lens = Calibration::load(o.lens).lens();
    if (!lens)
      throw core::Error(o.lens + ": has no camera_matrix and distortion to take the lens from");
  }
  if (!layout.empty()) {
    try {
      pairs = aruco_point_pairs(picture, layout);
    } catch (const core::Error& e) {
      throw core::Error(o.image + ": " + e.what());
    }
  }
  for (const auto& p : pairs) {
    if (p.image.x < 0 || p.image.y < 0 || p.image.x > picture.cols - 1 ||
        p.image.y > picture.rows - 1)
      throw CLI::ValidationError(
          "--points", "pixel (" + std::to_string(p.image.x) + ", " + std::to_string(p.image.y) +
                          ") is outside the " + std::to_string(picture.cols) + "x" +
                          std::to_string(picture.rows) + " image " + o.image);
  }
  Calibration calibration = Calibration::from_points(picture.size(), pairs, lens);
  calibration.markers = layout;
  calibration.save(o.out);
  const double rms = calibration.rms_error(pairs);
  if (o.json) {
    std::printf(
        "{\"points\": %zu, \"rms_error\": %.6f, \"width\": %d, \"height\": %d, \"out\": \"%s\"}\n",
        pairs.size(), rms, picture.cols, picture.rows, o.out.c_str());
    return;
  }
  std::printf("homography from %zu %s, rms error %.3f arena units; %dx%d; wrote %s\n", pairs.size(),
              layout.empty() ? "points" : "ArUco markers", rms, picture.cols, picture.rows,
              o.out.c_str());
}

void setup_calibrate(CLI::App& root) {
  CLI::App& group =
      command_group(root, "camera", "the camera PC: LED tracker, calibration, rendered footage");
  auto o = std::make_shared<CalibrateOptions>();
  CLI::App* calibrate = group.add_subcommand(
      "calibrate", "the homography from image to arena, from known points or ArUco markers");
  calibrate
      ->add_option("--image", o->image,
                   "a picture from the camera (image file, or a video's first frame)")
      ->required();
  calibrate->add_option("--points", o->points,
                        "\"u,v=x,y;...\": four or more pixels and the arena points they show");
  calibrate->add_option(
      "--aruco", o->aruco,
      "\"id=x,y;...\": DICT_4X4_50 markers and the arena positions of their centres "
      "(\"rendered\": the layout of coral camera render)");
  calibrate
      ->add_option("--lens", o->lens,
                   "take the camera matrix and distortion from this calibration file")
      ->check(CLI::ExistingFile);
  calibrate->add_option("--out", o->out,
                        "the calibration file to write (default calibration.json)");
  calibrate->add_flag("--json", o->json, "print JSON");
  calibrate->callback([o] { run_calibrate(*o); });
}

CORAL_REGISTER_COMMAND("camera calibrate", setup_calibrate);

}  // namespace
}  // namespace coral::apps
