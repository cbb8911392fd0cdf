#pragma once
/// \file
/// Plane geometry of the arena and the one place where actions, Sphero headings and directions
/// meet. Arena coordinates are the learning model's (SPEC §4: x first, y second, 400 × 400).
/// The thesis drove headings {0, 90, 180, 270} for the actions {+x, +y, −x, −y}; so a heading of
/// θ degrees points along (cos θ, sin θ) in arena coordinates (counter-clockwise from +x when
/// +y is drawn upwards). The robot's heading is calibrated (`set_heading`) so that 0 is +x.

#include <array>
#include <cmath>

namespace coral::robots::sim {

/// A point or vector of the arena plane.
struct Vec2 {
  double x = 0.0, y = 0.0;
  Vec2 operator+(Vec2 o) const { return {x + o.x, y + o.y}; }
  Vec2 operator-(Vec2 o) const { return {x - o.x, y - o.y}; }
  Vec2 operator*(double s) const { return {x * s, y * s}; }
  double dot(Vec2 o) const { return x * o.x + y * o.y; }
  double norm() const { return std::hypot(x, y); }
  bool operator==(const Vec2&) const = default;
};

/// Sphero headings of the four actions of SPEC §1 (+x, +y, −x, −y), as the thesis drove them.
inline constexpr std::array<int, 4> kActionHeadings = {0, 90, 180, 270};

/// The heading of `action` (0..3); other actions wrap modulo 4.
inline int heading_for_action(int action) {
  return kActionHeadings[static_cast<std::size_t>(((action % 4) + 4) % 4)];
}

/// The unit vector of a Sphero heading in arena coordinates; exact for multiples of 90°.
inline Vec2 heading_direction(int heading_degrees) {
  const int h = ((heading_degrees % 360) + 360) % 360;
  switch (h) {
    case 0:
      return {1.0, 0.0};
    case 90:
      return {0.0, 1.0};
    case 180:
      return {-1.0, 0.0};
    case 270:
      return {0.0, -1.0};
    default: {
      const double r = h * (3.14159265358979323846 / 180.0);
      return {std::cos(r), std::sin(r)};
    }
  }
}

/// The Sphero heading (0..359, rounded) of a direction; 0 for the zero vector.
inline int heading_of(Vec2 direction) {
  if (direction.x == 0.0 && direction.y == 0.0) return 0;
  const double deg = std::atan2(direction.y, direction.x) * (180.0 / 3.14159265358979323846);
  return ((static_cast<int>(std::lround(deg)) % 360) + 360) % 360;
}

}  // namespace coral::robots::sim
