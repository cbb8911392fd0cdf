#include "viz/line_chart.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "viz/figure.h"

namespace coral::viz {

namespace {

constexpr double kColours[][3] = {{0.12, 0.47, 0.71}, {0.89, 0.40, 0.05}, {0.17, 0.63, 0.17},
                                  {0.84, 0.15, 0.16}, {0.58, 0.40, 0.74}, {0.55, 0.34, 0.29}};

/// A "nice" tick step for a range (1, 2 or 5 × 10^k).
double tick_step(double range) {
  const double raw = range / 6;
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0, 10.0}) {
    if (raw <= m * magnitude) return m * magnitude;
  }
  return 10 * magnitude;
}

void draw(cairo_t* cr, const LineChart& c, double width, double height) {
  const double left = 80, right = 30, top = 50, bottom = 56;
  const double plot_w = width - left - right, plot_h = height - top - bottom;
  double x0 = 0, x1 = 1, y0 = 0, y1 = 1;
  bool first = true;
  for (const auto& s : c.series) {
    for (std::size_t k = 0; k < s.x.size(); ++k) {
      const double e = s.error.empty() ? 0.0 : s.error[k];
      if (first) {
        x0 = x1 = s.x[k];
        y0 = s.y[k] - e;
        y1 = s.y[k] + e;
        first = false;
      }
      x0 = std::min(x0, s.x[k]);
      x1 = std::max(x1, s.x[k]);
      y0 = std::min(y0, s.y[k] - e);
      y1 = std::max(y1, s.y[k] + e);
    }
  }
  if (c.y_min < c.y_max) {
    y0 = c.y_min;
    y1 = c.y_max;
  }
  if (x1 <= x0) x1 = x0 + 1;
  if (y1 <= y0) y1 = y0 + 1;
  auto px = [&](double x) { return left + plot_w * (x - x0) / (x1 - x0); };
  auto py = [&](double y) { return top + plot_h * (1 - (std::clamp(y, y0, y1) - y0) / (y1 - y0)); };
  // Grid and ticks.
  cairo_set_font_size(cr, 11);
  const double ys = tick_step(y1 - y0);
  for (double y = std::ceil(y0 / ys) * ys; y <= y1 + 1e-9; y += ys) {
    cairo_set_source_rgba(cr, 0, 0, 0, 0.12);
    cairo_move_to(cr, left, py(y));
    cairo_line_to(cr, left + plot_w, py(y));
    cairo_stroke(cr);
    cairo_set_source_rgb(cr, 0, 0, 0);
    text_at(cr, left - 6, py(y) + 4, format_number(y), 1.0);
  }
  const double xs = tick_step(x1 - x0);
  for (double x = std::ceil(x0 / xs) * xs; x <= x1 + 1e-9; x += xs) {
    cairo_set_source_rgb(cr, 0, 0, 0);
    text_at(cr, px(x), top + plot_h + 16, format_number(x), 0.5);
  }
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_set_line_width(cr, 1);
  cairo_rectangle(cr, left, top, plot_w, plot_h);
  cairo_stroke(cr);
  // Series: error bars, then the line through the means.
  for (std::size_t k = 0; k < c.series.size(); ++k) {
    const auto& s = c.series[k];
    const auto* rgb = kColours[k % 6];
    cairo_set_source_rgb(cr, rgb[0], rgb[1], rgb[2]);
    cairo_set_line_width(cr, 1);
    for (std::size_t p = 0; p < s.x.size() && !s.error.empty(); ++p) {
      const double x = px(s.x[p]) + (static_cast<double>(k) - (c.series.size() - 1) / 2.0) * 3;
      cairo_move_to(cr, x, py(s.y[p] - s.error[p]));
      cairo_line_to(cr, x, py(s.y[p] + s.error[p]));
      cairo_move_to(cr, x - 3, py(s.y[p] - s.error[p]));
      cairo_line_to(cr, x + 3, py(s.y[p] - s.error[p]));
      cairo_move_to(cr, x - 3, py(s.y[p] + s.error[p]));
      cairo_line_to(cr, x + 3, py(s.y[p] + s.error[p]));
    }
    cairo_stroke(cr);
    cairo_set_line_width(cr, 2);
    for (std::size_t p = 0; p < s.x.size(); ++p) {
      if (p == 0) {
        cairo_move_to(cr, px(s.x[p]), py(s.y[p]));
      } else {
        cairo_line_to(cr, px(s.x[p]), py(s.y[p]));
      }
    }
    cairo_stroke(cr);
    // Legend.
    // Bottom right: learning curves end high, so the corner below them is free.
    const double ly = top + plot_h - 14 - 18 * (c.series.size() - 1 - k);
    cairo_move_to(cr, left + plot_w - 150, ly);
    cairo_line_to(cr, left + plot_w - 126, ly);
    cairo_stroke(cr);
    cairo_set_source_rgb(cr, 0, 0, 0);
    text_at(cr, left + plot_w - 120, ly + 4, s.name);
  }
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_set_font_size(cr, 12);
  text_at(cr, left + plot_w / 2, height - 14, c.x_label, 0.5);
  vertical_text(cr, 18, top + plot_h / 2, c.y_label);
  cairo_set_font_size(cr, 14);
  text_at(cr, width / 2, 28, c.title, 0.5);
}

}  // namespace

void write_line_chart(const LineChart& chart, const std::filesystem::path& path) {
  for (const auto& s : chart.series) {
    if (s.x.size() != s.y.size() || (!s.error.empty() && s.error.size() != s.x.size())) {
      throw core::Error("line chart series \"" + s.name +
                        "\" has mismatched x, y and error lengths");
    }
  }
  const double width = 800, height = 480;
  render_figure(path, width, height, [&](cairo_t* cr) { draw(cr, chart, width, height); });
}

}  // namespace coral::viz
