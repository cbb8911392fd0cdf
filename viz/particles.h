#pragma once
/// \file
/// An episode of a 2-D particle world (MPE's simple_spread and its kin) drawn as a still (PNG or
/// SVG: every agent's trail over the whole episode, its start as a dashed ring, its final
/// position as a filled disc) or as an animated GIF (one image per frame, the trails growing).
/// Plain data in, so that viz/ depends on nothing but core.
///
/// The picture: a square image `pixels` wide and high; the title above a square plot of the
/// world (y up) with a light grid and ticks on its left and bottom edges; the caption below.
/// The plot is fitted once to everything the episode draws in any frame (agents with their
/// radius, landmarks with theirs) plus a margin of 5 % a side, so it does not move from frame to
/// frame. Agents are discs of their real radius in world units, each in its own colour
/// (`agent_colour`); landmarks are grey discs of their radius with a dark cross over them, drawn
/// above the agents so that a covered landmark stays visible.
///
/// The GIF (GIF89a, written with giflib): one full image per entry of `frames`, all with one
/// global palette (`gif_palette`, each pixel its nearest colour), a NETSCAPE2.0 extension that
/// loops for ever, and a delay per image (`frame_delay_cs`, the last `final_delay_cs`).

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace coral::viz {

/// An 8-bit sRGB colour.
struct Rgb {
  std::uint8_t r = 0, g = 0, b = 0;
  friend bool operator==(const Rgb&, const Rgb&) = default;
};

/// One episode to draw.
struct ParticleEpisode {
  /// (x, y) in world units, y up.
  using Point = std::pair<double, double>;
  std::string title;    ///< above the plot (empty: none)
  std::string caption;  ///< below the still (empty: none); the GIF uses `captions`
  /// frames[t][i]: where agent i is at frame t. frames[0] is the state before the first step,
  /// so an episode of T steps has T + 1 frames; every frame has the same number of agents.
  std::vector<std::vector<Point>> frames;
  /// Radius of each agent (world units, > 0); empty: every agent has MPE's 0.15.
  std::vector<double> agent_sizes;
  /// Colour of each agent; empty: agent_colour(i).
  std::vector<Rgb> agent_colours;
  std::vector<Point> landmarks;
  double landmark_size = 0.05;  ///< radius of every landmark (world units, ≥ 0)
  /// Radius of each landmark; empty: landmark_size for all.
  std::vector<double> landmark_sizes;
  /// Colour of each landmark; empty: grey.
  std::vector<Rgb> landmark_colours;
  /// Landmarks that move or vanish (MPE's treasures): where each is at every frame (one entry
  /// per frame, as many landmarks as `landmarks`; a non-finite position hides it in that frame).
  /// Empty: the landmarks stay where `landmarks` puts them.
  std::vector<std::vector<Point>> landmark_frames;
  /// Below each GIF frame: empty, or one per frame (an empty string leaves that frame without);
  /// empty captions mean "t = k / T" under frame k.
  std::vector<std::string> captions;
  int pixels = 480;          ///< side of the square image (SVG: in points), 160 to 8192
  int frame_delay_cs = 10;   ///< GIF: how long each frame shows, in 1/100 s (0 to 65535)
  int final_delay_cs = 100;  ///< GIF: how long the last frame shows before the loop restarts
};

/// Writes `episode` to `path`, by its extension: .png or .svg the still, .gif the animation
/// (one image per frame, looping forever). Throws `core::Error` naming the file for another
/// extension, an episode with no frames or with fields that disagree (a frame with another
/// number of agents, sizes or captions not one per agent or frame, a position not finite), or a
/// failure to write; a GIF that fails part way is removed.
void render_episode(const std::filesystem::path& path, const ParticleEpisode& episode);

/// The still of `episode` (as render_episode draws it to a PNG) as pixels: `pixels` rows of
/// `pixels` × (red, green, blue) bytes, top row first — the layout of an (H, W, 3) uint8 image,
/// as Gymnasium's and PettingZoo's render() "rgb_array" returns it. Throws `core::Error` for an
/// episode render_episode would refuse.
std::vector<std::uint8_t> render_rgb(const ParticleEpisode& episode);

/// The colour of agent `i`: 20 distinct hand-picked colours, then golden-angle hues. Every one
/// is a colour of `gif_palette()`, so the GIF shows agents in the same colours as the still.
Rgb agent_colour(std::size_t i);

/// The 256 colours of every GIF frame: a 6 × 7 × 6 cube (red, green, blue levels evenly from 0
/// to 255), then four greys. Each pixel is given its nearest colour (no dithering).
const std::vector<Rgb>& gif_palette();

/// Where the picture of `episode` at `pixels` × `pixels` puts world points: the transform the
/// still and every GIF frame share (exposed for tests and for callers that annotate).
class ParticleView {
 public:
  ParticleView(const ParticleEpisode& episode, int pixels);
  /// The image point (x right, y down, in pixels; pixel (i, j) covers [i, i + 1) × [j, j + 1))
  /// of world point (x, y).
  std::pair<double, double> to_pixel(double x, double y) const;
  double pixels_per_unit() const { return scale_; }
  /// The world square shown: [x_min, x_min + side] × [y_min, y_min + side].
  double x_min() const { return x_min_; }
  double y_min() const { return y_min_; }
  double side() const { return side_; }
  /// The plot square on the image: left and top edge and side, in pixels.
  double plot_left() const { return left_; }
  double plot_top() const { return top_; }
  double plot_side() const { return plot_side_; }

 private:
  double x_min_ = 0, y_min_ = 0, side_ = 1;
  double left_ = 0, top_ = 0, plot_side_ = 1, scale_ = 1;
};

}  // namespace coral::viz
