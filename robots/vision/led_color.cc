#include "robots/vision/led_color.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"

namespace coral::robots::vision {

double LedColor::hue() const {
  const int r = red, g = green, b = blue;
  const int mx = std::max({r, g, b}), mn = std::min({r, g, b});
  const double delta = mx - mn;
  if (delta == 0) return 0.0;
  double h = 0.0;
  if (mx == r)
    h = 60.0 * (g - b) / delta;
  else if (mx == g)
    h = 120.0 + 60.0 * (b - r) / delta;
  else
    h = 240.0 + 60.0 * (r - g) / delta;
  return h < 0 ? h + 360.0 : h;
}

const std::vector<LedColor>& default_palette() {
  static const std::vector<LedColor> palette = {{"green", 0, 255, 0},     {"red", 255, 0, 0},
                                                {"blue", 0, 64, 255},     {"yellow", 255, 255, 0},
                                                {"magenta", 255, 0, 255}, {"cyan", 0, 255, 255},
                                                {"orange", 255, 128, 0},  {"violet", 128, 0, 255}};
  return palette;
}

std::vector<LedColor> palette_for(int robots) {
  const auto& palette = default_palette();
  if (robots < 1 || robots > static_cast<int>(palette.size()))
    throw core::Error("vision: " + std::to_string(robots) +
                          " robots, but the default palette has " + std::to_string(palette.size()) +
                          " LED colours",
                      "give 1.." + std::to_string(palette.size()) + " robots, or list colours");
  return {palette.begin(), palette.begin() + robots};
}

LedColor parse_led_color(const std::string& text) {
  for (const auto& c : default_palette())
    if (c.name == text) return c;
  if (text.size() == 7 && text[0] == '#' && std::all_of(text.begin() + 1, text.end(), [](char ch) {
        return std::isxdigit(static_cast<unsigned char>(ch));
      })) {
    const auto byte = [&](int k) {
      return static_cast<std::uint8_t>(std::stoi(text.substr(1 + 2 * k, 2), nullptr, 16));
    };
    LedColor c{text, byte(0), byte(1), byte(2)};
    const int mx = std::max({c.red, c.green, c.blue}), mn = std::min({c.red, c.green, c.blue});
    if (mx == 0 || (mx - mn) * 2 < mx)
      throw core::Error(
          "LED colour \"" + text + "\" is too pale to tell by its hue",
          "use a saturated colour (the brightest channel at least twice the dimmest)");
    return c;
  }
  std::string names;
  for (const auto& c : default_palette()) names += (names.empty() ? "" : ", ") + c.name;
  throw core::Error("unknown LED colour \"" + text + "\"", "use " + names + " or #rrggbb");
}

std::vector<LedColor> parse_led_colors(const std::string& list) {
  std::vector<LedColor> out;
  std::size_t start = 0;
  while (start <= list.size()) {
    const std::size_t end = std::min(list.find(',', start), list.size());
    out.push_back(parse_led_color(list.substr(start, end - start)));
    start = end + 1;
  }
  return out;
}

double hue_distance(double a, double b) {
  const double d = std::fmod(std::fabs(a - b), 360.0);
  return d > 180.0 ? 360.0 - d : d;
}

double smallest_hue_gap(const std::vector<LedColor>& colors) {
  double gap = 360.0;
  for (std::size_t i = 0; i < colors.size(); ++i)
    for (std::size_t j = i + 1; j < colors.size(); ++j)
      gap = std::min(gap, hue_distance(colors[i].hue(), colors[j].hue()));
  return gap;
}

}  // namespace coral::robots::vision
