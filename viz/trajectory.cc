#include "viz/trajectory.h"

#include <array>
#include <cmath>

#include "viz/figure.h"

namespace coral::viz {

void render_trajectories(const std::filesystem::path& path, const TrajectoryFigure& f) {
  check_picture_path(path);
  const double margin = 50, side = 500, legend = 40;
  const double scale = side / std::max(f.arena_width, f.arena_height);
  const double width = f.arena_width * scale + 2 * margin,
               height = f.arena_height * scale + 2 * margin + legend;
  // Arena y grows upwards (robots/sim/geometry.h); the picture's grows downwards.
  auto px = [&](double x) { return margin + x * scale; };
  auto py = [&](double y) { return margin + (f.arena_height - y) * scale; };
  static constexpr std::array<std::array<double, 3>, 6> colours = {{{0.10, 0.60, 0.20},
                                                                    {0.15, 0.35, 0.80},
                                                                    {0.85, 0.35, 0.10},
                                                                    {0.60, 0.20, 0.70},
                                                                    {0.80, 0.65, 0.05},
                                                                    {0.2, 0.6, 0.7}}};
  render_figure(path, width, height, [&](cairo_t* cr) {
    cairo_set_source_rgb(cr, 1, 1, 1);
    cairo_paint(cr);
    cairo_set_source_rgb(cr, 0.3, 0.3, 0.3);
    cairo_set_line_width(cr, 1.5);
    cairo_rectangle(cr, px(0), py(f.arena_height), f.arena_width * scale, f.arena_height * scale);
    cairo_stroke(cr);
    cairo_set_font_size(cr, 15);
    text_at(cr, width / 2, 28, f.title, 0.5);
    cairo_set_font_size(cr, 11);
    text_at(cr, px(0), py(0) + 16, "0", 0.5);
    text_at(cr, px(f.arena_width), py(0) + 16, format_number(f.arena_width), 0.5);
    text_at(cr, px(0) - 6, py(f.arena_height) + 4, format_number(f.arena_height), 1.0);
    for (const auto& [name, points] : f.goals) {
      const bool station = name.find("station") != std::string::npos;
      cairo_set_source_rgb(cr, station ? 0.2 : 0.75, 0.2, 0.2);
      for (const auto& [x, y] : points) {
        cairo_set_line_width(cr, 2);
        cairo_new_path(cr);
        cairo_arc(cr, px(x), py(y), 5 * scale, 0, 2 * M_PI);  // the success radius
        cairo_stroke(cr);
        cairo_move_to(cr, px(x) - 6, py(y) - 6);
        cairo_line_to(cr, px(x) + 6, py(y) + 6);
        cairo_move_to(cr, px(x) - 6, py(y) + 6);
        cairo_line_to(cr, px(x) + 6, py(y) - 6);
        cairo_stroke(cr);
        text_at(cr, px(x) + 9, py(y) - 9, name);
      }
    }
    for (std::size_t r = 0; r < f.paths.size(); ++r) {
      const auto& c = colours[r % colours.size()];
      const auto& p = f.paths[r];
      if (p.empty()) continue;
      cairo_set_source_rgb(cr, c[0], c[1], c[2]);
      cairo_set_line_width(cr, 1.6);
      cairo_new_path(cr);
      cairo_move_to(cr, px(p.front().first), py(p.front().second));
      for (const auto& [x, y] : p) cairo_line_to(cr, px(x), py(y));
      cairo_stroke(cr);
      cairo_new_path(cr);
      cairo_arc(cr, px(p.front().first), py(p.front().second), 6, 0, 2 * M_PI);
      cairo_stroke(cr);
      cairo_new_path(cr);
      cairo_arc(cr, px(p.back().first), py(p.back().second), 4, 0, 2 * M_PI);
      cairo_fill(cr);
      const double lx = margin + 150.0 * static_cast<double>(r), ly = height - legend / 2;
      cairo_new_path(cr);
      cairo_move_to(cr, lx, ly);
      cairo_line_to(cr, lx + 24, ly);
      cairo_stroke(cr);
      cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
      text_at(cr, lx + 30, ly + 4,
              r < f.path_labels.size() ? f.path_labels[r] : "robot " + std::to_string(r));
    }
  });
}

}  // namespace coral::viz
