#include "robots/vision/led_tracker.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"

namespace coral::robots::vision {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr std::size_t kMaxHits = 1024;  // whole-frame search: hits kept per robot

// Whether the BGR pixel `p` is bright and saturated enough for an LED; sets its hue (degrees)
// and chroma (max − min) if it is.
inline bool led_pixel(const std::uint8_t* p, int min_value, int saturation_256, float& hue,
                      int& chroma) {
  const int b = p[0], g = p[1], r = p[2];
  const int mx = std::max(r, std::max(g, b));
  if (mx < min_value) return false;
  const int d = mx - std::min(r, std::min(g, b));
  if (d * 256 < saturation_256 * mx) return false;
  float h;
  if (mx == r)
    h = 60.0f * static_cast<float>(g - b) / static_cast<float>(d);
  else if (mx == g)
    h = 120.0f + 60.0f * static_cast<float>(b - r) / static_cast<float>(d);
  else
    h = 240.0f + 60.0f * static_cast<float>(r - g) / static_cast<float>(d);
  hue = h < 0 ? h + 360.0f : h;
  chroma = d;
  return true;
}

inline float hue_gap(float a, float b) {
  const float d = std::fabs(a - b);
  return d > 180.0f ? 360.0f - d : d;
}

}  // namespace

LedTracker::LedTracker(Calibration calibration, TrackerConfig config)
    : calibration_(std::move(calibration)), config_(std::move(config)) {
  const int n = robot_count();
  core::require(n >= 1, "tracker: no LED colours", "give one colour per robot");
  core::require(n <= static_cast<int>(camera::kMaxRobots), "tracker: too many robots");
  const double gap = smallest_hue_gap(config_.colors);
  if (gap < 2 * config_.hue_tolerance)
    throw core::Error("tracker: two LED colours are " + std::to_string(gap) +
                          "° apart in hue, closer than twice the tolerance (" +
                          std::to_string(2 * config_.hue_tolerance) + "°)",
                      "pick colours further apart on the colour wheel");
  core::require(config_.scan_stride >= 1 && config_.max_search_radius >= 4 &&
                    config_.lost_after >= 1 && config_.min_area >= 1,
                "tracker: scan_stride, lost_after and min_area must be ≥ 1, max_search_radius ≥ 4");
  saturation_256_ = static_cast<int>(std::lround(config_.min_saturation * 256));
  tracks_.resize(static_cast<std::size_t>(n));
  result_.resize(static_cast<std::size_t>(n));
  for (int k = 0; k < n; ++k) {
    tracks_[static_cast<std::size_t>(k)].filter = ConstantVelocityKalman(config_.kalman);
    tracks_[static_cast<std::size_t>(k)].hue = config_.colors[static_cast<std::size_t>(k)].hue();
  }
  const std::size_t side = 2 * static_cast<std::size_t>(config_.max_search_radius) + 1;
  mask_.resize(side * side);
  stack_.reserve(side * side);
  blobs_.reserve(side * side / 2 + 1);
  hits_.resize(static_cast<std::size_t>(n));
  for (auto& h : hits_) h.reserve(kMaxHits);
  scanning_.reserve(static_cast<std::size_t>(n));
}

