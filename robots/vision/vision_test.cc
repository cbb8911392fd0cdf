// robots/vision: colours, calibration (points, ArUco, the file), the Kalman filter, and the
// tracker on rendered clips read back from their video (2 and 8 robots, two poses, noise and
// blur, a hand, robots passing close), scored against the clips' truth.

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>
#include <opencv2/calib3d.hpp>
#include <opencv2/videoio.hpp>
#include <opencv2/videoio/registry.hpp>

#include "core/error.h"
#include "robots/vision/aruco_calibration.h"
#include "robots/vision/calibration.h"
#include "robots/vision/clip_score.h"
#include "robots/vision/footage_clip.h"
#include "robots/vision/kalman.h"
#include "robots/vision/led_tracker.h"
#include "robots/vision/video_source.h"

namespace coral::robots::vision {
namespace {

std::filesystem::path temp_folder(const std::string& name) {
  const auto path = std::filesystem::temp_directory_path() /
                    ("coral_vision_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(path);
  std::filesystem::create_directories(path);
  return path;
}

// Largest distance, over a grid on the arena, between where two calibrations put one pixel.
double largest_disagreement(const Calibration& a, const Calibration& b) {
  double worst = 0;
  for (double x = 0; x <= 400; x += 20)
    for (double y = 0; y <= 400; y += 20) {
      const cv::Point2d pixel = a.to_undistorted_image({x, y});
      worst =
          std::max(worst, cv::norm(b.to_arena(b.lens() ? distort_pixel(*b.lens(), pixel) : pixel) -
                                   cv::Point2d(x, y)));
    }
  return worst;
}

TEST(LedColor, PaletteHuesAreApartAndParsed) {
  EXPECT_EQ(default_palette()[0].name, "green");  // the legacy format's first robot
  EXPECT_EQ(default_palette()[1].name, "red");
  EXPECT_GE(smallest_hue_gap(default_palette()), 29.5);  // orange is (255, 128, 0)
  EXPECT_NEAR(parse_led_color("green").hue(), 120.0, 1e-9);
  EXPECT_NEAR(parse_led_color("#0000ff").hue(), 240.0, 1e-9);
  EXPECT_EQ(parse_led_colors("red,#00ff00").size(), 2u);
  EXPECT_THROW(parse_led_color("mauve"), core::Error);
  EXPECT_THROW(parse_led_color("#808080"), core::Error);  // grey has no hue to track
  EXPECT_THROW(palette_for(9), core::Error);
  EXPECT_NEAR(hue_distance(350, 10), 20.0, 1e-9);
}

TEST(Calibration, KnownPointsRecoverTheHomographyWithinHalfAUnit) {
  for (const char* pose : {"overhead", "oblique"}) {
    const CameraModel camera(camera_pose(pose), {640, 480});
    const Calibration truth({640, 480}, camera.homography(0));
    cv::RNG rng(7);
    std::vector<PointPair> pairs;
    for (const cv::Point2d p : {cv::Point2d(0, 0),
                                {400, 0},
                                {400, 400},
                                {0, 400},
                                {200, 200},
                                {100, 300},
                                {300, 100},
                                {50, 200}}) {
      const cv::Point2d pixel = camera.project_undistorted({p.x, p.y, 0});
      pairs.push_back(
          {pixel + cv::Point2d(rng.gaussian(0.1), rng.gaussian(0.1)), p});  // clicked to 0.1 px
    }
    const Calibration fitted = Calibration::from_points({640, 480}, pairs);
    EXPECT_LT(largest_disagreement(truth, fitted), 0.5) << pose;
    EXPECT_LT(fitted.rms_error(pairs), 0.5) << pose;
  }
}

TEST(Calibration, RefusesTooFewOrCollinearPoints) {
  std::vector<PointPair> three = {{{0, 0}, {0, 0}}, {{10, 0}, {100, 0}}, {{0, 10}, {0, 100}}};
  EXPECT_THROW(Calibration::from_points({640, 480}, three), core::Error);
  std::vector<PointPair> line = {{{0, 0}, {0, 0}},
                                 {{10, 0}, {100, 0}},
                                 {{20, 0}, {200, 0}},
                                 {{30, 0}, {300, 0}},
                                 {{40, 1}, {400, 0}}};
  EXPECT_THROW(Calibration::from_points({640, 480}, line), core::Error);
}

TEST(Calibration, ParsesPointsAndMarkers) {
  const auto pairs = parse_point_pairs(" 10,20=0,0; 30.5,40=400,0 ;");
  ASSERT_EQ(pairs.size(), 2u);
  EXPECT_EQ(pairs[1].image, cv::Point2d(30.5, 40));
  EXPECT_EQ(pairs[1].arena, cv::Point2d(400, 0));
  EXPECT_THROW(parse_point_pairs("10,20=0"), core::Error);
  EXPECT_THROW(parse_point_pairs("10,x=0,0"), core::Error);
  const auto markers = parse_marker_positions("0=-28,-28;3=-28,428");
  ASSERT_EQ(markers.size(), 2u);
  EXPECT_EQ(markers[1].id, 3);
  EXPECT_EQ(parse_marker_positions(format_marker_positions(markers)).size(), 2u);
  EXPECT_THROW(parse_marker_positions("a=1,2"), core::Error);
}

TEST(Calibration, FileRoundTripAndErrorsNameTheField) {
  const auto folder = temp_folder("calibration");
  const CameraModel camera(camera_pose("oblique"), {640, 480});
  Calibration c({640, 480}, camera.homography(0), camera.lens());
  c.markers = rendered_marker_layout();
  c.save(folder / "c.json");
  const Calibration back = Calibration::load(folder / "c.json");
  EXPECT_LT(largest_disagreement(c, back), 1e-6);
  ASSERT_TRUE(back.lens().has_value());
  EXPECT_EQ(back.markers.size(), 4u);
  std::ofstream(folder / "bad.json") << R"({"format": "coral-camera-calibration", "version": 1,
      "image": {"width": 640, "height": 480}, "homography": [[1, 0], [0, 1, 0], [0, 0, 1]]})";
  try {
    Calibration::load(folder / "bad.json");
    FAIL() << "no error";
  } catch (const core::Error& e) {
    EXPECT_NE(std::string(e.what()).find("bad.json"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("homography"), std::string::npos) << e.what();
  }
  std::filesystem::remove_all(folder);
}

TEST(Calibration, UndistortInvertsTheLensAsOpenCvDoes) {
  const CameraModel camera(camera_pose("oblique"), {640, 480});
  const Lens& lens = camera.lens();
  for (const cv::Point2d p : {cv::Point2d(10, 10), {320, 240}, {600, 50}, {630, 470}}) {
    const cv::Point2d d = distort_pixel(lens, p);
    EXPECT_LT(cv::norm(undistort_pixel(lens, d) - p), 1e-3);
    std::vector<cv::Point2d> in{d}, out;
    cv::undistortPoints(in, out, cv::Mat(lens.camera_matrix),
                        cv::Mat(1, 5, CV_64F, const_cast<double*>(lens.distortion.data())),
                        cv::noArray(), cv::Mat(lens.camera_matrix));
    EXPECT_LT(cv::norm(out[0] - undistort_pixel(lens, d)),
              2e-3);  // OpenCV stops after 5 iterations
  }
}

TEST(Calibration, ArucoMarkersOfARenderedFrame) {
  for (const char* pose : {"overhead", "oblique"}) {
    SceneConfig scene;
    scene.pose = camera_pose(pose);
    scene.colors = palette_for(2);
    FootageRenderer renderer(scene);
    cv::Mat frame;
    std::vector<bool> visible;
    std::vector<sim::RobotState> robots(2);
    robots[0].position = {100, 100};
    robots[1].position = {300, 300};
    renderer.render(0.0, robots, frame, visible);
    const auto pairs = aruco_point_pairs(frame, rendered_marker_layout());
    ASSERT_EQ(pairs.size(), 4u) << pose;
    const Calibration fitted =
        Calibration::from_points(frame.size(), pairs, renderer.camera().lens());
    EXPECT_LT(largest_disagreement(renderer.calibration(), fitted), 1.0) << pose;
    // Without those markers in the layout: an error that names the missing ones.
    EXPECT_THROW(aruco_point_pairs(frame, {{7, {0, 0}}, {8, {1, 1}}}), core::Error);
  }
}

TEST(Kalman, FollowsConstantVelocityAndReportsUncertainty) {
  KalmanConfig config;
  config.acceleration_density =
      100;  // a smooth target (the tracker's default follows a Sphero's jerks)
  ConstantVelocityKalman k(config);
  cv::RNG rng(3);
  for (int i = 0; i <= 60; ++i) {
    const double t = i / 30.0;
    if (i > 0) k.predict(1 / 30.0);
    k.update(10 + 90 * t + rng.gaussian(0.5), 20 - 30 * t + rng.gaussian(0.5));
  }
  EXPECT_NEAR(k.x(), 190, 1.5);
  EXPECT_NEAR(k.vx(), 90, 15);
  EXPECT_NEAR(k.vy(), -30, 15);
  const double settled = k.position_stddev();
  EXPECT_GT(settled, 0.05);
  EXPECT_LT(settled, 1.0);
  k.predict(0.5);  // no measurement for half a second: much less certain
  EXPECT_GT(k.position_stddev(), 5 * settled);
}

// Tracks the clip in `folder` from its video; the fixes as rows.
std::vector<TruthRow> track_clip(const std::filesystem::path& folder, int robots) {
  cv::VideoCapture video = open_video_file((folder / "video.avi").string());
  EXPECT_TRUE(video.isOpened());
  TrackerConfig config;
  config.colors = palette_for(robots);
  LedTracker tracker(Calibration::load(folder / "calibration.json"), config);
  const double fps = video.get(cv::CAP_PROP_FPS);
  std::vector<TruthRow> fixes;
  cv::Mat frame;
  for (int f = 0; video.read(frame); ++f) {
    for (const auto& r : tracker.track(frame, f / fps))
      fixes.push_back({f, r.id, r.x, r.y, r.detected});
  }
  return fixes;
}

class RenderedClip : public ::testing::TestWithParam<ClipCase> {};

TEST_P(RenderedClip, TrackerMeetsTheAccuracyTargets) {
  const ClipCase& c = GetParam();
  const auto folder = temp_folder(c.name);
  const auto truth = render_clip(clip_config(c), folder);
  ASSERT_EQ(truth.size(), static_cast<std::size_t>(std::lround(c.seconds * 30)) * c.robots);
  const ClipScore s = score_fixes(truth, track_clip(folder, c.robots));
  std::printf("%s: %s\n", c.name.c_str(), s.summary().c_str());
  EXPECT_EQ(s.robot_frames, truth.size());
  EXPECT_LE(s.mean_error, 2.0);
  EXPECT_LE(s.p95_error, 5.0);
  EXPECT_EQ(s.swaps, 0u);
  EXPECT_EQ(s.hidden_detected, 0u);  // every occluded robot-frame reported not detected
  EXPECT_LE(static_cast<double>(s.missed), 0.03 * static_cast<double>(s.robot_frames - s.hidden));
  if (c.noise != "none") {
    EXPECT_GT(s.hidden, 0u);  // the hand did hide robots
  }
  std::filesystem::remove_all(folder);
}

INSTANTIATE_TEST_SUITE_P(Clips, RenderedClip, ::testing::ValuesIn(test_clips()),
                         [](const auto& info) { return info.param.name; });

// coral's footage opens with the one back-end of video_source.h, frame for frame, and so it does
// with OpenCV's own Motion-JPEG reader (the back-end without FFmpeg); a file that is not a
// video, or none, is not opened.
TEST(VideoSource, OpensCoralsFootageWithItsOneBackEndOnly) {
  const auto folder = temp_folder("video_source");
  ClipConfig config = clip_config(test_clips().front());
  config.seconds = 0.5;
  render_clip(config, folder);
  const std::string video = (folder / "video.avi").string();
  for (const bool own_reader : {false, true}) {
    const cv::VideoCaptureAPIs backend = own_reader ? cv::CAP_OPENCV_MJPEG : video_file_backend();
    cv::VideoCapture capture =
        own_reader ? cv::VideoCapture(video, cv::CAP_OPENCV_MJPEG) : open_video_file(video);
    ASSERT_TRUE(capture.isOpened()) << backend;
    EXPECT_EQ(capture.getBackendName(), cv::videoio_registry::getBackendName(backend));
    EXPECT_EQ(capture.get(cv::CAP_PROP_FPS), 30.0);
    int frames = 0;
    for (cv::Mat frame; capture.read(frame); ++frames) {
      EXPECT_EQ(frame.size(), cv::Size(640, 480));
      EXPECT_EQ(frame.type(), CV_8UC3);
    }
    EXPECT_EQ(frames, 15) << backend;
  }
  const auto text = folder / "notavideo.avi";
  std::ofstream(text) << "this is not a video\n";
  EXPECT_FALSE(open_video_file(text.string()).isOpened());
  EXPECT_FALSE(open_video_file((folder / "missing.avi").string()).isOpened());
  std::filesystem::remove_all(folder);
}

TEST(LedTracker, RefusesAFrameOfAnotherSize) {
  TrackerConfig config;
  config.colors = palette_for(2);
  LedTracker tracker(Calibration({640, 480}, cv::Matx33d::eye()), config);
  cv::Mat small(240, 320, CV_8UC3, cv::Scalar::all(0));
  EXPECT_THROW(tracker.track(small, 0), core::Error);
  config.colors = {parse_led_color("red"), parse_led_color("#ff1000")};
  EXPECT_THROW(LedTracker(Calibration({640, 480}, cv::Matx33d::eye()), config), core::Error);
}

TEST(LedTracker, EmptyArenaReportsNothingDetected) {
  SceneConfig scene;
  scene.pose = camera_pose("overhead");
  scene.colors = palette_for(2);
  scene.noise = FootageNoise::high();
  FootageRenderer renderer(scene);
  TrackerConfig config;
  config.colors = palette_for(2);
  LedTracker tracker(renderer.calibration(), config);
  cv::Mat frame;
  std::vector<bool> visible;
  for (int f = 0; f < 30; ++f) {
    renderer.render(f / 30.0, {}, frame, visible);
    for (const auto& r : tracker.track(frame, f / 30.0)) EXPECT_FALSE(r.detected) << f;
  }
}

}  // namespace
}  // namespace coral::robots::vision
