#include "viz/particles.h"

#include <algorithm>
#include <array>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <limits>
#include <unordered_map>

#include <cairo.h>
#include <fcntl.h>
#include <gif_lib.h>
#include <unistd.h>

#include "core/error.h"
#include "viz/figure.h"

namespace coral::viz {

namespace {

constexpr double kMpeAgentSize = 0.15;  // simple_spread's agents (MPE2 core.py: Agent.size)

// The levels of the GIF palette's colour cube: 6 of red and blue, 7 of green (the eye tells
// greens apart best), each evenly from 0 to 255.
constexpr int kRedLevels = 6, kGreenLevels = 7, kBlueLevels = 6;
constexpr int kCubeSize = kRedLevels * kGreenLevels * kBlueLevels;  // 252
// The four greys after the cube, and what the picture draws with each.
constexpr std::array<std::uint8_t, 4> kGreys = {40, 120, 190, 232};
constexpr std::uint8_t kInk = kGreys[0], kFrameGrey = kGreys[1], kLandmarkGrey = kGreys[2],
                       kGridGrey = kGreys[3];

std::uint8_t level(int index, int levels) {
  return static_cast<std::uint8_t>(std::lround(255.0 * index / (levels - 1)));
}

Rgb cube_colour(int r, int g, int b) {
  return {level(r, kRedLevels), level(g, kGreenLevels), level(b, kBlueLevels)};
}

// The nearest of `levels` cube levels to a channel value in [0, 1].
int nearest_level(double value, int levels) {
  return static_cast<int>(std::lround(std::clamp(value, 0.0, 1.0) * (levels - 1)));
}

void set_colour(cairo_t* cr, Rgb c, double darken = 1.0) {
  cairo_set_source_rgb(cr, c.r / 255.0 * darken, c.g / 255.0 * darken, c.b / 255.0 * darken);
}

void set_grey(cairo_t* cr, std::uint8_t grey) { set_colour(cr, {grey, grey, grey}); }

double agent_size(const ParticleEpisode& e, std::size_t i) {
  return e.agent_sizes.empty() ? kMpeAgentSize : e.agent_sizes[i];
}

Rgb colour_of(const ParticleEpisode& e, std::size_t i) {
  return e.agent_colours.empty() ? agent_colour(i) : e.agent_colours[i];
}

double landmark_radius(const ParticleEpisode& e, std::size_t l) {
  return e.landmark_sizes.empty() ? e.landmark_size : e.landmark_sizes[l];
}

// Where landmark l is at frame t (non-finite: not shown).
ParticleEpisode::Point landmark_at(const ParticleEpisode& e, std::size_t l, std::size_t t) {
  return e.landmark_frames.empty() ? e.landmarks[l] : e.landmark_frames[t][l];
}

std::size_t agent_count(const ParticleEpisode& e) {
  return e.frames.empty() ? 0 : e.frames.front().size();
}

bool finite(const ParticleEpisode::Point& p) {
  return std::isfinite(p.first) && std::isfinite(p.second);
}

// Throws core::Error naming `path` unless `e` can be drawn.
void check_episode(const std::filesystem::path& path, const ParticleEpisode& e) {
  const std::string what = "cannot draw " + path.string() + ": ";
  core::require(!e.frames.empty(), what + "the episode has no frames",
                "frames[0] is the state before the first step, so even an episode of no steps "
                "has one");
  const std::size_t n = agent_count(e);
  for (std::size_t t = 0; t < e.frames.size(); ++t) {
    core::require(e.frames[t].size() == n, what + "frame " + std::to_string(t) + " has " +
                                               std::to_string(e.frames[t].size()) +
                                               " agents, frame 0 has " + std::to_string(n));
    for (std::size_t i = 0; i < n; ++i) {
      core::require(finite(e.frames[t][i]), what + "agent " + std::to_string(i) +
                                                " is not at a finite position in frame " +
                                                std::to_string(t));
    }
  }
  core::require(e.agent_sizes.empty() || e.agent_sizes.size() == n,
                what + std::to_string(e.agent_sizes.size()) + " agent sizes for " +
                    std::to_string(n) + " agents",
                "give one size per agent, or none for MPE's 0.15");
  for (std::size_t i = 0; i < e.agent_sizes.size(); ++i) {
    core::require(
        std::isfinite(e.agent_sizes[i]) && e.agent_sizes[i] > 0,
        what + "agent " + std::to_string(i) + " has size " + format_number(e.agent_sizes[i]),
        "an agent's size is its radius in world units, above 0");
  }
  core::require(std::isfinite(e.landmark_size) && e.landmark_size >= 0,
                what + "the landmark size is " + format_number(e.landmark_size),
                "a landmark's size is its radius in world units, 0 or more");
  for (std::size_t l = 0; l < e.landmarks.size(); ++l) {
    core::require(finite(e.landmarks[l]),
                  what + "landmark " + std::to_string(l) + " is not at a finite position");
  }
  const std::size_t landmarks = e.landmarks.size();
  core::require(e.agent_colours.empty() || e.agent_colours.size() == n,
                what + std::to_string(e.agent_colours.size()) + " agent colours for " +
                    std::to_string(n) + " agents");
  core::require(e.landmark_colours.empty() || e.landmark_colours.size() == landmarks,
                what + std::to_string(e.landmark_colours.size()) + " landmark colours for " +
                    std::to_string(landmarks) + " landmarks");
  core::require(e.landmark_sizes.empty() || e.landmark_sizes.size() == landmarks,
                what + std::to_string(e.landmark_sizes.size()) + " landmark sizes for " +
                    std::to_string(landmarks) + " landmarks");
  for (double size : e.landmark_sizes)
    core::require(std::isfinite(size) && size >= 0,
                  what + "a landmark size is " + format_number(size));
  core::require(e.landmark_frames.empty() || e.landmark_frames.size() == e.frames.size(),
                what + std::to_string(e.landmark_frames.size()) + " landmark frames for " +
                    std::to_string(e.frames.size()) + " frames");
  for (const auto& frame : e.landmark_frames)
    core::require(frame.size() == landmarks, what + "a landmark frame has " +
                                                 std::to_string(frame.size()) + " landmarks, not " +
                                                 std::to_string(landmarks));
  core::require(e.captions.empty() || e.captions.size() == e.frames.size(),
                what + std::to_string(e.captions.size()) + " captions for " +
                    std::to_string(e.frames.size()) + " frames",
                "give one caption per frame, or none for \"t = k / T\"");
  core::require(e.pixels >= 160 && e.pixels <= 8192,
                what + "the image side is " + std::to_string(e.pixels) + " pixels",
                "pixels must be from 160 to 8192");
  for (int delay : {e.frame_delay_cs, e.final_delay_cs}) {
    core::require(delay >= 0 && delay <= 65535,
                  what + "a frame delay of " + std::to_string(delay) + " cs",
                  "GIF delays are from 0 to 65535 hundredths of a second");
  }
}

// A tick step of 1, 2 or 5 × 10^k giving about six ticks over `side`.
double tick_step(double side) {
  const double raw = side / 6, magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  const double norm = raw / magnitude;
  return (norm < 1.5 ? 1 : norm < 3.5 ? 2 : norm < 7.5 ? 5 : 10) * magnitude;
}

// Tick values k·step within [low, high], exact zero for k = 0.
std::vector<double> ticks(double low, double high, double step) {
  std::vector<double> values;
  for (auto k = static_cast<long long>(std::ceil(low / step)); k * step <= high; ++k) {
    values.push_back(static_cast<double>(k) * step);
  }
  return values;
}

std::string frame_caption(const ParticleEpisode& e, std::size_t t) {
  if (!e.captions.empty()) return e.captions[t];
  return "t = " + std::to_string(t) + " / " + std::to_string(e.frames.size() - 1);
}

// Paints the picture of frames 0..last of `e`: trails up to frame `last`, the agents where they
// are at `last`, and `caption` below.
void draw_scene(cairo_t* cr, const ParticleEpisode& e, const ParticleView& v, std::size_t last,
                const std::string& caption) {
  const double k = e.pixels / 480.0;  // the layout is designed at 480 pixels and scales
  const double left = v.plot_left(), top = v.plot_top(), side = v.plot_side();
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);

