#pragma once
/// \file
/// What every coral figure shares: the output file (PNG or SVG by extension) and small drawing
/// helpers over cairo.

#include <filesystem>
#include <functional>
#include <string>

#include <cairo.h>

namespace coral::viz {

/// The extension of `path` in lower case, with its dot (".png"); empty if it has none.
std::string lower_extension(const std::filesystem::path& path);

/// Checks that `path` names a format the figures support (.png, .svg); throws `core::Error`.
void check_picture_path(const std::filesystem::path& path);

/// Creates a width × height surface for `path`, lets `draw` paint it, and writes the file;
/// throws `core::Error` naming the file when that fails.
void render_figure(const std::filesystem::path& path, double width, double height,
                   const std::function<void(cairo_t*)>& draw);

/// Shows `text` with its left edge at x − align·width (align 0 left, 0.5 centred, 1 right).
void text_at(cairo_t* cr, double x, double y, const std::string& text, double align = 0.0);

/// Shows `text` rotated by −90° (reading upwards), centred on (x, y).
void vertical_text(cairo_t* cr, double x, double y, const std::string& text);

/// A number formatted with %g.
std::string format_number(double value);

}  // namespace coral::viz
