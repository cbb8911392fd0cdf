#include "viz/histogram.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <cairo-svg.h>
#include <cairo.h>

#include "core/error.h"
#include "viz/heatmap.h"

namespace coral::viz {

namespace {

void text_at(cairo_t* cr, double x, double y, const std::string& text, double align) {
  cairo_text_extents_t e;
  cairo_text_extents(cr, text.c_str(), &e);
  cairo_move_to(cr, x - align * e.width, y);
  cairo_show_text(cr, text.c_str());
}

std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

void draw(cairo_t* cr, const Histogram& h, double width, double height) {
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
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
  const double total = std::max<std::size_t>(1, h.values.size() + static_cast<std::size_t>(h.left_out));
  double top_fraction = 0;
  for (int c : counts) top_fraction = std::max(top_fraction, c / total);
  if (top_fraction == 0) top_fraction = 1;
  // Bars.
  cairo_set_source_rgb(cr, 0.27, 0.45, 0.70);
  for (int b = 0; b < bins; ++b) {
    const double bar_h = plot_h * (counts[b] / total) / top_fraction;
    cairo_rectangle(cr, left + plot_w * b / bins + 0.5, top + plot_h - bar_h, plot_w / bins - 1.0, bar_h);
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
    text_at(cr, x, top + plot_h + 16, number(std::round(lo + (hi - lo) * t / 5)), 0.5);
    text_at(cr, left - 6, y + 4, number(std::round(1000 * top_fraction * t / 5) / 1000), 1.0);
  }
  cairo_set_font_size(cr, 12);
  text_at(cr, left + plot_w / 2, height - 12, h.x_label, 0.5);
  cairo_save(cr);
  cairo_move_to(cr, 16, top + plot_h / 2);
  cairo_rotate(cr, -M_PI / 2);
  cairo_text_extents_t e;
  cairo_text_extents(cr, h.y_label.c_str(), &e);
  cairo_rel_move_to(cr, -e.width / 2, 0);
  cairo_show_text(cr, h.y_label.c_str());
  cairo_restore(cr);
  cairo_set_font_size(cr, 14);
  text_at(cr, width / 2, 22, h.title, 0.5);
  cairo_set_font_size(cr, 11);
  std::string note = std::to_string(h.values.size()) + " episodes shown";
  if (h.left_out > 0) note += ", " + std::to_string(h.left_out) + " did not reach the goal";
  text_at(cr, width / 2, 40, note, 0.5);
}

}  // namespace

void write_histogram(const Histogram& histogram, const std::filesystem::path& path) {
  check_picture_path(path);
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  const double width = 720, height = 440;
  cairo_surface_t* surface = ext == ".svg" ? cairo_svg_surface_create(path.c_str(), width, height)
                                           : cairo_image_surface_create(CAIRO_FORMAT_RGB24, 720, 440);
  cairo_t* cr = cairo_create(surface);
  draw(cr, histogram, width, height);
  cairo_destroy(cr);
  cairo_status_t status;
  if (ext == ".png") {
    status = cairo_surface_write_to_png(surface, path.c_str());
  } else {
    cairo_surface_finish(surface);
    status = cairo_surface_status(surface);
  }
  cairo_surface_destroy(surface);
  if (status != CAIRO_STATUS_SUCCESS) {
    throw core::Error("cannot write the histogram " + path.string() + ": " + cairo_status_to_string(status));
  }
}

}  // namespace coral::viz