  // Grid and ticks; the lines sit on pixel centres so that they stay crisp.
  const double step = tick_step(v.side());
  const auto crisp = [&](double p) { return std::floor(p) + 0.5; };
  cairo_set_line_width(cr, std::max(1.0, std::round(k)));
  cairo_set_font_size(cr, 10 * k);
  for (double x : ticks(v.x_min(), v.x_min() + v.side(), step)) {
    const double px = crisp(v.to_pixel(x, 0).first);
    set_grey(cr, kGridGrey);
    cairo_move_to(cr, px, top);
    cairo_line_to(cr, px, top + side);
    cairo_stroke(cr);
    set_grey(cr, kInk);
    text_at(cr, px, top + side + 14 * k, format_number(x), 0.5);
  }
  for (double y : ticks(v.y_min(), v.y_min() + v.side(), step)) {
    const double py = crisp(v.to_pixel(0, y).second);
    set_grey(cr, kGridGrey);
    cairo_move_to(cr, left, py);
    cairo_line_to(cr, left + side, py);
    cairo_stroke(cr);
    set_grey(cr, kInk);
    text_at(cr, left - 5 * k, py + 3.5 * k, format_number(y), 1.0);
  }
  set_grey(cr, kFrameGrey);
  cairo_rectangle(cr, crisp(left), crisp(top), std::round(side), std::round(side));
  cairo_stroke(cr);