bool LedTracker::measure(const cv::Mat& frame, int robot, cv::Rect window, cv::Point2d expected,
                         double gate_pixels, Blob& best) {
  window &= cv::Rect(0, 0, frame.cols, frame.rows);
  const int side = 2 * config_.max_search_radius + 1;
  window.width = std::min(window.width, side);
  window.height = std::min(window.height, side);
  if (window.width <= 0 || window.height <= 0) return false;
  const float hue = static_cast<float>(tracks_[static_cast<std::size_t>(robot)].hue);
  const auto tolerance = static_cast<float>(config_.hue_tolerance);
  const int w = window.width, h = window.height;
  // The mask holds each matching pixel's chroma (its weight), 0 elsewhere.
  for (int y = 0; y < h; ++y) {
    const std::uint8_t* p = frame.ptr<std::uint8_t>(window.y + y) + 3 * window.x;
    std::uint8_t* m = mask_.data() + static_cast<std::size_t>(y) * static_cast<std::size_t>(w);
    for (int x = 0; x < w; ++x, p += 3) {
      float pixel_hue;
      int chroma;
      m[x] = led_pixel(p, config_.min_value, saturation_256_, pixel_hue, chroma) &&
                     hue_gap(pixel_hue, hue) <= tolerance
                 ? static_cast<std::uint8_t>(std::max(chroma, 1))
                 : 0;
    }
  }
  // 8-connected components by a depth-first fill; visited pixels are cleared.
  blobs_.clear();
  for (int start = 0; start < w * h; ++start) {
    if (mask_[static_cast<std::size_t>(start)] == 0) continue;
    Blob blob;
    double weight = 0;
    stack_.clear();
    // A pixel is counted and cleared when it is pushed, so the stack holds each at most once.
    auto visit = [&](int at) {
      const std::uint8_t value = mask_[static_cast<std::size_t>(at)];
      mask_[static_cast<std::size_t>(at)] = 0;
      ++blob.area;
      weight += value;
      blob.x += value * (at % w);
      blob.y += value * (at / w);
      stack_.push_back(at);
    };
    visit(start);
    while (!stack_.empty()) {
      const int at = stack_.back();
      stack_.pop_back();
      const int x = at % w, y = at / w;
      for (int dy = -1; dy <= 1; ++dy) {
        const int ny = y + dy;
        if (ny < 0 || ny >= h) continue;
        for (int dx = -1; dx <= 1; ++dx) {
          const int nx = x + dx;
          if (nx < 0 || nx >= w || mask_[static_cast<std::size_t>(ny * w + nx)] == 0) continue;
          visit(ny * w + nx);
        }
      }
    }
    blob.x = blob.x / weight + window.x;
    blob.y = blob.y / weight + window.y;
    blobs_.push_back(blob);
  }
  // The nearest blob of a usual size; failing that the nearest of any size ≥ min_area (which
  // `track` then reports as occluded).
  const Track& track = tracks_[static_cast<std::size_t>(robot)];
  const double usual = track.usual_area * config_.occluded_fraction;
  bool found = false;
  double best_distance = 0;
  bool best_usual = false;
  for (const Blob& b : blobs_) {
    if (b.area < config_.min_area) continue;
    const double d = std::hypot(b.x - expected.x, b.y - expected.y);
    if (d > gate_pixels) continue;
    bool excluded = false;  // where another robot was found in this frame
    for (std::size_t other = 0; other < result_.size(); ++other) {
      if (static_cast<int>(other) == robot || !result_[other].detected) continue;
      const double r = std::sqrt(std::max(result_[other].area, 1.0) / kPi) + 2;
      if (std::hypot(b.x - result_[other].pixel.x, b.y - result_[other].pixel.y) < r)
        excluded = true;
    }
    if (excluded) continue;
    const bool is_usual = b.area >= usual;
    if (!found || (is_usual && !best_usual) || (is_usual == best_usual && d < best_distance)) {
      best = b;
      best_distance = d;
      best_usual = is_usual;
      found = true;
    }
  }
  return found;
}

void LedTracker::scan(const cv::Mat& frame) {
  for (int robot : scanning_) hits_[static_cast<std::size_t>(robot)].clear();
  const auto tolerance = static_cast<float>(config_.hue_tolerance);
  const int stride = config_.scan_stride;
  for (int y = 0; y < frame.rows; y += stride) {
    const std::uint8_t* row = frame.ptr<std::uint8_t>(y);
    for (int x = 0; x < frame.cols; x += stride) {
      float hue;
      int chroma;
      if (!led_pixel(row + 3 * x, config_.min_value, saturation_256_, hue, chroma)) continue;
      for (int robot : scanning_) {
        auto& hits = hits_[static_cast<std::size_t>(robot)];
        if (hue_gap(hue, static_cast<float>(tracks_[static_cast<std::size_t>(robot)].hue)) <=
                tolerance &&
            hits.size() < kMaxHits)
          hits.push_back({x, y});
      }
    }
  }
}

void LedTracker::accept(int robot, const Blob& blob, double time, bool restart) {
  Track& track = tracks_[static_cast<std::size_t>(robot)];
  const cv::Point2d arena = calibration_.to_arena({blob.x, blob.y});
  if (restart || !track.seen)
    track.filter.reset(arena.x, arena.y);
  else
    track.filter.update(arena.x, arena.y);
  track.seen = true;
  track.missed = 0;
  track.time = time;
  // The usual area follows growth quickly and shrinkage slowly (exposure, blur), and ignores a
  // sudden loss (a hand coming over it).
  const double area = blob.area;
  if (track.usual_area == 0)
    track.usual_area = area;
  else if (area >= track.usual_area)
    track.usual_area += 0.2 * (area - track.usual_area);
  else if (area >= 0.8 * track.usual_area)
    track.usual_area += 0.05 * (area - track.usual_area);
  const double vx = track.filter.vx(), vy = track.filter.vy();
  if (!restart && std::hypot(vx, vy) >= config_.heading_min_speed) {
    const double degrees = std::atan2(vy, vx) * (180.0 / kPi);
    track.heading = degrees < 0 ? degrees + 360.0 : degrees;
  }
  TrackedRobot& r = result_[static_cast<std::size_t>(robot)];
  r.detected = true;
  r.x = track.filter.x();
  r.y = track.filter.y();
  r.vx = vx;
  r.vy = vy;
  r.heading = track.heading;
  r.uncertainty = track.filter.position_stddev();
  r.pixel = {blob.x, blob.y};
  r.area = area;
}

