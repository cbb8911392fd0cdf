#include "viz/histogram.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/error.h"
#include "viz/figure.h"

namespace coral::viz {

namespace {

void draw(cairo_t* cr, const Histogram& h, double width, double height) {
  const double left = 70, right = 20, top = 56, bottom = 50;
  const double plot_w = width - left - right, plot_h = height - top - bottom;
  double lo = 0, hi = 1;
  if (!h.values.empty()) {
    lo = *std::min_element(h.values.begin(), h.values.end());
    hi = *std::max_element(h.values.begin(), h.values.end());
  }
  if (hi <= lo) hi = lo + 1;
  const int bins = std::max(1, h.bins);
  const double bin_width = (hi - lo) / bins;
  std::vector<int> counts(static_cast<std::size_t>(bins), 0);
  for (double v : h.values) ++counts[std::min(bins - 1, static_cast<int>((v - lo) / bin_width))];
  const double total =
      std::max<std::size_t>(1, h.values.size() + static_cast<std::size_t>(h.left_out));
  double top_fraction = 0;
  for (int c : counts) top_fraction = std::max(top_fraction, c / total);
  if (top_fraction == 0) top_fraction = 1;
  // Bars.
  cairo_set_source_rgb(cr, 0.27, 0.45, 0.70);
  for (int b = 0; b < bins; ++b) {
    const double bar_h = plot_h * (counts[b] / total) / top_fraction;
    cairo_rectangle(cr, left + plot_w * b / bins + 0.5, top + plot_h - bar_h, plot_w / bins - 1.0,
                    bar_h);
  }
  cairo_fill(cr);
  // Axes and ticks.
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_set_line_width(cr, 1);
  cairo_move_to(cr, left, top);
  cairo_line_to(cr, left, top + plot_h);
  cairo_line_to(cr, left + plot_w, top + plot_h);
  cairo_stroke(cr);
  cairo_set_font_size(cr, 11);
  for (int t = 0; t <= 5; ++t) {
    const double x = left + plot_w * t / 5, y = top + plot_h - plot_h * t / 5;
    text_at(cr, x, top + plot_h + 16, format_number(std::round(lo + (hi - lo) * t / 5)), 0.5);
    text_at(cr, left - 6, y + 4, format_number(std::round(1000 * top_fraction * t / 5) / 1000),
            1.0);
  }
  cairo_set_font_size(cr, 12);
  text_at(cr, left + plot_w / 2, height - 12, h.x_label, 0.5);
  vertical_text(cr, 16, top + plot_h / 2, h.y_label);
  cairo_set_font_size(cr, 14);
  text_at(cr, width / 2, 22, h.title, 0.5);
  cairo_set_font_size(cr, 11);
  std::string note = std::to_string(h.values.size()) + " episodes shown";
  if (h.left_out > 0) note += ", " + std::to_string(h.left_out) + " did not reach the goal";
  text_at(cr, width / 2, 40, note, 0.5);
}

}  // namespace

void write_histogram(const Histogram& histogram, const std::filesystem::path& path) {
  const double width = 720, height = 440;
  render_figure(path, width, height, [&](cairo_t* cr) { draw(cr, histogram, width, height); });
}

}  // namespace coral::viz
