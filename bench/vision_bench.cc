// Camera vision (issue 18): the LED tracker's frames per second at 640×480 and 1280×720 on one
// core, frame → datagram latency (track, encode v1 signed, send over UDP), and accuracy on the
// test clips — beside the straightforward tracker a user would write first: per frame the whole
// image to HSV, cv::inRange per robot colour, cv::findContours, the largest contour's centroid,
// no prediction, no windows (bench/vision_baseline.py is the same in Python).
//
// Usage: vision_bench [--out DIR] [--seconds S]   (renders its clips into DIR, default a temp
// folder, and leaves them there for bench/vision_baseline.py)

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "robots/camera/camera_key.h"
#include "robots/camera/frame_codec.h"
#include "robots/camera/udp.h"
#include "robots/vision/clip_score.h"
#include "robots/vision/footage_clip.h"
#include "robots/vision/led_tracker.h"
#include "robots/vision/video_source.h"

using namespace coral::robots;
using namespace coral::robots::vision;
using Clock = std::chrono::steady_clock;

namespace {

struct Clip {
  std::string name;
  std::filesystem::path folder;
  int robots = 2;
  std::vector<cv::Mat> frames;
  std::vector<TruthRow> truth;
  Calibration calibration;
};

Clip make_clip(const std::filesystem::path& root, const ClipCase& c, cv::Size size) {
  Clip clip;
  clip.name = c.name;
  clip.folder = root / c.name;
  clip.robots = c.robots;
  clip.truth = render_clip(clip_config(c, size), clip.folder);
  clip.calibration = Calibration::load(clip.folder / "calibration.json");
  cv::VideoCapture video = open_video_file((clip.folder / "video.avi").string());
  cv::Mat frame;
  while (video.read(frame)) clip.frames.push_back(frame.clone());
  return clip;
}

// The straightforward tracker: every frame to HSV, one inRange per colour (OpenCV hue is 0..179),
// the largest external contour's centroid through the calibration.
class BaselineTracker {
 public:
  BaselineTracker(const Calibration& calibration, const std::vector<LedColor>& colors)
      : calibration_(calibration), colors_(colors) {}
  void track(const cv::Mat& frame, std::vector<TruthRow>& out, int index) {
    cv::cvtColor(frame, hsv_, cv::COLOR_BGR2HSV);
    for (std::size_t k = 0; k < colors_.size(); ++k) {
      const double hue = colors_[k].hue() / 2.0;
      const double lo = hue - 7, hi = hue + 7;
      cv::inRange(hsv_, cv::Scalar(std::max(lo, 0.0), 102, 70),
                  cv::Scalar(std::min(hi, 179.0), 255, 255), mask_);
      if (lo < 0) {
        cv::inRange(hsv_, cv::Scalar(180 + lo, 102, 70), cv::Scalar(179, 255, 255), wrap_);
        mask_ |= wrap_;
      }
      if (hi > 179) {
        cv::inRange(hsv_, cv::Scalar(0, 102, 70), cv::Scalar(hi - 180, 255, 255), wrap_);
        mask_ |= wrap_;
      }
      std::vector<std::vector<cv::Point>> contours;
      cv::findContours(mask_, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_SIMPLE);
      double best = 0;
      cv::Point2d centre;
      for (const auto& c : contours) {
        const cv::Moments m = cv::moments(c);
        if (m.m00 > best) best = m.m00, centre = {m.m10 / m.m00, m.m01 / m.m00};
      }
      TruthRow r{index, static_cast<int>(k), 0, 0, best >= 4};
      if (r.detected) {
        const cv::Point2d a = calibration_.to_arena(centre);
        r.x = a.x, r.y = a.y;
      }
      out.push_back(r);
    }
  }

 private:
  const Calibration& calibration_;
  std::vector<LedColor> colors_;
  cv::Mat hsv_, mask_, wrap_;
};

template <class F>
double frames_per_second(const Clip& clip, double seconds, F&& each) {
  std::size_t frames = 0;
  const auto start = Clock::now();
  double elapsed = 0;
  do {
    for (std::size_t f = 0; f < clip.frames.size(); ++f) each(clip.frames[f], static_cast<int>(f));
    frames += clip.frames.size();
    elapsed = std::chrono::duration<double>(Clock::now() - start).count();
  } while (elapsed < seconds);
  return static_cast<double>(frames) / elapsed;
}

double percentile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1,
                    static_cast<std::size_t>(std::ceil(q * static_cast<double>(v.size()))) - 1)];
}

}  // namespace

