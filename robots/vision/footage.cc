#include "robots/vision/footage.h"

#include <algorithm>
#include <array>
#include <cmath>

#include <opencv2/imgproc.hpp>

#include "core/error.h"
#include "robots/vision/aruco_calibration.h"

namespace coral::robots::vision {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kTexturePixelsPerUnit = 2.0;
constexpr double kTextureOrigin = -70.0;  // arena units at the texture's first pixel
constexpr double kTextureSpan = 540.0;    // arena units the texture covers
constexpr double kMarkerOffset = 28.0, kMarkerSide = 36.0;
// The hand: its colour (BGR, a desaturated skin tone) and when it comes.
const cv::Vec3f kSkin(150, 172, 212);
constexpr double kHandFirst = 1.5, kHandPeriod = 6.0, kHandEnter = 0.6, kHandHover = 1.4;

// The floor seen from above, 2 pixels a unit: grey inside the arena with a lighter grid every 50
// units and white tape along the border, darker outside, the four markers at the corners. Rows
// run along +y; markers are drawn flipped so that the camera (image-down towards −y) sees them
// the right way round.
cv::Mat floor_texture() {
  const int side = static_cast<int>(kTextureSpan * kTexturePixelsPerUnit);
  cv::Mat texture(side, side, CV_8UC3, cv::Scalar(58, 60, 62));
  auto px = [](double units) {
    return static_cast<int>(std::lround((units - kTextureOrigin) * kTexturePixelsPerUnit));
  };
  cv::rectangle(texture, cv::Point(px(0), px(0)), cv::Point(px(400), px(400)),
                cv::Scalar(98, 100, 101), cv::FILLED);
  for (int g = 50; g < 400; g += 50) {
    cv::line(texture, cv::Point(px(g), px(0)), cv::Point(px(g), px(400)), cv::Scalar(112, 114, 115),
             2);
    cv::line(texture, cv::Point(px(0), px(g)), cv::Point(px(400), px(g)), cv::Scalar(112, 114, 115),
             2);
  }
  cv::rectangle(texture, cv::Point(px(0), px(0)), cv::Point(px(400), px(400)),
                cv::Scalar(200, 202, 204), 4);
  const int marker_side = static_cast<int>(kMarkerSide * kTexturePixelsPerUnit);
  for (const auto& m : rendered_marker_layout()) {
    cv::Mat marker = aruco_marker_image(m.id, marker_side), flipped, colour;
    cv::flip(marker, flipped, 0);
    cv::cvtColor(flipped, colour, cv::COLOR_GRAY2BGR);
    colour.convertTo(colour, CV_8UC3, 0.85, 10);  // printed paper: not pure black and white
    const cv::Rect where(px(m.arena.x) - marker_side / 2, px(m.arena.y) - marker_side / 2,
                         marker_side, marker_side);
    colour.copyTo(texture(where));
  }
  return texture;
}

}  // namespace

FootageNoise FootageNoise::low() {
  FootageNoise n;
  n.pixel_stddev = 3;
  n.defocus = 0.6;
  n.exposure_time = 1.0 / 60;
  n.light_amplitude = 0.12;
  n.hand = true;
  return n;
}

FootageNoise FootageNoise::high() {
  FootageNoise n;
  n.pixel_stddev = 8;
  n.defocus = 1.1;
  n.exposure_time = 1.0 / 30;
  n.light_amplitude = 0.3;
  n.light_jumps = true;
  n.hand = true;
  return n;
}

std::vector<MarkerPosition> rendered_marker_layout() {
  return {{0, {-kMarkerOffset, -kMarkerOffset}},
          {1, {400 + kMarkerOffset, -kMarkerOffset}},
          {2, {400 + kMarkerOffset, 400 + kMarkerOffset}},
          {3, {-kMarkerOffset, 400 + kMarkerOffset}}};
}

// The hand in image pixels: an arm from the bottom edge, a palm, four fingers (ellipses).
struct FootageRenderer::HandShape {
  bool present = false;
  cv::Point2d palm;
  double palm_x = 0, palm_y = 0;  // semi-axes
  double arm_half_width = 0, bottom = 0;
  std::array<cv::Point2d, 4> fingers{};
  double finger_x = 0, finger_y = 0;

