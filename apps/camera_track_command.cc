// coral camera track: the camera PC of SPEC §6.3 — reads frames from a video file or a V4L2
// camera, tracks the robots' LEDs (robots/vision/led_tracker.h), writes each frame's fixes to a
// CSV, broadcasts them in the thesis' legacy datagram or coral's v1 (signed with --camera-key),
// prints a status line, and stops cleanly on SIGINT or SIGTERM.

#include <algorithm>
#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <memory>
#include <thread>

#include <unistd.h>

#include <opencv2/highgui.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "apps/camera_options.h"
#include "apps/command.h"
#include "core/error.h"
#include "robots/camera/frame_codec.h"
#include "robots/camera/udp.h"
#include "robots/vision/clip_score.h"
#include "robots/vision/led_tracker.h"
#include "robots/vision/video_source.h"

namespace coral::apps {
namespace {

std::atomic<bool> stop_requested{false};
extern "C" void request_stop(int) { stop_requested.store(true); }

struct TrackOptions {
  std::string video, device, calibration, broadcast, address = robots::camera::kLocalBroadcast, csv,
                                                     camera_key, colors, truth;
  int robots = 2, max_frames = 0;
  std::uint16_t port = robots::camera::kDefaultCameraPort;
  bool show = false, realtime = false, json = false;
};

// The percentile `q` of `values` (sorted in place), in milliseconds.
double percentile(std::vector<double>& values, double q) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  const auto k = static_cast<std::size_t>(std::ceil(q * static_cast<double>(values.size())));
  return values[std::clamp<std::size_t>(k, 1, values.size()) - 1];
}

// Overlays the fixes on the frame for --show.
void draw_fixes(cv::Mat& frame, const std::vector<robots::vision::TrackedRobot>& robots,
                const std::vector<robots::vision::LedColor>& colors) {
  for (const auto& r : robots) {
    if (!r.detected) continue;
    const auto& c = colors[r.id];
    const cv::Point at(static_cast<int>(r.pixel.x), static_cast<int>(r.pixel.y));
    cv::circle(frame, at, 10, cv::Scalar(c.blue, c.green, c.red), 1, cv::LINE_AA);
    cv::putText(frame, std::to_string(r.id), at + cv::Point(12, 4), cv::FONT_HERSHEY_SIMPLEX, 0.4,
                cv::Scalar(255, 255, 255), 1, cv::LINE_AA);
  }
}

void run_track(const TrackOptions& o) {
  using namespace robots;
  if (o.video.empty() == o.device.empty())
    throw CLI::ValidationError("--video", "give either --video FILE or --device /dev/videoN");
  if (o.broadcast == "legacy" && !o.camera_key.empty())
    throw CLI::ValidationError("--camera-key",
                               "the legacy format cannot be signed: use --broadcast v1");
  const auto colors = led_colors(o.colors, o.robots);
  std::optional<camera::CameraKey> key;
  if (!o.camera_key.empty()) key = camera::CameraKey::load(o.camera_key);

  const std::string source = o.video.empty() ? o.device : o.video;
  // One back-end each (video_source.h): nothing else is probed, so a bad file prints only
  // coral's line below.
  cv::VideoCapture capture =
      o.video.empty() ? vision::open_camera_device(o.device) : vision::open_video_file(o.video);
  cv::Mat frame;
  if (!capture.isOpened() || !capture.read(frame) || frame.empty() || frame.type() != CV_8UC3) {
    if (o.video.empty())
      throw core::Error(source + ": cannot be read as a V4L2 camera",
                        "check the device and that no other program holds it");
    throw core::Error(source + ": cannot be read as a video",
                      vision::video_file_backend() == cv::CAP_FFMPEG
                          ? "give a video FFmpeg reads: MP4, Matroska, the Motion-JPEG AVI of "
                            "coral camera render, …"
                          : "give a Motion-JPEG AVI, as coral camera render writes: this OpenCV "
                            "reads no other video without FFmpeg");
  }
  const double file_fps = o.video.empty() ? 0.0 : capture.get(cv::CAP_PROP_FPS);
  const double fps = file_fps > 0 ? file_fps : 30.0;

  vision::Calibration calibration(frame.size(), cv::Matx33d::eye());
  if (!o.calibration.empty()) {
    calibration = vision::Calibration::load(o.calibration);
    if (calibration.image_size() != frame.size())
      throw core::Error(
          o.calibration + ": calibrated for " + std::to_string(calibration.image_size().width) +
              "x" + std::to_string(calibration.image_size().height) + ", but " + source + " has " +
              std::to_string(frame.cols) + "x" + std::to_string(frame.rows) + " frames",
          "calibrate at the resolution the camera records");
  } else {
    std::fprintf(stderr, "coral camera track: no --calibration: positions are in pixels\n");
  }
  vision::TrackerConfig config;
  config.colors = colors;
  vision::LedTracker tracker(calibration, config);

  std::unique_ptr<camera::UdpSender> sender;
  if (!o.broadcast.empty()) sender = std::make_unique<camera::UdpSender>(o.address, o.port);
  std::FILE* csv = nullptr;
  if (!o.csv.empty()) {
    csv = std::fopen(o.csv.c_str(), "w");
    if (!csv) throw core::Error(o.csv + ": cannot be written");
    std::fputs("frame,robot,x,y,detected\n", csv);
  }
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> csv_closer(
      csv, [](std::FILE* f) { return f ? std::fclose(f) : 0; });

  stop_requested.store(false);
  std::signal(SIGINT, request_stop);
  std::signal(SIGTERM, request_stop);
  std::printf("tracking %s: %dx%d at %g fps, %d robots%s\n", source.c_str(), frame.cols, frame.rows,
              fps, o.robots,
              sender ? (", broadcasting " + o.broadcast + (key ? " (signed)" : "") + " to " +
                        o.address + ":" + std::to_string(o.port))
                           .c_str()
                     : "");
  std::fflush(stdout);

  const bool tty = ::isatty(STDERR_FILENO) != 0;
  const auto start = std::chrono::steady_clock::now();
  auto last_status = start;
  std::vector<double> latencies, track_times;
  std::vector<vision::TruthRow> fixes;
  std::size_t dropped = 0, detected = 0, robot_frames = 0;
  int frames = 0, failures = 0;
  bool have = true;  // `frame` holds the first frame already
  while (!stop_requested.load()) {
    if (!have) {
      if (!capture.read(frame) || frame.empty()) {
        if (!o.video.empty()) break;  // the end of the file
        ++dropped;                    // a camera that gave no frame: try again, up to a point
        if (++failures > 100) throw core::Error(source + ": the camera stopped delivering frames");
        continue;
      }
    }
    have = false;
    failures = 0;
    const auto got = std::chrono::steady_clock::now();
    const double time =
        o.video.empty() ? std::chrono::duration<double>(got - start).count() : frames / fps;
    const auto& robots = tracker.track(frame, time);
    const auto tracked = std::chrono::steady_clock::now();
    if (sender) {
      // v1's capture time: ns since tracking started (the video's own time for a file).
      const camera::CameraFrame f = tracker.camera_frame(static_cast<std::uint32_t>(frames + 1),
                                                         static_cast<std::int64_t>(time * 1e9));
      sender->send(o.broadcast == "legacy" ? camera::encode_legacy(f)
                                           : camera::encode_binary(f, key ? &*key : nullptr));
    }
    const auto sent = std::chrono::steady_clock::now();
    latencies.push_back(std::chrono::duration<double, std::milli>(sent - got).count());
    track_times.push_back(std::chrono::duration<double, std::milli>(tracked - got).count());
    for (const auto& r : robots) {
      ++robot_frames;
      detected += r.detected;
      if (csv) {
        if (r.detected)
          std::fprintf(csv, "%d,%d,%.3f,%.3f,1\n", frames, r.id, r.x, r.y);
        else
          std::fprintf(csv, "%d,%d,,,0\n", frames, r.id);
      }
      if (!o.truth.empty()) fixes.push_back({frames, r.id, r.x, r.y, r.detected});
    }
    ++frames;
    if (o.show) {
      draw_fixes(frame, robots, colors);
      cv::imshow("coral camera track", frame);
      if (cv::waitKey(1) == 27) break;
    }
    if (std::chrono::duration<double>(sent - last_status).count() >= 1.0) {
      last_status = sent;
      const double elapsed = std::chrono::duration<double>(sent - start).count();
      std::string line = "frame " + std::to_string(frames) + "  " +
                         std::to_string(static_cast<int>(frames / std::max(elapsed, 1e-9))) +
                         " fps  dropped " + std::to_string(dropped);
      for (const auto& r : robots) {
        char fix[64];
        if (r.detected)
          std::snprintf(fix, sizeof fix, "  %d (%.1f, %.1f)", r.id, r.x, r.y);
        else
          std::snprintf(fix, sizeof fix, "  %d not detected", r.id);
        line += fix;
      }
      std::fprintf(stderr, tty ? "\r%s\033[K" : "%s\n", line.c_str());
      std::fflush(stderr);
    }
    if (o.max_frames > 0 && frames >= o.max_frames) break;
    if (o.realtime && !o.video.empty())
      std::this_thread::sleep_until(start +
                                    std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                        std::chrono::duration<double>(frames / fps)));
  }
  if (tty) std::fputc('\n', stderr);
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const double tracking_ms = [&] {
    double sum = 0;
    for (double t : track_times) sum += t;
    return track_times.empty() ? 0.0 : sum / static_cast<double>(track_times.size());
  }();
  const double p50 = percentile(latencies, 0.5), p99 = percentile(latencies, 0.99);
  std::optional<vision::ClipScore> score;
  if (!o.truth.empty()) score = vision::score_fixes(vision::read_fixes_csv(o.truth), fixes);
  const char* why = stop_requested.load() ? "stopped" : "done";
  if (o.json) {
    std::printf(
        "{\"status\": \"%s\", \"frames\": %d, \"dropped\": %zu, \"seconds\": %.3f, \"fps\": %.1f, "
        "\"tracking_ms\": %.4f, \"latency_p50_ms\": %.4f, \"latency_p99_ms\": %.4f, \"detected\": "
        "%zu, "
        "\"robot_frames\": %zu",
        why, frames, dropped, elapsed, frames / std::max(elapsed, 1e-9), tracking_ms, p50, p99,
        detected, robot_frames);
    if (score)
      std::printf(
          ", \"score\": {\"mean_error\": %.4f, \"p95_error\": %.4f, \"max_error\": %.4f, "
          "\"swaps\": %zu, "
          "\"hidden\": %zu, \"hidden_detected\": %zu, \"missed\": %zu, \"fixes\": %zu}",
          score->mean_error, score->p95_error, score->max_error, score->swaps, score->hidden,
          score->hidden_detected, score->missed, score->fixes);
    std::printf("}\n");
  } else {
    std::printf(
        "%s: %d frames in %.2f s (%.0f fps; tracking %.3f ms a frame), %zu dropped, %zu of %zu "
        "robot-frames "
        "detected; frame to datagram p50 %.3f ms, p99 %.3f ms\n",
        why, frames, elapsed, frames / std::max(elapsed, 1e-9), tracking_ms, dropped, detected,
        robot_frames, p50, p99);
    if (score) std::printf("against %s: %s\n", o.truth.c_str(), score->summary().c_str());
  }
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
}