  cairo_save(cr);
  cairo_rectangle(cr, left, top, side, side);
  cairo_clip(cr);
  const double scale = v.pixels_per_unit();
  for (std::size_t l = 0; l < e.landmarks.size(); ++l) {
    const auto at = landmark_at(e, l, last);
    if (!finite(at)) continue;
    const auto [px, py] = v.to_pixel(at.first, at.second);
    if (e.landmark_colours.empty()) {
      set_grey(cr, kLandmarkGrey);
    } else {
      set_colour(cr, e.landmark_colours[l]);
    }
    cairo_new_path(cr);
    cairo_arc(cr, px, py, std::max(landmark_radius(e, l) * scale, 2 * k), 0, 2 * M_PI);
    cairo_fill(cr);
  }
  const std::size_t n = agent_count(e);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
  const std::array<double, 2> dashes = {4 * k, 3 * k};
  cairo_set_dash(cr, dashes.data(), dashes.size(), 0);
  cairo_set_line_width(cr, 1.5 * k);
  for (std::size_t i = 0; i < n; ++i) {  // starts: a dashed ring of the agent's size
    const auto [px, py] = v.to_pixel(e.frames[0][i].first, e.frames[0][i].second);
    set_colour(cr, colour_of(e, i));
    cairo_new_path(cr);
    cairo_arc(cr, px, py, agent_size(e, i) * scale, 0, 2 * M_PI);
    cairo_stroke(cr);
  }
  cairo_set_dash(cr, nullptr, 0, 0);
  for (std::size_t i = 0; i < n; ++i) {  // trails
    set_colour(cr, colour_of(e, i));
    cairo_set_line_width(cr, 2 * k);
    cairo_new_path(cr);
    for (std::size_t t = 0; t <= last; ++t) {
      const auto [px, py] = v.to_pixel(e.frames[t][i].first, e.frames[t][i].second);
      cairo_line_to(cr, px, py);
    }
    cairo_stroke(cr);
  }
  for (std::size_t i = 0; i < n; ++i) {  // the agents now: a filled disc with a darker rim
    const auto [px, py] = v.to_pixel(e.frames[last][i].first, e.frames[last][i].second);
    cairo_new_path(cr);
    cairo_arc(cr, px, py, agent_size(e, i) * scale, 0, 2 * M_PI);
    set_colour(cr, colour_of(e, i));
    cairo_fill_preserve(cr);
    set_colour(cr, colour_of(e, i), 0.6);
    cairo_set_line_width(cr, k);
    cairo_stroke(cr);
  }
  set_grey(cr, kInk);  // landmark crosses over everything, so a covered landmark still shows
  cairo_set_line_width(cr, 1.5 * k);
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_BUTT);
  for (std::size_t l = 0; l < e.landmarks.size(); ++l) {
    const auto at = landmark_at(e, l, last);
    if (!finite(at)) continue;
    const auto [px, py] = v.to_pixel(at.first, at.second);
    const double arm = std::max(landmark_radius(e, l) * scale, 4 * k);
    cairo_move_to(cr, px - arm, py - arm);
    cairo_line_to(cr, px + arm, py + arm);
    cairo_move_to(cr, px - arm, py + arm);
    cairo_line_to(cr, px + arm, py - arm);
    cairo_stroke(cr);
  }
  cairo_restore(cr);

