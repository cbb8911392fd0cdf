#include "viz/particles.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <functional>
#include <iterator>
#include <set>
#include <sstream>
#include <string>
#include <tuple>

#include <unistd.h>

#include <cairo.h>
#include <gif_lib.h>
#include <gtest/gtest.h>

#include "core/error.h"

namespace coral::viz {
namespace {

namespace fs = std::filesystem;
using Point = ParticleEpisode::Point;

// Three agents walking in 5 steps from their starts to their ends, apart from each other and
// from the three landmarks, so that the pixel at an agent's centre shows nothing but its disc.
constexpr int kSteps = 5;
const std::vector<Point> kStarts = {{-1.2, -1.0}, {1.0, -1.1}, {0.0, 1.2}};
const std::vector<Point> kEnds = {{-0.6, 0.3}, {0.7, 0.2}, {0.1, 0.5}};

ParticleEpisode three_agents() {
  ParticleEpisode e;
  e.title = "simple_spread, 3 agents";
  e.caption = "return −4.21 over 5 steps";
  e.landmarks = {{-0.9, 0.9}, {0.9, 0.9}, {0.0, -0.5}};
  for (int t = 0; t <= kSteps; ++t) {
    const double s = static_cast<double>(t) / kSteps;
    std::vector<Point> frame;
    for (std::size_t i = 0; i < kStarts.size(); ++i) {
      frame.emplace_back(kStarts[i].first + s * (kEnds[i].first - kStarts[i].first),
                         kStarts[i].second + s * (kEnds[i].second - kStarts[i].second));
    }
    e.frames.push_back(frame);
    e.captions.push_back("t = " + std::to_string(t) + " / 5   return −" +
                         std::to_string(0.84 * t).substr(0, 4));
  }
  return e;
}

// The pixel whose square holds world point p.
std::pair<int, int> pixel_of(const ParticleView& view, Point p) {
  const auto [x, y] = view.to_pixel(p.first, p.second);
  return {static_cast<int>(std::floor(x)), static_cast<int>(std::floor(y))};
}

Rgb from_cairo(std::uint32_t pixel) {
  return {static_cast<std::uint8_t>(pixel >> 16), static_cast<std::uint8_t>(pixel >> 8),
          static_cast<std::uint8_t>(pixel)};
}

// Expects `f` to throw core::Error whose message holds every one of `parts`.
void expect_error(const std::function<void()>& f, const std::vector<std::string>& parts) {
  try {
    f();
    ADD_FAILURE() << "no core::Error thrown";
  } catch (const core::Error& e) {
    for (const auto& part : parts) {
      EXPECT_NE(std::string(e.what()).find(part), std::string::npos)
          << "\"" << e.what() << "\" lacks \"" << part << "\"";
    }
  }
}

class Particles : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("coral_viz_particles_" + std::to_string(getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

// A GIF has one image per frame (frames[0], the state before the first step, then one per step:
// 6 for 5 steps), loops for ever, and shows each agent in its colour where it is.
TEST_F(Particles, GifHasAFramePerStateLoopsAndShowsTheAgents) {
  const ParticleEpisode e = three_agents();
  const fs::path path = dir_ / "episode.gif";
  render_episode(path, e);

  std::ifstream in(path, std::ios::binary);
  std::string stamp(6, ' ');
  in.read(stamp.data(), 6);
  EXPECT_EQ(stamp, "GIF89a");  // the version with the looping and delay extensions

  // Readable as widely as the PNG beside it (giflib's own EGifOpenFileName would give 0600).
  render_episode(dir_ / "episode.png", e);
  EXPECT_EQ(fs::status(path).permissions(), fs::status(dir_ / "episode.png").permissions());

  int error = 0;
  GifFileType* gif = DGifOpenFileName(path.c_str(), &error);
  ASSERT_NE(gif, nullptr) << GifErrorString(error);
  ASSERT_EQ(DGifSlurp(gif), GIF_OK) << GifErrorString(gif->Error);
  EXPECT_EQ(gif->SWidth, 480);
  EXPECT_EQ(gif->SHeight, 480);
  ASSERT_EQ(gif->ImageCount, kSteps + 1);
  ASSERT_NE(gif->SColorMap, nullptr);
  ASSERT_EQ(gif->SColorMap->ColorCount, 256);

  // The NETSCAPE2.0 application extension, before the first image, with loop count 0.
  const SavedImage& first = gif->SavedImages[0];
  bool loops = false;
  for (int b = 0; b + 1 < first.ExtensionBlockCount; ++b) {
    const ExtensionBlock& app = first.ExtensionBlocks[b];
    const ExtensionBlock& data = first.ExtensionBlocks[b + 1];
    if (app.Function == APPLICATION_EXT_FUNC_CODE && app.ByteCount == 11 &&
        std::string(reinterpret_cast<const char*>(app.Bytes), 11) == "NETSCAPE2.0") {
      ASSERT_EQ(data.Function, CONTINUE_EXT_FUNC_CODE);
      ASSERT_EQ(data.ByteCount, 3);
      EXPECT_EQ(data.Bytes[0], 1);
      EXPECT_EQ(data.Bytes[1] | data.Bytes[2] << 8, 0);
      loops = true;
    }
  }
  EXPECT_TRUE(loops);

  for (int f = 0; f < gif->ImageCount; ++f) {
    GraphicsControlBlock control;
    ASSERT_EQ(DGifSavedExtensionToGCB(gif, f, &control), GIF_OK);
    EXPECT_EQ(control.DelayTime, f + 1 == gif->ImageCount ? e.final_delay_cs : e.frame_delay_cs);
    EXPECT_EQ(control.TransparentColor, NO_TRANSPARENT_COLOR);
    const GifImageDesc& d = gif->SavedImages[f].ImageDesc;
    EXPECT_EQ(d.Left, 0);
    EXPECT_EQ(d.Top, 0);
    EXPECT_EQ(d.Width, 480);
    EXPECT_EQ(d.Height, 480);
  }

  const ParticleView view(e, e.pixels);
  const auto colour_at = [&](int frame, Point p) {
    const auto [x, y] = pixel_of(view, p);
    const GifByteType index = gif->SavedImages[frame].RasterBits[y * gif->SWidth + x];
    const GifColorType c = gif->SColorMap->Colors[index];
    return Rgb{c.Red, c.Green, c.Blue};
  };
  for (std::size_t i = 0; i < kEnds.size(); ++i) {
    EXPECT_EQ(colour_at(kSteps, kEnds[i]), agent_colour(i)) << "agent " << i << " at the end";
    EXPECT_EQ(colour_at(0, kStarts[i]), agent_colour(i)) << "agent " << i << " at the start";
    EXPECT_NE(colour_at(0, kEnds[i]), agent_colour(i)) << "agent " << i << " not yet there";
  }
  DGifCloseFile(gif, &error);
}

TEST_F(Particles, PngIsTheStillWithTheAgentsAtTheirEnds) {
  ParticleEpisode e = three_agents();
  e.pixels = 600;
  const fs::path path = dir_ / "episode.png";
  render_episode(path, e);

  cairo_surface_t* png = cairo_image_surface_create_from_png(path.c_str());
  ASSERT_EQ(cairo_surface_status(png), CAIRO_STATUS_SUCCESS);
  EXPECT_EQ(cairo_image_surface_get_width(png), 600);
  EXPECT_EQ(cairo_image_surface_get_height(png), 600);
  const ParticleView view(e, e.pixels);
  const unsigned char* data = cairo_image_surface_get_data(png);
  const int stride = cairo_image_surface_get_stride(png);
  const auto colour_at = [&](Point p) {
    const auto [x, y] = pixel_of(view, p);
    return from_cairo(reinterpret_cast<const std::uint32_t*>(data + y * stride)[x]);
  };
  for (std::size_t i = 0; i < kEnds.size(); ++i) {
    EXPECT_EQ(colour_at(kEnds[i]), agent_colour(i)) << "agent " << i;
  }
  const Rgb white{255, 255, 255};
  EXPECT_EQ(from_cairo(reinterpret_cast<const std::uint32_t*>(data + stride)[1]), white);
  cairo_surface_destroy(png);
}

TEST_F(Particles, RgbIsThePngsPixels) {
  ParticleEpisode e = three_agents();
  e.pixels = 600;
  const fs::path path = dir_ / "episode.png";
  render_episode(path, e);
  const std::vector<std::uint8_t> rgb = render_rgb(e);
  ASSERT_EQ(rgb.size(), 600u * 600u * 3u);
  cairo_surface_t* png = cairo_image_surface_create_from_png(path.c_str());
  ASSERT_EQ(cairo_surface_status(png), CAIRO_STATUS_SUCCESS);
  const unsigned char* data = cairo_image_surface_get_data(png);
  const int stride = cairo_image_surface_get_stride(png);
  int different = 0;
  for (int y = 0; y < 600; ++y) {
    for (int x = 0; x < 600; ++x) {
      const Rgb c = from_cairo(reinterpret_cast<const std::uint32_t*>(data + y * stride)[x]);
      const std::uint8_t* p = rgb.data() + (static_cast<std::size_t>(y) * 600 + x) * 3;
      different += c != Rgb{p[0], p[1], p[2]};
    }
  }
  EXPECT_EQ(different, 0);
  cairo_surface_destroy(png);
  e.frames.clear();
  expect_error([&] { render_rgb(e); }, {"rgb_array", "no frames"});
}

TEST_F(Particles, SvgIsWritten) {
  const fs::path path = dir_ / "episode.svg";
  render_episode(path, three_agents());
  std::ifstream in(path);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("<svg"), std::string::npos);
  EXPECT_NE(text.find("</svg>"), std::string::npos);
}

// The view holds every agent disc and landmark of every frame, is square, and has y up.
TEST_F(Particles, ViewFitsEverythingWithYUp) {
  const ParticleEpisode e = three_agents();
  const ParticleView view(e, 480);
  const double left = view.plot_left(), top = view.plot_top(), side = view.plot_side();
  EXPECT_GT(left, 0);
  EXPECT_GT(top, 0);
  EXPECT_LE(left + side, 480);
  EXPECT_LE(top + side, 480);
  EXPECT_DOUBLE_EQ(view.pixels_per_unit(), side / view.side());
  const auto inside = [&](double x, double y) {
    const auto [px, py] = view.to_pixel(x, y);
    return px > left && px < left + side && py > top && py < top + side;
  };
  for (const auto& frame : e.frames) {
    for (const auto& [x, y] : frame) {
      EXPECT_TRUE(inside(x - 0.15, y - 0.15) && inside(x + 0.15, y + 0.15));
    }
  }
  for (const auto& [x, y] : e.landmarks) EXPECT_TRUE(inside(x, y));
  EXPECT_LT(view.to_pixel(0, 1).second, view.to_pixel(0, 0).second);
  EXPECT_GT(view.to_pixel(1, 0).first, view.to_pixel(0, 0).first);
  // An agent's radius in pixels is its size in world units times the scale.
  const auto [a, b] = view.to_pixel(0, 0);
  EXPECT_NEAR(view.to_pixel(0.15, 0).first - a, 0.15 * view.pixels_per_unit(), 1e-9);
  EXPECT_NEAR(view.to_pixel(0, 0).second - b, 0, 1e-12);
}

TEST(ParticleColours, AgentColoursAreDistinctGifPaletteColours) {
  const auto& palette = gif_palette();
  ASSERT_EQ(palette.size(), 256u);
  std::set<std::tuple<int, int, int>> seen;
  for (std::size_t i = 0; i < 64; ++i) {
    const Rgb c = agent_colour(i);
    EXPECT_NE(std::find(palette.begin(), palette.end(), c), palette.end()) << "agent " << i;
    EXPECT_FALSE(c.r == c.g && c.g == c.b) << "agent " << i << " is grey";
    if (i < 20) {
      EXPECT_TRUE(seen.insert({c.r, c.g, c.b}).second) << "agent " << i;
    }
  }
}

TEST_F(Particles, RefusesABadExtensionAndAnUnwritablePath) {
  const ParticleEpisode e = three_agents();
  const fs::path bmp = dir_ / "episode.bmp";
  expect_error([&] { render_episode(bmp, e); }, {bmp.string(), ".gif"});
  EXPECT_FALSE(fs::exists(bmp));
  for (const char* name : {"episode.gif", "episode.png", "episode.svg"}) {
    const fs::path path = dir_ / "no_such_folder" / name;
    expect_error([&] { render_episode(path, e); }, {"cannot write " + path.string()});
  }
}

TEST_F(Particles, RefusesAnEmptyOrInconsistentEpisode) {
  const fs::path path = dir_ / "episode.gif";
  expect_error([&] { render_episode(path, ParticleEpisode{}); }, {path.string(), "no frames"});
  EXPECT_FALSE(fs::exists(path));

  ParticleEpisode ragged = three_agents();
  ragged.frames[3].pop_back();
  expect_error([&] { render_episode(path, ragged); }, {path.string(), "frame 3 has 2 agents"});

  ParticleEpisode captions = three_agents();
  captions.captions.pop_back();
  expect_error([&] { render_episode(path, captions); }, {path.string(), "5 captions for 6"});

  ParticleEpisode sizes = three_agents();
  sizes.agent_sizes = {0.15, 0.15};
  expect_error([&] { render_episode(path, sizes); }, {path.string(), "2 agent sizes for 3"});
  sizes.agent_sizes = {0.15, 0.0, 0.15};
  expect_error([&] { render_episode(path, sizes); }, {path.string(), "agent 1 has size 0"});

  ParticleEpisode lost = three_agents();
  lost.frames[2][0].first = std::nan("");
  expect_error([&] { render_episode(path, lost); }, {path.string(), "agent 0", "frame 2"});
  EXPECT_FALSE(fs::exists(path));
}

// A single frame (an episode of no steps) draws; without captions the GIF frames still come out.
TEST_F(Particles, OneFrameAndDefaultCaptions) {
  ParticleEpisode e;
  e.frames = {{{0.0, 0.0}}};
  e.agent_sizes = {0.3};
  const fs::path gif_path = dir_ / "still.gif", png_path = dir_ / "still.png";
  render_episode(gif_path, e);
  render_episode(png_path, e);
  int error = 0;
  GifFileType* gif = DGifOpenFileName(gif_path.c_str(), &error);
  ASSERT_NE(gif, nullptr);
  ASSERT_EQ(DGifSlurp(gif), GIF_OK);
  EXPECT_EQ(gif->ImageCount, 1);
  DGifCloseFile(gif, &error);
  EXPECT_TRUE(fs::exists(png_path));
}

}  // namespace
}  // namespace coral::viz