int main(int argc, char** argv) {
  std::filesystem::path out = std::filesystem::temp_directory_path() / "coral_vision_bench";
  double seconds = 2.0;
  for (int i = 1; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--out")) out = argv[i + 1];
    if (!std::strcmp(argv[i], "--seconds")) seconds = std::atof(argv[i + 1]);
  }
  cv::setNumThreads(1);  // one core, for coral and the baseline alike
  std::printf("## Camera vision (issue 18): clips in %s, one core (cv::setNumThreads(1))\n\n",
              out.string().c_str());

  std::printf(
      "### Tracker speed: 8 robots, pose overhead, noise low, decoded frames in memory\n\n");
  std::printf(
      "| frame size | coral tracker fps | ms/frame | baseline (full-frame HSV + inRange + "
      "contours) fps | ratio |\n");
  std::printf("|---|---:|---:|---:|---:|\n");
  for (const cv::Size size : {cv::Size(640, 480), cv::Size(1280, 720)}) {
    const std::string name =
        "speed_" + std::to_string(size.width) + "x" + std::to_string(size.height);
    const Clip clip = make_clip(out, {name, 8, "overhead", "low", "wander", 5}, size);
    TrackerConfig config;
    config.colors = palette_for(8);
    LedTracker tracker(clip.calibration, config);
    double checksum = 0;
    const double fps = frames_per_second(clip, seconds, [&](const cv::Mat& f, int index) {
      for (const auto& r : tracker.track(f, index / 30.0)) checksum += r.x;
    });
    BaselineTracker baseline(clip.calibration, palette_for(8));
    std::vector<TruthRow> rows;
    const double base_fps = frames_per_second(clip, seconds, [&](const cv::Mat& f, int index) {
      rows.clear();
      baseline.track(f, rows, index);
    });
    std::printf("| %dx%d | %.0f | %.3f | %.0f | %.1fx |\n", size.width, size.height, fps,
                1000.0 / fps, base_fps, fps / base_fps);
    if (checksum == 12345.678) std::printf("(checksum)\n");
  }

  std::printf(
      "\n### Frame → datagram latency (640x480, 8 robots: track, v1 encode signed, UDP send to "
      "loopback)\n\n");
  {
    const Clip clip = make_clip(out, {"latency", 8, "overhead", "low", "wander", 5}, {640, 480});
    TrackerConfig config;
    config.colors = palette_for(8);
    LedTracker tracker(clip.calibration, config);
    const camera::CameraKey key("the benchmark's camera key, 32 b");
    camera::UdpReceiver receiver(0, "127.0.0.1");
    camera::UdpSender sender("127.0.0.1", receiver.port());
    std::vector<double> latencies;
    for (int round = 0; round < 4; ++round)
      for (std::size_t f = 0; f < clip.frames.size(); ++f) {
        const auto t0 = Clock::now();
        tracker.track(clip.frames[f], (round * clip.frames.size() + f) / 30.0);
        sender.send(camera::encode_binary(
            tracker.camera_frame(static_cast<std::uint32_t>(round * clip.frames.size() + f + 1), 0),
            &key));
        latencies.push_back(std::chrono::duration<double, std::micro>(Clock::now() - t0).count());
        receiver.receive(std::chrono::milliseconds(0));
      }
    std::printf(
        "| frames | p50 | p99 | max |\n|---:|---:|---:|---:|\n| %zu | %.1f µs | %.1f µs | %.1f µs "
        "|\n",
        latencies.size(), percentile(latencies, 0.5), percentile(latencies, 0.99),
        *std::max_element(latencies.begin(), latencies.end()));
  }

  std::printf(
      "\n### Accuracy on the test clips (robots/vision/vision_test.cc's; from their MJPG "
      "video)\n\n");
  std::printf(
      "| clip | coral: mean / p95 / max error (units) | swaps | hidden (detected) | missed | "
      "baseline: mean / p95 / max | swaps | hidden detected | missed |\n");
  std::printf("|---|---|---:|---:|---:|---|---:|---:|---:|\n");
  for (const ClipCase& c : test_clips()) {
    const Clip clip = make_clip(out, c, {640, 480});
    TrackerConfig config;
    config.colors = palette_for(c.robots);
    LedTracker tracker(clip.calibration, config);
    BaselineTracker baseline(clip.calibration, palette_for(c.robots));
    std::vector<TruthRow> fixes, base;
    for (std::size_t f = 0; f < clip.frames.size(); ++f) {
      for (const auto& r : tracker.track(clip.frames[f], f / 30.0))
        fixes.push_back({static_cast<int>(f), r.id, r.x, r.y, r.detected});
      baseline.track(clip.frames[f], base, static_cast<int>(f));
    }
    const ClipScore s = score_fixes(clip.truth, fixes), b = score_fixes(clip.truth, base);
    std::printf(
        "| %s | %.2f / %.2f / %.2f | %zu | %zu (%zu) | %zu | %.2f / %.2f / %.2f | %zu | %zu | %zu "
        "|\n",
        c.name.c_str(), s.mean_error, s.p95_error, s.max_error, s.swaps, s.hidden,
        s.hidden_detected, s.missed, b.mean_error, b.p95_error, b.max_error, b.swaps,
        b.hidden_detected, b.missed);
  }
  return 0;
}
