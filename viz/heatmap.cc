#include "viz/heatmap.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/error.h"
#include "viz/figure.h"

namespace coral::viz {

namespace {

struct Rgb {
  double r, g, b;
};

/// Diverging colour map: blue for negative, white for 0, red for positive; |v|/scale in [0, 1].
Rgb diverging(double v, double scale) {
  const double t = scale > 0 ? std::clamp(v / scale, -1.0, 1.0) : 0.0;
  if (t >= 0) return {1.0, 1.0 - 0.75 * t, 1.0 - 0.85 * t};
  return {1.0 + 0.8 * t, 1.0 + 0.55 * t, 1.0};
}

void draw(cairo_t* cr, const GridPicture& p, double width, double height) {
  const double margin_left = 40, margin_top = p.title.empty() ? 20 : 44, margin_right = 90,
               margin_bottom = 36;
  const double cell = std::min((width - margin_left - margin_right) / p.cols,
                               (height - margin_top - margin_bottom) / p.rows);
  double scale = 0;
  for (double v : p.values) scale = std::max(scale, std::abs(v));
  for (int r = 0; r < p.rows; ++r) {
    for (int c = 0; c < p.cols; ++c) {
      const std::size_t k = static_cast<std::size_t>(r) * p.cols + c;
      const Rgb colour = p.values.empty() ? Rgb{1, 1, 1} : diverging(p.values[k], scale);
      cairo_set_source_rgb(cr, colour.r, colour.g, colour.b);
      cairo_rectangle(cr, margin_left + c * cell, margin_top + r * cell, cell, cell);
      cairo_fill(cr);
    }
  }
  // Grid lines.
  cairo_set_source_rgba(cr, 0, 0, 0, 0.15);
  cairo_set_line_width(cr, std::max(0.3, cell / 40));
  for (int r = 0; r <= p.rows; ++r) {
    cairo_move_to(cr, margin_left, margin_top + r * cell);
    cairo_line_to(cr, margin_left + p.cols * cell, margin_top + r * cell);
  }
  for (int c = 0; c <= p.cols; ++c) {
    cairo_move_to(cr, margin_left + c * cell, margin_top);
    cairo_line_to(cr, margin_left + c * cell, margin_top + p.rows * cell);
  }
  cairo_stroke(cr);
  // Arrows.
  if (!p.arrows.empty() && cell >= 4) {
    cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
    cairo_set_line_width(cr, std::max(0.6, cell / 14));
    for (int r = 0; r < p.rows; ++r) {
      for (int c = 0; c < p.cols; ++c) {
        const int a = p.arrows[static_cast<std::size_t>(r) * p.cols + c];
        if (a < 0 || a >= static_cast<int>(p.action_directions.size())) continue;
        const double dr = p.action_directions[a].first, dc = p.action_directions[a].second;
        const double cx = margin_left + (c + 0.5) * cell, cy = margin_top + (r + 0.5) * cell;
        const double len = 0.36 * cell, head = 0.2 * cell;
        const double x0 = cx - dc * len, y0 = cy - dr * len, x1 = cx + dc * len, y1 = cy + dr * len;
        cairo_move_to(cr, x0, y0);
        cairo_line_to(cr, x1, y1);
        cairo_stroke(cr);
        // Head: two short strokes back from the tip.
        cairo_move_to(cr, x1, y1);
        cairo_line_to(cr, x1 - dc * head - dr * head * 0.8, y1 - dr * head - dc * head * 0.8);
        cairo_move_to(cr, x1, y1);
        cairo_line_to(cr, x1 - dc * head + dr * head * 0.8, y1 - dr * head + dc * head * 0.8);
        cairo_stroke(cr);
      }
    }
  }
  // Labels on cells.
  cairo_set_font_size(cr, std::max(6.0, cell * 0.7));
  for (const auto& [k, text] : p.labels) {
    const int r = k / p.cols, c = k % p.cols;
    cairo_text_extents_t e;
    cairo_text_extents(cr, text.c_str(), &e);
    cairo_set_source_rgb(cr, 0, 0, 0);
    cairo_move_to(cr, margin_left + (c + 0.5) * cell - e.width / 2 - e.x_bearing,
                  margin_top + (r + 0.5) * cell - e.height / 2 - e.y_bearing);
    cairo_show_text(cr, text.c_str());
  }
  // Title, axes, ticks.
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_set_font_size(cr, 15);
  if (!p.title.empty()) {
    cairo_move_to(cr, margin_left, 26);
    cairo_show_text(cr, p.title.c_str());
  }
  cairo_set_font_size(cr, 10);
  const int step = p.rows > 60 ? p.rows / 6 : 5;
  char buf[32];
  for (int r = 0; r < p.rows; r += step) {
    std::snprintf(buf, sizeof buf, "%d", r + 1);
    cairo_move_to(cr, margin_left - 22, margin_top + (r + 0.5) * cell + 4);
    cairo_show_text(cr, buf);
  }
  for (int c = 0; c < p.cols; c += (p.cols > 60 ? p.cols / 6 : 5)) {
    std::snprintf(buf, sizeof buf, "%d", c + 1);
    cairo_move_to(cr, margin_left + (c + 0.5) * cell - 4, margin_top + p.rows * cell + 13);
    cairo_show_text(cr, buf);
  }
  cairo_set_font_size(cr, 12);
  cairo_move_to(cr, 6, margin_top + p.rows * cell / 2);
  cairo_show_text(cr, p.row_axis.c_str());
  cairo_move_to(cr, margin_left + p.cols * cell / 2, margin_top + p.rows * cell + 30);
  cairo_show_text(cr, p.col_axis.c_str());
  // Colour bar.
  if (!p.values.empty()) {
    const double bx = margin_left + p.cols * cell + 18, bh = p.rows * cell, bw = 14;
    for (int k = 0; k < 100; ++k) {
      const double v = scale * (1.0 - 2.0 * k / 99.0);
      const Rgb colour = diverging(v, scale);
      cairo_set_source_rgb(cr, colour.r, colour.g, colour.b);
      cairo_rectangle(cr, bx, margin_top + bh * k / 100.0, bw, bh / 100.0 + 0.5);
      cairo_fill(cr);
    }
    cairo_set_source_rgb(cr, 0, 0, 0);
    cairo_set_font_size(cr, 10);
    for (int k = 0; k <= 4; ++k) {
      std::snprintf(buf, sizeof buf, "%.2f", scale * (1.0 - k / 2.0));
      cairo_move_to(cr, bx + bw + 4, margin_top + bh * k / 4.0 + 4);
      cairo_show_text(cr, buf);
    }
  }
}

}  // namespace

void write_grid_picture(const GridPicture& picture, const std::filesystem::path& path) {
  if (picture.rows < 1 || picture.cols < 1) throw core::Error("an empty grid cannot be drawn");
  const double cell = std::clamp(720.0 / std::max(picture.rows, picture.cols), 1.0, 28.0);
  const double width = picture.cols * cell + 130, height = picture.rows * cell + 80;
  render_figure(path, width, height, [&](cairo_t* cr) { draw(cr, picture, width, height); });
}

}  // namespace coral::viz
