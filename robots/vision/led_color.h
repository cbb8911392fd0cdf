#pragma once
/// \file
/// The LED colour of each robot, by which the tracker (led_tracker.h) knows it. A robot's colour
/// is set over its Sphero link at start (02/20, set RGB LED); the tracker and the renderer take
/// the same list, robot id k having colour k. The default palette is the thesis' pair first
/// (green robot 0, red robot 1, as the legacy datagram orders them), then six more hues at least
/// 30° apart on the colour wheel: blue, yellow, magenta, cyan, orange, violet.

#include <cstdint>
#include <string>
#include <vector>

namespace coral::robots::vision {

/// One LED colour: a name and its RGB value (0..255 each).
struct LedColor {
  std::string name;
  std::uint8_t red = 0, green = 0, blue = 0;
  /// Hue in degrees [0, 360) on the HSV hexcone (red 0, green 120, blue 240).
  double hue() const;
  bool operator==(const LedColor&) const = default;
};

/// The eight colours of the default palette, in robot-id order.
const std::vector<LedColor>& default_palette();
/// The first `robots` colours of the default palette; throws core::Error beyond its size.
std::vector<LedColor> palette_for(int robots);
/// A colour from a palette name ("green") or `#rrggbb`; throws core::Error naming `text`.
LedColor parse_led_color(const std::string& text);
/// Colours from a comma-separated list of names or `#rrggbb` (robot 0 first).
std::vector<LedColor> parse_led_colors(const std::string& list);
/// The smallest hue difference (degrees) between two colours of `colors` (360 for fewer than two).
double smallest_hue_gap(const std::vector<LedColor>& colors);
/// The distance between two hues on the circle, in degrees (0..180).
double hue_distance(double a, double b);

}  // namespace coral::robots::vision