  bool covers(cv::Point2d p) const {
    if (!present) return false;
    auto in_ellipse = [&](cv::Point2d c, double a, double b) {
      const double dx = (p.x - c.x) / a, dy = (p.y - c.y) / b;
      return dx * dx + dy * dy <= 1.0;
    };
    if (in_ellipse(palm, palm_x, palm_y)) return true;
    if (std::fabs(p.x - palm.x) <= arm_half_width && p.y >= palm.y && p.y <= bottom) return true;
    for (const auto& f : fingers)
      if (in_ellipse(f, finger_x, finger_y)) return true;
    return false;
  }
  void draw(cv::Mat& image, const cv::Scalar& colour) const {
    if (!present) return;
    auto pt = [](cv::Point2d p) {
      return cv::Point(static_cast<int>(std::lround(p.x)), static_cast<int>(std::lround(p.y)));
    };
    cv::ellipse(image, pt(palm), cv::Size(static_cast<int>(palm_x), static_cast<int>(palm_y)), 0, 0,
                360, colour, cv::FILLED);
    cv::rectangle(image, pt({palm.x - arm_half_width, palm.y}),
                  pt({palm.x + arm_half_width, bottom}), colour, cv::FILLED);
    for (const auto& f : fingers)
      cv::ellipse(image, pt(f), cv::Size(static_cast<int>(finger_x), static_cast<int>(finger_y)), 0,
                  0, 360, colour, cv::FILLED);
  }
};

FootageRenderer::FootageRenderer(SceneConfig config)
    : config_(std::move(config)),
      camera_(config_.pose, config_.size, 50.0),
      rng_(config_.seed * 0x9E3779B97F4A7C15ULL + 0x5EED) {
  core::require(!config_.colors.empty(), "footage: no LED colours");
  // The floor through the lens, supersampled twice and averaged down (no aliasing of the grid).
  const cv::Mat texture = floor_texture();
  const cv::Size big(config_.size.width * 2, config_.size.height * 2);
  cv::Mat map_x(big, CV_32FC1), map_y(big, CV_32FC1);
  for (int v = 0; v < big.height; ++v)
    for (int u = 0; u < big.width; ++u) {
      const cv::Point2d pixel((u - 0.5) / 2.0, (v - 0.5) / 2.0);
      const cv::Point2d at = camera_.ray_to_plane(pixel, 0.0);
      map_x.at<float>(v, u) = static_cast<float>((at.x - kTextureOrigin) * kTexturePixelsPerUnit);
      map_y.at<float>(v, u) = static_cast<float>((at.y - kTextureOrigin) * kTexturePixelsPerUnit);
    }
  cv::Mat seen, small;
  cv::remap(texture, seen, map_x, map_y, cv::INTER_LINEAR, cv::BORDER_CONSTANT,
            cv::Scalar(40, 40, 40));
  cv::resize(seen, small, config_.size, 0, 0, cv::INTER_AREA);
  small.convertTo(background_, CV_32FC3);
  light_.create(config_.size, CV_32FC3);
  noise_.create(config_.size, CV_32FC3);
}

Calibration FootageRenderer::calibration() const {
  Calibration c(config_.size, camera_.homography(config_.led_height), camera_.lens());
  c.markers = rendered_marker_layout();
  return c;
}

FootageRenderer::HandShape FootageRenderer::hand_at(
    double time, const std::vector<sim::RobotState>& robots) const {
  HandShape hand;
  if (!config_.noise.hand || robots.empty() || time < kHandFirst) return hand;
  const double since = time - kHandFirst;
  const auto cycle = static_cast<std::size_t>(std::floor(since / kHandPeriod));
  const double phase = since - static_cast<double>(cycle) * kHandPeriod;
  if (phase >= 2 * kHandEnter + kHandHover) return hand;
  const double h = config_.size.height;
  const auto& target = robots[cycle % robots.size()].position;
  const cv::Point2d over =
      camera_.project({target.x, target.y, config_.led_height}) + cv::Point2d(0, 0.02 * h);
  const cv::Point2d away(over.x, h * 1.3);
  double f = 1.0;  // 0: away, 1: over the robot
  if (phase < kHandEnter) f = phase / kHandEnter;
  if (phase > kHandEnter + kHandHover) f = 1.0 - (phase - kHandEnter - kHandHover) / kHandEnter;
  f = f * f * (3 - 2 * f);  // eased
  hand.present = true;
  hand.palm = away + (over - away) * f;
  hand.palm_x = 0.07 * h;
  hand.palm_y = 0.085 * h;
  hand.arm_half_width = 0.055 * h;
  hand.bottom = h + 10;
  hand.finger_x = 0.014 * h;
  hand.finger_y = 0.05 * h;
  for (int k = 0; k < 4; ++k)
    hand.fingers[static_cast<std::size_t>(k)] =
        hand.palm + cv::Point2d((k - 1.5) * 0.034 * h, -0.11 * h + std::fabs(k - 1.5) * 0.012 * h);
  return hand;
}