void setup_track(CLI::App& root) {
  CLI::App& group =
      command_group(root, "camera", "the camera PC: LED tracker, calibration, rendered footage");
  auto o = std::make_shared<TrackOptions>();
  CLI::App* track = group.add_subcommand(
      "track", "track the robots' LEDs in a video or a camera and broadcast them");
  track->add_option("--video", o->video, "a video file")->check(CLI::ExistingFile);
  track->add_option("--device", o->device, "a V4L2 camera, /dev/videoN");
  track
      ->add_option("--calibration", o->calibration,
                   "calibration.json (coral camera calibrate or render)")
      ->check(CLI::ExistingFile);
  track->add_option("--robots", o->robots, "robots (default 2)")->check(CLI::Range(1, 8));
  track->add_option("--colors", o->colors,
                    "LED colours, robot 0 first: names or #rrggbb (default palette)");
  track
      ->add_option("--broadcast", o->broadcast,
                   "send each frame's fixes: legacy (the thesis') or v1")
      ->check(CLI::IsMember({"legacy", "v1"}));
  track->add_option("--address", o->address, "where to send (default 127.255.255.255, this host)");
  track->add_option("--port", o->port, "UDP port (default 55000)");
  track
      ->add_option("--camera-key", o->camera_key,
                   "sign v1 datagrams with this key file (HMAC-SHA256)")
      ->check(CLI::ExistingFile);
  track->add_option("--csv", o->csv,
                    "write frame,robot,x,y,detected for every robot of every frame");
  track
      ->add_option("--truth", o->truth,
                   "score the fixes against this truth.csv (coral camera render)")
      ->check(CLI::ExistingFile);
  track->add_option("--max-frames", o->max_frames, "stop after this many frames (0: all)")
      ->check(CLI::NonNegativeNumber);
  track->add_flag("--realtime", o->realtime,
                  "read a video file at its frame rate, as a camera delivers it");
  track->add_flag("--show", o->show, "show the frames with the fixes (needs a display; Esc stops)");
  track->add_flag("--json", o->json, "print the summary as JSON");
  track->callback([o] { run_track(*o); });
}

CORAL_REGISTER_COMMAND("camera track", setup_track);

}  // namespace
}  // namespace coral::apps