  set_grey(cr, kInk);
  cairo_set_font_size(cr, 15 * k);
  if (!e.title.empty()) text_at(cr, e.pixels / 2.0, 24 * k, e.title, 0.5);
  cairo_set_font_size(cr, 13 * k);
  if (!caption.empty()) text_at(cr, e.pixels / 2.0, e.pixels - 11 * k, caption, 0.5);
}

// Nearest-colour mapping of 0x00RRGGBB pixels to gif_palette() indices, remembered per colour
// (an antialiased picture has a few thousand distinct colours at most).
class Quantizer {
 public:
  std::uint8_t index(std::uint32_t rgb) {
    if (auto it = cache_.find(rgb); it != cache_.end()) return it->second;
    const int r = (rgb >> 16) & 0xff, g = (rgb >> 8) & 0xff, b = rgb & 0xff;
    const auto& palette = gif_palette();
    int best = 0, best_distance = std::numeric_limits<int>::max();
    for (int c = 0; c < static_cast<int>(palette.size()); ++c) {
      const int dr = r - palette[c].r, dg = g - palette[c].g, db = b - palette[c].b;
      const int distance = dr * dr + dg * dg + db * db;
      if (distance < best_distance) {
        best = c;
        best_distance = distance;
      }
    }
    return cache_[rgb] = static_cast<std::uint8_t>(best);
  }

 private:
  std::unordered_map<std::uint32_t, std::uint8_t> cache_;
};