void FootageRenderer::add_led(cv::Mat& light, cv::Point2d centre, double radius,
                              const LedColor& color, double weight, double exposure) const {
  // A glowing ball: an opaque, antialiased disc of the LED's colour (the ball hides the floor)
  // and a halo around it, added to the floor. `weight` is this sample's share of the exposure.
  const int reach = static_cast<int>(std::ceil(2.6 * radius)) + 2;
  const cv::Rect box =
      cv::Rect(static_cast<int>(std::floor(centre.x)) - reach,
               static_cast<int>(std::floor(centre.y)) - reach, 2 * reach + 1, 2 * reach + 1) &
      cv::Rect(0, 0, light.cols, light.rows);
  const cv::Vec3f colour(color.blue, color.green, color.red);
  const cv::Vec3f ball = colour * static_cast<float>(0.9 * exposure);
  const cv::Vec3f glow = colour * static_cast<float>(0.4 * exposure * weight);
  for (int y = box.y; y < box.y + box.height; ++y) {
    auto* row = light.ptr<cv::Vec3f>(y);
    for (int x = box.x; x < box.x + box.width; ++x) {
      const double r = std::hypot(x - centre.x, y - centre.y);
      const double cover = std::clamp((radius - r) / 0.8 + 0.5, 0.0, 1.0);
      const double halo = std::exp(-1.3 * (r / radius) * (r / radius)) * (1.0 - cover);
      const auto c = static_cast<float>(cover * weight);
      row[x] = row[x] * (1.0f - c) + ball * c + glow * static_cast<float>(halo);
    }
  }
}

void FootageRenderer::render(double time, const std::vector<sim::RobotState>& robots,
                             cv::Mat& frame, std::vector<bool>& visible) {
  const FootageNoise& n = config_.noise;
  // Ambient light and the camera's exposure drift slowly; with jumps the lights switch levels.
  double ambient = 1.0 + n.light_amplitude * std::sin(2 * kPi * time / 7.0);
  const double exposure = 1.0 + 0.5 * n.light_amplitude * std::sin(2 * kPi * time / 11.0 + 1.0);
  if (n.light_jumps && static_cast<long>(std::floor(time / 4.0)) % 2 == 1) ambient *= 0.8;
  background_.convertTo(light_, CV_32FC3, ambient * exposure);

  const HandShape hand = hand_at(time, robots);
  visible.assign(robots.size(), false);
  const int samples = n.exposure_time > 0 ? 7 : 1;
  for (std::size_t k = 0; k < robots.size(); ++k) {
    const auto& s = robots[k];
    const LedColor& color = config_.colors[k % config_.colors.size()];
    const cv::Point3d centre(s.position.x, s.position.y, config_.led_height);
    const cv::Point2d pixel = camera_.project(centre);
    visible[k] = pixel.x >= 0 && pixel.y >= 0 && pixel.x <= config_.size.width - 1 &&
                 pixel.y <= config_.size.height - 1 && !hand.covers(pixel);
    const double radius = config_.led_radius * camera_.pixels_per_unit(centre);
    for (int i = 0; i < samples; ++i) {
      const double dt =
          samples == 1 ? 0.0 : n.exposure_time * (static_cast<double>(i) / (samples - 1) - 0.5);
      const cv::Point3d at(s.position.x + s.velocity.x * dt, s.position.y + s.velocity.y * dt,
                           config_.led_height);
      add_led(light_, camera_.project(at), radius, color, 1.0 / samples, exposure);
    }
  }
  const cv::Vec3f skin = kSkin * static_cast<float>(ambient * exposure);
  hand.draw(light_, cv::Scalar(skin[0], skin[1], skin[2]));
  if (n.defocus > 0) cv::GaussianBlur(light_, light_, cv::Size(0, 0), n.defocus);
  if (n.pixel_stddev > 0) {
    rng_.fill(noise_, cv::RNG::NORMAL, cv::Scalar::all(0), cv::Scalar::all(n.pixel_stddev));
    light_ += noise_;
  }
  light_.convertTo(frame, CV_8UC3);
}

}  // namespace coral::robots::vision
