#include "robots/vision/calibration.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include <opencv2/calib3d.hpp>

#include "core/error.h"
#include "core/json.h"

namespace coral::robots::vision {

namespace {

cv::Point2d apply(const cv::Matx33d& h, cv::Point2d p) {
  const cv::Vec3d q = h * cv::Vec3d(p.x, p.y, 1.0);
  return {q[0] / q[2], q[1] / q[2]};
}

// Splits `text` at `separator`, trimming white space; empty pieces are dropped.
std::vector<std::string> split(const std::string& text, char separator) {
  std::vector<std::string> out;
  std::stringstream in(text);
  std::string piece;
  while (std::getline(in, piece, separator)) {
    const auto first = piece.find_first_not_of(" \t\n");
    if (first == std::string::npos) continue;
    out.push_back(piece.substr(first, piece.find_last_not_of(" \t\n") - first + 1));
  }
  return out;
}

// "a,b" as two finite numbers; throws naming `what`.
cv::Point2d parse_pair(const std::string& text, const std::string& what) {
  const auto parts = split(text, ',');
  if (parts.size() != 2) throw core::Error(what + ": \"" + text + "\" is not two numbers a,b");
  cv::Point2d p;
  for (int k = 0; k < 2; ++k) {
    std::size_t used = 0;
    double v = 0;
    try {
      v = std::stod(parts[static_cast<std::size_t>(k)], &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != parts[static_cast<std::size_t>(k)].size() || !std::isfinite(v))
      throw core::Error(what + ": \"" + parts[static_cast<std::size_t>(k)] + "\" is not a number");
    (k == 0 ? p.x : p.y) = v;
  }
  return p;
}

cv::Matx33d matrix_field(const core::Json& j, const std::string& key, const std::string& context) {
  const auto rows = core::get_field<std::vector<std::vector<double>>>(j, key, context);
  if (rows.size() != 3 || rows[0].size() != 3 || rows[1].size() != 3 || rows[2].size() != 3)
    throw core::Error(context + "." + key + " is not a 3 × 3 matrix");
  cv::Matx33d m;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) {
      const double v = rows[static_cast<std::size_t>(r)][static_cast<std::size_t>(c)];
      if (!std::isfinite(v))
        throw core::Error(context + "." + key + " has a value that is not finite");
      m(r, c) = v;
    }
  return m;
}

core::Json matrix_json(const cv::Matx33d& m) {
  core::Json rows = core::Json::array();
  for (int r = 0; r < 3; ++r) rows.push_back({m(r, 0), m(r, 1), m(r, 2)});
  return rows;
}

}  // namespace

Calibration::Calibration(cv::Size image_size, cv::Matx33d homography, std::optional<Lens> lens)
    : image_size_(image_size), homography_(homography), lens_(std::move(lens)) {
  core::require(image_size.width > 0 && image_size.height > 0,
                "calibration: the image size must be positive");
  core::require(std::fabs(cv::determinant(homography)) > 1e-12,
                "calibration: the homography is singular",
                "fit it from points that span the arena");
  inverse_ = homography.inv();
}

Calibration Calibration::from_points(cv::Size image_size, const std::vector<PointPair>& pairs,
                                     std::optional<Lens> lens) {
  if (pairs.size() < 4)
    throw core::Error("calibration: " + std::to_string(pairs.size()) +
                          " point pairs, a homography needs at least 4",
                      "give four or more u,v=x,y pairs spread over the arena");
  // Four of the points with no three on a line (in the arena): otherwise the homography is not
  // determined. O(n⁴) over at most the first 40 pairs.
  const std::size_t n = std::min<std::size_t>(pairs.size(), 40);
  auto apart = [&](std::size_t i, std::size_t j, std::size_t k) {
    const cv::Point2d a = pairs[j].arena - pairs[i].arena, b = pairs[k].arena - pairs[i].arena;
    return std::fabs(a.x * b.y - a.y * b.x) > 1e-6 * (1 + a.dot(a) + b.dot(b));
  };
  bool general = false;
  for (std::size_t i = 0; i < n && !general; ++i)
    for (std::size_t j = i + 1; j < n && !general; ++j)
      for (std::size_t k = j + 1; k < n && !general; ++k) {
        if (!apart(i, j, k)) continue;
        for (std::size_t l = k + 1; l < n && !general; ++l)
          general = apart(i, j, l) && apart(i, k, l) && apart(j, k, l);
      }
  std::vector<cv::Point2d> image, arena;
  Calibration undistorter(image_size, cv::Matx33d::eye(), lens);
  for (const auto& p : pairs) {
    image.push_back(undistorter.undistort(p.image));
    arena.push_back(p.arena);
  }
  cv::Mat h;
  if (general) h = cv::findHomography(image, arena, 0);
  if (h.empty())
    throw core::Error("calibration: the point pairs do not determine a homography",
                      "give at least four points, no three of them on one line");
  return Calibration(image_size, cv::Matx33d(h), std::move(lens));
}

cv::Point2d distort_pixel(const Lens& lens, cv::Point2d pixel) {
  const cv::Matx33d& k = lens.camera_matrix;
  const auto& d = lens.distortion;
  const double x = (pixel.x - k(0, 2)) / k(0, 0), y = (pixel.y - k(1, 2)) / k(1, 1);
  const double r2 = x * x + y * y;
  const double radial = 1 + ((d[4] * r2 + d[1]) * r2 + d[0]) * r2;
  const double xd = x * radial + 2 * d[2] * x * y + d[3] * (r2 + 2 * x * x);
  const double yd = y * radial + d[2] * (r2 + 2 * y * y) + 2 * d[3] * x * y;
  return {xd * k(0, 0) + k(0, 2), yd * k(1, 1) + k(1, 2)};
}

cv::Point2d undistort_pixel(const Lens& lens, cv::Point2d pixel) {
  const cv::Matx33d& k = lens.camera_matrix;
  const auto& d = lens.distortion;
  const double x0 = (pixel.x - k(0, 2)) / k(0, 0), y0 = (pixel.y - k(1, 2)) / k(1, 1);
  double x = x0, y = y0;
  for (int iteration = 0; iteration < 20; ++iteration) {
    const double r2 = x * x + y * y;
    const double inverse_radial = 1 / (1 + ((d[4] * r2 + d[1]) * r2 + d[0]) * r2);
    const double dx = 2 * d[2] * x * y + d[3] * (r2 + 2 * x * x);
    const double dy = d[2] * (r2 + 2 * y * y) + 2 * d[3] * x * y;
    x = (x0 - dx) * inverse_radial;
    y = (y0 - dy) * inverse_radial;
  }
  return {x * k(0, 0) + k(0, 2), y * k(1, 1) + k(1, 2)};
}

cv::Point2d Calibration::undistort(cv::Point2d pixel) const {
  return lens_ ? undistort_pixel(*lens_, pixel) : pixel;
}

cv::Point2d Calibration::to_arena(cv::Point2d pixel) const {
  return apply(homography_, undistort(pixel));
}

cv::Point2d Calibration::to_undistorted_image(cv::Point2d arena) const {
  return apply(inverse_, arena);
}

double Calibration::units_per_pixel(cv::Point2d arena) const {
  const cv::Point2d p = to_undistorted_image(arena);
  const cv::Point2d a = apply(homography_, p), bx = apply(homography_, p + cv::Point2d(1, 0)),
                    by = apply(homography_, p + cv::Point2d(0, 1));
  return 0.5 * (cv::norm(bx - a) + cv::norm(by - a));
}

double Calibration::rms_error(const std::vector<PointPair>& pairs) const {
  if (pairs.empty()) return 0.0;
  double sum = 0;
  for (const auto& p : pairs) {
    const cv::Point2d d = to_arena(p.image) - p.arena;
    sum += d.dot(d);
  }
  return std::sqrt(sum / static_cast<double>(pairs.size()));
}

Calibration Calibration::load(const std::filesystem::path& path) {
  const core::Json j = core::read_json_file(path);
  const std::string context = path.string();
  if (core::get_field_or<std::string>(j, "format", context, "") != "coral-camera-calibration")
    throw core::Error(context + ": field \"format\" is not \"coral-camera-calibration\"",
                      "make the file with coral camera calibrate or coral camera render");
  const int version = core::get_field<int>(j, "version", context);
  if (version != 1)
    throw core::Error(context + ": version " + std::to_string(version) +
                      " is not supported (1 is)");
  const auto image = core::get_field<core::Json>(j, "image", context);
  const int width = core::get_field<int>(image, "width", context + ".image");
  const int height = core::get_field<int>(image, "height", context + ".image");
  if (width <= 0 || height <= 0)
    throw core::Error(context + ".image: width and height must be positive");
  const cv::Matx33d h = matrix_field(j, "homography", context);
  if (std::fabs(cv::determinant(h)) <= 1e-12)
    throw core::Error(context + ".homography is singular",
                      "calibrate again from four or more points");
  std::optional<Lens> lens;
  if (j.contains("camera_matrix") || j.contains("distortion")) {
    Lens l;
    l.camera_matrix = matrix_field(j, "camera_matrix", context);
    const auto d = core::get_field<std::vector<double>>(j, "distortion", context);
    if (d.size() != 5)
      throw core::Error(context + ".distortion must hold 5 numbers (k1 k2 p1 p2 k3)");
    for (std::size_t k = 0; k < 5; ++k) l.distortion[k] = d[k];
    lens = l;
  }
  Calibration c(cv::Size(width, height), h, lens);
  if (j.contains("markers")) {
    for (const auto& m : core::get_field<core::Json>(j, "markers", context)) {
      c.markers.push_back({core::get_field<int>(m, "id", context + ".markers[]"),
                           {core::get_field<double>(m, "x", context + ".markers[]"),
                            core::get_field<double>(m, "y", context + ".markers[]")}});
    }
  }
  return c;
}

void Calibration::save(const std::filesystem::path& path) const {
  core::Json j;
  j["format"] = "coral-camera-calibration";
  j["version"] = 1;
  j["image"] = {{"width", image_size_.width}, {"height", image_size_.height}};
  j["homography"] = matrix_json(homography_);
  if (lens_) {
    j["camera_matrix"] = matrix_json(lens_->camera_matrix);
    j["distortion"] = std::vector<double>(lens_->distortion.begin(), lens_->distortion.end());
  }
  if (!markers.empty()) {
    core::Json list = core::Json::array();
    for (const auto& m : markers)
      list.push_back({{"id", m.id}, {"x", m.arena.x}, {"y", m.arena.y}});
    j["markers"] = list;
  }
  core::write_json_file(path, j);
}

std::vector<PointPair> parse_point_pairs(const std::string& text) {
  std::vector<PointPair> out;
  for (const auto& entry : split(text, ';')) {
    const auto sides = split(entry, '=');
    if (sides.size() != 2) throw core::Error("point pair \"" + entry + "\" is not u,v=x,y");
    out.push_back({parse_pair(sides[0], "point pair \"" + entry + "\""),
                   parse_pair(sides[1], "point pair \"" + entry + "\"")});
  }
  return out;
}

std::vector<MarkerPosition> parse_marker_positions(const std::string& text) {
  std::vector<MarkerPosition> out;
  for (const auto& entry : split(text, ';')) {
    const auto sides = split(entry, '=');
    if (sides.size() != 2) throw core::Error("marker \"" + entry + "\" is not id=x,y");
    std::size_t used = 0;
    int id = -1;
    try {
      id = std::stoi(sides[0], &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != sides[0].size() || id < 0)
      throw core::Error("marker \"" + entry + "\": \"" + sides[0] + "\" is not a marker id");
    out.push_back({id, parse_pair(sides[1], "marker \"" + entry + "\"")});
  }
  return out;
}

std::string format_marker_positions(const std::vector<MarkerPosition>& markers) {
  std::string text;
  for (const auto& m : markers) {
    std::ostringstream entry;
    entry << m.id << '=' << m.arena.x << ',' << m.arena.y;
    text += (text.empty() ? "" : ";") + entry.str();
  }
  return text;
}

}  // namespace coral::robots::vision