// A GIF being written: screen descriptor with the global palette, the looping extension, then
// one full-screen image a frame. The destructor of a file not closed removes it, so that a
// failure leaves no half-written GIF behind.
class GifWriter {
 public:
  GifWriter(const std::filesystem::path& path, int side) : path_(path), side_(side) {
    // What EGifOpenFileName does, but with the mode a new file usually gets (0666 less the
    // umask, as the PNG and SVG get from stdio) where giflib gives 0600.
    const int fd = open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0666);
    if (fd < 0) fail(E_GIF_ERR_OPEN_FAILED, std::strerror(errno));
    int error = 0;
    gif_ = EGifOpenFileHandle(fd, &error);  // owns fd from here on, unless it fails
    if (gif_ == nullptr) {
      ::close(fd);
      std::error_code ignored;
      std::filesystem::remove(path_, ignored);
      fail(error);
    }
    try {
      start();
    } catch (...) {
      discard();  // the destructor does not run for an object whose constructor threw
      throw;
    }
  }

  GifWriter(const GifWriter&) = delete;
  GifWriter& operator=(const GifWriter&) = delete;

  ~GifWriter() { discard(); }

  // One side × side image of palette indices, row after row, shown for `delay_cs`.
  void put_frame(std::vector<GifPixelType>& pixels, int delay_cs) {
    GraphicsControlBlock control{};
    control.DisposalMode = DISPOSE_DO_NOT;
    control.UserInputFlag = false;
    control.DelayTime = delay_cs;
    control.TransparentColor = NO_TRANSPARENT_COLOR;
    GifByteType extension[4];
    const auto length = static_cast<int>(EGifGCBToExtension(&control, extension));
    check(EGifPutExtension(gif_, GRAPHICS_EXT_FUNC_CODE, length, extension));
    check(EGifPutImageDesc(gif_, 0, 0, side_, side_, false, nullptr));
    for (int y = 0; y < side_; ++y) {
      check(EGifPutLine(gif_, pixels.data() + static_cast<std::size_t>(y) * side_, side_));
    }
  }

  void close() {
    int error = 0;
    const int status = EGifCloseFile(gif_, &error);
    gif_ = nullptr;  // freed whatever the status
    if (status == GIF_ERROR) {
      std::error_code ignored;
      std::filesystem::remove(path_, ignored);
      fail(error);
    }
  }

 private:
  // The screen descriptor with the global palette, then the looping extension.
  void start() {
    EGifSetGifVersion(gif_, true);  // the looping and delay extensions are GIF89a
    std::vector<GifColorType> colours;
    for (const Rgb& c : gif_palette()) colours.push_back({c.r, c.g, c.b});
    ColorMapObject* map = GifMakeMapObject(static_cast<int>(colours.size()), colours.data());
    if (map == nullptr) fail(E_GIF_ERR_NOT_ENOUGH_MEM);
    const int white = kCubeSize - 1;
    const int status = EGifPutScreenDesc(gif_, side_, side_, 8, white, map);
    GifFreeMapObject(map);
    check(status);
    // NETSCAPE2.0: sub-block 1 holds the loop count, 0 for ever.
    static constexpr char kApplication[] = "NETSCAPE2.0";
    static constexpr GifByteType kLoopForever[] = {1, 0, 0};
    check(EGifPutExtensionLeader(gif_, APPLICATION_EXT_FUNC_CODE));
    check(EGifPutExtensionBlock(gif_, 11, kApplication));
    check(EGifPutExtensionBlock(gif_, sizeof kLoopForever, kLoopForever));
    check(EGifPutExtensionTrailer(gif_));
  }

  // Closes a file not finished and removes it.
  void discard() {
    if (gif_ == nullptr) return;
    int error = 0;
    EGifCloseFile(gif_, &error);
    gif_ = nullptr;
    std::error_code ignored;
    std::filesystem::remove(path_, ignored);
  }

  void check(int status) {
    if (status == GIF_ERROR) fail(gif_->Error);
  }

  [[noreturn]] void fail(int error, const std::string& reason = "") {
    const char* message = GifErrorString(error);
    throw core::Error("cannot write " + path_.string() + ": " +
                      (message != nullptr ? message : "giflib error " + std::to_string(error)) +
                      (reason.empty() ? "" : " (" + reason + ")"));
  }

  std::filesystem::path path_;
  int side_;
  GifFileType* gif_ = nullptr;
};