const std::vector<TrackedRobot>& LedTracker::track(const cv::Mat& frame, double time) {
  const cv::Size size = calibration_.image_size();
  if (frame.type() != CV_8UC3 || frame.cols != size.width || frame.rows != size.height)
    throw core::Error("tracker: a " + std::to_string(frame.cols) + "×" +
                          std::to_string(frame.rows) + " frame of type " +
                          std::to_string(frame.type()) + ", the calibration is for " +
                          std::to_string(size.width) + "×" + std::to_string(size.height) + " BGR",
                      "calibrate the camera at the resolution it records");
  const int n = robot_count();
  for (int k = 0; k < n; ++k) {
    Track& t = tracks_[static_cast<std::size_t>(k)];
    if (t.seen) t.filter.predict(time - t.time);
    t.time = time;
    TrackedRobot& r = result_[static_cast<std::size_t>(k)];
    r = TrackedRobot{};
    r.id = static_cast<std::uint16_t>(k);
    r.heading = t.heading;
  }
  // Tracked robots: a window around the prediction.
  scanning_.clear();
  for (int k = 0; k < n; ++k) {
    Track& t = tracks_[static_cast<std::size_t>(k)];
    if (!t.seen || t.missed >= config_.lost_after) {
      scanning_.push_back(k);
      continue;
    }
    const cv::Point2d arena(t.filter.x(), t.filter.y());
    cv::Point2d expected = calibration_.to_undistorted_image(arena);
    if (calibration_.lens()) expected = distort_pixel(*calibration_.lens(), expected);
    const double sigma_pixels =
        t.filter.position_stddev() / std::max(calibration_.units_per_pixel(arena), 1e-6);
    const double blob_radius = std::sqrt(t.usual_area / kPi);
    const int radius = static_cast<int>(std::min<double>(
        config_.max_search_radius,
        blob_radius + config_.search_sigmas * sigma_pixels + config_.search_margin));
    const cv::Rect window(static_cast<int>(std::lround(expected.x)) - radius,
                          static_cast<int>(std::lround(expected.y)) - radius, 2 * radius + 1,
                          2 * radius + 1);
    Blob blob;
    if (measure(frame, k, window, expected, 2.0 * radius, blob) &&
        blob.area >= config_.occluded_fraction * t.usual_area)
      accept(k, blob, time, false);
    else
      ++t.missed;
  }
  // Robots lost (or never seen): the whole frame at a stride, then a window on the densest hits.
  if (!scanning_.empty()) {
    scan(frame);
    for (int k : scanning_) {
      Track& t = tracks_[static_cast<std::size_t>(k)];
      const auto& hits = hits_[static_cast<std::size_t>(k)];
      const double cluster = 10.0;
      std::size_t best_count = 0;
      cv::Point best_hit;
      for (const cv::Point& a : hits) {
        std::size_t count = 0;
        for (const cv::Point& b : hits)
          if (std::abs(a.x - b.x) <= cluster && std::abs(a.y - b.y) <= cluster) ++count;
        if (count > best_count) best_count = count, best_hit = a;
      }
      Blob blob;
      const int radius = static_cast<int>(
          std::min<double>(config_.max_search_radius,
                           2 * std::sqrt(t.usual_area / kPi) + 2 * config_.search_margin));
      const cv::Rect window(best_hit.x - radius, best_hit.y - radius, 2 * radius + 1,
                            2 * radius + 1);
      if (best_count > 0 && measure(frame, k, window, cv::Point2d(best_hit), 2.0 * radius, blob) &&
          blob.area >= config_.occluded_fraction * t.usual_area)
        accept(k, blob, time, true);
      else
        ++t.missed;
    }
  }
  return result_;
}

camera::CameraFrame LedTracker::camera_frame(std::uint32_t sequence,
                                             std::int64_t capture_time_ns) const {
  camera::CameraFrame frame;
  frame.sequence = sequence;
  frame.capture_time_ns = capture_time_ns;
  frame.robots.reserve(result_.size());
  for (const TrackedRobot& r : result_) {
    camera::RobotObservation o;
    o.id = r.id;
    o.status =
        r.detected ? camera::DetectionStatus::kDetected : camera::DetectionStatus::kNotDetected;
    if (r.detected) {
      o.x = r.x;
      o.y = r.y;
      o.heading = r.heading;
      o.uncertainty = r.uncertainty;
    }
    frame.robots.push_back(o);
  }
  return frame;
}

}  // namespace coral::robots::vision
