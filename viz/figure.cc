#include "viz/figure.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <cairo-svg.h>

#include "core/error.h"

namespace coral::viz {

std::string lower_extension(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return std::tolower(c); });
  return ext;
}

void check_picture_path(const std::filesystem::path& path) {
  const std::string ext = lower_extension(path);
  if (ext != ".png" && ext != ".svg") {
    throw core::Error("cannot draw " + path.string(),
                      "the picture's file name must end in .png or .svg");
  }
}

void render_figure(const std::filesystem::path& path, double width, double height,
                   const std::function<void(cairo_t*)>& draw) {
  check_picture_path(path);
  const bool svg = lower_extension(path) == ".svg";
  cairo_surface_t* surface =
      svg ? cairo_svg_surface_create(path.c_str(), width, height)
          : cairo_image_surface_create(CAIRO_FORMAT_RGB24, static_cast<int>(std::ceil(width)),
                                       static_cast<int>(std::ceil(height)));
  cairo_t* cr = cairo_create(surface);
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  draw(cr);
  cairo_destroy(cr);
  cairo_status_t status;
  if (svg) {
    cairo_surface_finish(surface);
    status = cairo_surface_status(surface);
  } else {
    status = cairo_surface_write_to_png(surface, path.c_str());
  }
  cairo_surface_destroy(surface);
  if (status != CAIRO_STATUS_SUCCESS) {
    throw core::Error("cannot write " + path.string() + ": " + cairo_status_to_string(status));
  }
}

void text_at(cairo_t* cr, double x, double y, const std::string& text, double align) {
  cairo_text_extents_t e;
  cairo_text_extents(cr, text.c_str(), &e);
  cairo_move_to(cr, x - align * e.width, y);
  cairo_show_text(cr, text.c_str());
}

void vertical_text(cairo_t* cr, double x, double y, const std::string& text) {
  cairo_save(cr);
  cairo_move_to(cr, x, y);
  cairo_rotate(cr, -M_PI / 2);
  cairo_text_extents_t e;
  cairo_text_extents(cr, text.c_str(), &e);
  cairo_rel_move_to(cr, -e.width / 2, 0);
  cairo_show_text(cr, text.c_str());
  cairo_restore(cr);
}

std::string format_number(double value) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", value);
  return buf;
}

}  // namespace coral::viz