void render_gif(const std::filesystem::path& path, const ParticleEpisode& e) {
  const ParticleView view(e, e.pixels);
  struct Canvas {  // released on every exit from here, a failed write included
    cairo_surface_t* surface;
    cairo_t* cr;
    ~Canvas() {
      cairo_destroy(cr);
      cairo_surface_destroy(surface);
    }
  } canvas{cairo_image_surface_create(CAIRO_FORMAT_RGB24, e.pixels, e.pixels), nullptr};
  canvas.cr = cairo_create(canvas.surface);
  cairo_t* cr = canvas.cr;
  cairo_surface_t* surface = canvas.surface;
  if (const cairo_status_t status = cairo_status(cr); status != CAIRO_STATUS_SUCCESS) {
    throw core::Error("cannot draw " + path.string() + ": " + cairo_status_to_string(status));
  }

  GifWriter gif(path, e.pixels);
  Quantizer quantizer;
  std::vector<GifPixelType> indices(static_cast<std::size_t>(e.pixels) * e.pixels);
  for (std::size_t t = 0; t < e.frames.size(); ++t) {
    draw_scene(cr, e, view, t, frame_caption(e, t));
    cairo_surface_flush(surface);
    const unsigned char* data = cairo_image_surface_get_data(surface);
    const int stride = cairo_image_surface_get_stride(surface);
    std::uint32_t previous = 0xffffffff;  // runs of one colour (the background) skip the lookup
    std::uint8_t previous_index = 0;
    for (int y = 0; y < e.pixels; ++y) {
      const auto* row = reinterpret_cast<const std::uint32_t*>(data + std::ptrdiff_t{y} * stride);
      for (int x = 0; x < e.pixels; ++x) {
        const std::uint32_t rgb = row[x] & 0xffffff;
        if (rgb != previous) {
          previous = rgb;
          previous_index = quantizer.index(rgb);
        }
        indices[static_cast<std::size_t>(y) * e.pixels + x] = previous_index;
      }
    }
    gif.put_frame(indices, t + 1 == e.frames.size() ? e.final_delay_cs : e.frame_delay_cs);
  }
  gif.close();
}

}  // namespace

Rgb agent_colour(std::size_t i) {
  // Cube levels (red 0–5, green 0–6, blue 0–5): blue, orange, green, red, purple, brown, pink,
  // cyan, gold, navy, lime, maroon, sky, teal, magenta, olive, salmon, indigo, yellow, forest.
  static constexpr std::array<std::array<int, 3>, 20> kPicked = {
      {{0, 2, 4}, {5, 3, 0}, {0, 4, 1}, {4, 1, 1}, {3, 1, 4}, {3, 2, 1}, {5, 2, 4},
       {0, 4, 4}, {4, 4, 0}, {0, 1, 2}, {2, 5, 1}, {2, 0, 1}, {2, 4, 5}, {0, 3, 2},
       {4, 0, 3}, {2, 3, 0}, {5, 4, 3}, {1, 1, 5}, {5, 5, 0}, {0, 2, 0}}};
  if (i < kPicked.size()) return cube_colour(kPicked[i][0], kPicked[i][1], kPicked[i][2]);
  // Further agents: hues a golden angle apart, saturated, alternately bright and dark, snapped
  // to the cube.
  const double hue = std::fmod(static_cast<double>(i) * 137.50776405, 360.0) / 60.0;
  const double value = i % 2 == 0 ? 0.9 : 0.6, chroma = value * 0.85;
  const auto channel = [&](double n) {  // HSV to RGB: n = 5 red, 3 green, 1 blue
    const double k = std::fmod(n + hue, 6.0);
    return value - chroma * std::max(0.0, std::min({k, 4 - k, 1.0}));
  };
  return cube_colour(nearest_level(channel(5), kRedLevels), nearest_level(channel(3), kGreenLevels),
                     nearest_level(channel(1), kBlueLevels));
}

const std::vector<Rgb>& gif_palette() {
  static const std::vector<Rgb> palette = [] {
    std::vector<Rgb> colours;
    for (int r = 0; r < kRedLevels; ++r) {
      for (int g = 0; g < kGreenLevels; ++g) {
        for (int b = 0; b < kBlueLevels; ++b) colours.push_back(cube_colour(r, g, b));
      }
    }
    for (std::uint8_t grey : kGreys) colours.push_back({grey, grey, grey});
    return colours;
  }();
  return palette;
}

