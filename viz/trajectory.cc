#include "viz/trajectory.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "viz/figure.h"

namespace coral::viz {

std::array<double, 3> robot_colour(int k) {
  // Hue by the golden angle; lightness and saturation alternate in three steps.
  const double hue = std::fmod(static_cast<double>(k) * 137.508, 360.0) / 60.0;
  const double value = std::array{0.80, 0.58, 0.92}[static_cast<std::size_t>(k % 3)];
  const double saturation = std::array{0.85, 0.95, 0.60}[static_cast<std::size_t>((k / 3) % 3)];
  const double c = value * saturation, x = c * (1 - std::fabs(std::fmod(hue, 2.0) - 1)),
               m = value - c;
  const int sector = static_cast<int>(hue) % 6;
  const std::array<std::array<double, 3>, 6> rgb = {
      {{c, x, 0}, {x, c, 0}, {0, c, x}, {0, x, c}, {x, 0, c}, {c, 0, x}}};
  const auto& s = rgb[static_cast<std::size_t>(sector)];
  return {s[0] + m, s[1] + m, s[2] + m};
}

namespace {

struct Frame {
  double margin = 50, scale = 1, legend = 60, width = 0, height = 0, arena_height = 400;
  double px(double x) const { return margin + x * scale; }
  double py(double y) const { return margin + (arena_height - y) * scale; }
};

void ring(cairo_t* cr, double x, double y, double radius) {
  cairo_new_path(cr);
  cairo_arc(cr, x, y, radius, 0, 2 * M_PI);
  cairo_stroke(cr);
}

void disc(cairo_t* cr, double x, double y, double radius) {
  cairo_new_path(cr);
  cairo_arc(cr, x, y, radius, 0, 2 * M_PI);
  cairo_fill(cr);
}

void cross(cairo_t* cr, double x, double y, double half) {
  cairo_move_to(cr, x - half, y - half);
  cairo_line_to(cr, x + half, y + half);
  cairo_move_to(cr, x - half, y + half);
  cairo_line_to(cr, x + half, y - half);
  cairo_stroke(cr);
}

std::array<double, 3> goal_colour(std::size_t set) {
  return set == 0 ? std::array{0.78, 0.15, 0.15} : std::array{0.35, 0.35, 0.35};
}

void draw_goals(cairo_t* cr, const Frame& fr, const TrajectoryFigure& f) {
  for (std::size_t set = 0; set < f.goals.size(); ++set) {
    const auto c = goal_colour(set);
    cairo_set_source_rgb(cr, c[0], c[1], c[2]);
    for (const auto& [x, y] : f.goals[set].second) {
      cairo_set_line_width(cr, 1.2);
      ring(cr, fr.px(x), fr.py(y), 5 * fr.scale);
      cross(cr, fr.px(x), fr.py(y), 3.5);
    }
  }
  if (f.goals.empty()) return;
  cairo_set_source_rgb(cr, 1.0, 0.55, 0.0);
  cairo_set_line_width(cr, 3);
  for (int g : f.reallocated_goals) {
    const auto& points = f.goals[0].second;
    if (g < 0 || g >= static_cast<int>(points.size())) continue;
    const auto& [x, y] = points[static_cast<std::size_t>(g)];
    ring(cr, fr.px(x), fr.py(y), 5 * fr.scale + 5);
  }
}

void draw_paths(cairo_t* cr, const Frame& fr, const TrajectoryFigure& f) {
  auto has = [](const std::vector<int>& v, int k) {
    return std::find(v.begin(), v.end(), k) != v.end();
  };
  const bool many = f.paths.size() > 16;
  for (std::size_t r = 0; r < f.paths.size(); ++r) {
    const auto& p = f.paths[r];
    if (p.empty()) continue;
    const int k = static_cast<int>(r);
    const auto c = robot_colour(k);
    const bool takeover = has(f.takeover_robots, k);
    cairo_set_source_rgb(cr, c[0], c[1], c[2]);
    cairo_set_line_width(cr, takeover ? 3.0 : 1.4);
    const double dash[] = {6.0, 3.0};
    cairo_set_dash(cr, dash, takeover ? 2 : 0, 0);
    cairo_new_path(cr);
    cairo_move_to(cr, fr.px(p.front().first), fr.py(p.front().second));
    for (const auto& [x, y] : p) cairo_line_to(cr, fr.px(x), fr.py(y));
    cairo_stroke(cr);
    cairo_set_dash(cr, dash, 0, 0);
    cairo_set_line_width(cr, 1.2);
    ring(cr, fr.px(p.front().first), fr.py(p.front().second), 4);
    const double ex = fr.px(p.back().first), ey = fr.py(p.back().second);
    if (has(f.killed, k)) {
      cairo_set_source_rgb(cr, 0, 0, 0);
      cairo_set_line_width(cr, 2.5);
      cross(cr, ex, ey, 6);
    } else {
      disc(cr, ex, ey, 3.5);
    }
    cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
    cairo_set_font_size(cr, many ? 9 : 11);
    text_at(cr, ex + 5, ey - 4, std::to_string(k));
  }
}

// One entry a kind of mark, in a row under the arena.
void draw_legend(cairo_t* cr, const Frame& fr, const TrajectoryFigure& f) {
  double x = fr.margin;
  const double y = fr.height - fr.legend / 2;
  cairo_set_font_size(cr, 11);
  auto label = [&](const std::string& text) {
    cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
    text_at(cr, x + 14, y + 4, text);
    cairo_text_extents_t e;
    cairo_text_extents(cr, text.c_str(), &e);
    x += 14 + e.x_advance + 18;
  };
  cairo_set_source_rgb(cr, 0.3, 0.3, 0.3);
  cairo_set_line_width(cr, 1.2);
  ring(cr, x + 5, y, 4);
  label("start");
  disc(cr, x + 5, y, 3.5);
  label("end, robot's number");
  for (std::size_t set = 0; set < f.goals.size(); ++set) {
    const auto c = goal_colour(set);
    cairo_set_source_rgb(cr, c[0], c[1], c[2]);
    cross(cr, x + 5, y, 3.5);
    label(f.goals[set].first);
  }
  if (!f.killed.empty()) {
    cairo_set_source_rgb(cr, 0, 0, 0);
    cairo_set_line_width(cr, 2.5);
    cross(cr, x + 5, y, 5);
    label("killed, where it stopped");
  }
  if (!f.reallocated_goals.empty()) {
    cairo_set_source_rgb(cr, 1.0, 0.55, 0.0);
    cairo_set_line_width(cr, 3);
    ring(cr, x + 5, y, 6);
    label("allocated again");
    cairo_set_source_rgb(cr, 0.3, 0.3, 0.3);
    const double dash[] = {6.0, 3.0};
    cairo_set_dash(cr, dash, 2, 0);
    cairo_move_to(cr, x - 4, y);
    cairo_line_to(cr, x + 12, y);
    cairo_stroke(cr);
    cairo_set_dash(cr, dash, 0, 0);
    label("the robot that took it over");
  }
  cairo_set_font_size(cr, 10);
  cairo_set_source_rgb(cr, 0.35, 0.35, 0.35);
  text_at(cr, fr.margin, y + 20,
          std::to_string(f.paths.size()) +
              " robots, each its own colour; the ring around a goal "
              "is the success radius");
}

}  // namespace

void render_trajectories(const std::filesystem::path& path, const TrajectoryFigure& f) {
  check_picture_path(path);
  Frame fr;
  const double side = f.paths.size() > 16 ? 800 : 500;
  fr.scale = side / std::max(f.arena_width, f.arena_height);
  fr.arena_height = f.arena_height;
  fr.width = f.arena_width * fr.scale + 2 * fr.margin;
  fr.height = f.arena_height * fr.scale + 2 * fr.margin + fr.legend;
  render_figure(path, fr.width, fr.height, [&](cairo_t* cr) {
    cairo_set_source_rgb(cr, 1, 1, 1);
    cairo_paint(cr);
    cairo_set_source_rgb(cr, 0.3, 0.3, 0.3);
    cairo_set_line_width(cr, 1.5);
    cairo_rectangle(cr, fr.px(0), fr.py(f.arena_height), f.arena_width * fr.scale,
                    f.arena_height * fr.scale);
    cairo_stroke(cr);
    cairo_set_font_size(cr, 15);
    text_at(cr, fr.width / 2, 28, f.title, 0.5);
    cairo_set_font_size(cr, 11);
    text_at(cr, fr.px(0), fr.py(0) + 16, "0", 0.5);
    text_at(cr, fr.px(f.arena_width), fr.py(0) + 16, format_number(f.arena_width), 0.5);
    text_at(cr, fr.px(0) - 6, fr.py(f.arena_height) + 4, format_number(f.arena_height), 1.0);
    draw_goals(cr, fr, f);
    draw_paths(cr, fr, f);
    draw_legend(cr, fr, f);
  });
}

}  // namespace coral::viz