ParticleView::ParticleView(const ParticleEpisode& e, int pixels) {
  double x_low = std::numeric_limits<double>::infinity(), x_high = -x_low;
  double y_low = x_low, y_high = x_high;
  const auto include = [&](const ParticleEpisode::Point& p, double radius) {
    x_low = std::min(x_low, p.first - radius), x_high = std::max(x_high, p.first + radius);
    y_low = std::min(y_low, p.second - radius), y_high = std::max(y_high, p.second + radius);
  };
  for (const auto& frame : e.frames) {
    for (std::size_t i = 0; i < frame.size(); ++i) {
      include(frame[i], i < e.agent_sizes.size() ? e.agent_sizes[i] : kMpeAgentSize);
    }
  }
  for (std::size_t l = 0; l < e.landmarks.size(); ++l)
    include(e.landmarks[l], landmark_radius(e, l));
  for (const auto& frame : e.landmark_frames)
    for (std::size_t l = 0; l < frame.size(); ++l)
      if (finite(frame[l])) include(frame[l], landmark_radius(e, l));
  double extent = std::max(x_high - x_low, y_high - y_low);
  if (!(extent > 0) || !std::isfinite(extent)) {  // nothing drawn, or one point
    const bool empty = !std::isfinite(x_low);
    x_low = x_high = empty ? 0 : x_low, y_low = y_high = empty ? 0 : y_low;
    extent = 2;
  }
  side_ = extent * 1.1;  // a margin of 5 % each side
  x_min_ = (x_low + x_high) / 2 - side_ / 2;
  y_min_ = (y_low + y_high) / 2 - side_ / 2;
  const double k = pixels / 480.0;  // the layout of draw_scene, designed at 480 pixels
  top_ = 36 * k;
  plot_side_ = pixels - 80 * k;  // title band above, ticks and caption below
  left_ = 48 * k;
  scale_ = plot_side_ / side_;
}

std::pair<double, double> ParticleView::to_pixel(double x, double y) const {
  return {left_ + (x - x_min_) * scale_, top_ + (y_min_ + side_ - y) * scale_};
}

void render_episode(const std::filesystem::path& path, const ParticleEpisode& episode) {
  const std::string ext = lower_extension(path);
  if (ext != ".png" && ext != ".svg" && ext != ".gif") {
    throw core::Error("cannot draw " + path.string(),
                      "an episode's file name must end in .png, .svg (a still) or .gif (an "
                      "animation)");
  }
  check_episode(path, episode);
  if (ext == ".gif") {
    render_gif(path, episode);
    return;
  }
  const ParticleView view(episode, episode.pixels);
  render_figure(path, episode.pixels, episode.pixels, [&](cairo_t* cr) {
    draw_scene(cr, episode, view, episode.frames.size() - 1, episode.caption);
  });
}

std::vector<std::uint8_t> render_rgb(const ParticleEpisode& episode) {
  check_episode("the rgb_array image", episode);
  const ParticleView view(episode, episode.pixels);
  cairo_surface_t* surface =
      cairo_image_surface_create(CAIRO_FORMAT_RGB24, episode.pixels, episode.pixels);
  cairo_t* cr = cairo_create(surface);
  draw_scene(cr, episode, view, episode.frames.size() - 1, episode.caption);
  cairo_surface_flush(surface);
  const cairo_status_t status = cairo_status(cr);
  std::vector<std::uint8_t> rgb;
  if (status == CAIRO_STATUS_SUCCESS) {
    const auto side = static_cast<std::size_t>(episode.pixels);
    rgb.resize(side * side * 3);
    const unsigned char* data = cairo_image_surface_get_data(surface);
    const int stride = cairo_image_surface_get_stride(surface);
    for (std::size_t y = 0; y < side; ++y) {
      const auto* row = reinterpret_cast<const std::uint32_t*>(data + y * stride);
      for (std::size_t x = 0; x < side; ++x) {  // RGB24: 0x00RRGGBB in native order
        std::uint8_t* pixel = rgb.data() + (y * side + x) * 3;
        pixel[0] = static_cast<std::uint8_t>(row[x] >> 16);
        pixel[1] = static_cast<std::uint8_t>(row[x] >> 8);
        pixel[2] = static_cast<std::uint8_t>(row[x]);
      }
    }
  }
  cairo_destroy(cr);
  cairo_surface_destroy(surface);
  if (status != CAIRO_STATUS_SUCCESS) {
    throw core::Error(std::string("cannot draw the rgb_array image: ") +
                      cairo_status_to_string(status));
  }
  return rgb;
}

}  // namespace coral::viz
