#include "robots/vision/aruco_calibration.h"

#include <opencv2/aruco.hpp>
#include <opencv2/imgproc.hpp>

#include "core/error.h"

namespace coral::robots::vision {

namespace {

cv::Ptr<cv::aruco::Dictionary> dictionary() {
  return cv::aruco::getPredefinedDictionary(cv::aruco::DICT_4X4_50);
}

// Where the diagonals a0–a2 and a1–a3 of a quadrilateral cross.
cv::Point2d diagonal_crossing(const std::vector<cv::Point2f>& q) {
  const cv::Point2d p = q[0], r = cv::Point2d(q[2]) - p, s0 = q[1], s = cv::Point2d(q[3]) - s0;
  const double denominator = r.x * s.y - r.y * s.x;
  if (std::abs(denominator) < 1e-9) return (p + cv::Point2d(q[2])) * 0.5;
  const double t = ((s0.x - p.x) * s.y - (s0.y - p.y) * s.x) / denominator;
  return p + r * t;
}

}  // namespace

int aruco_dictionary_id() { return cv::aruco::DICT_4X4_50; }

std::vector<FoundMarker> find_aruco_markers(const cv::Mat& image) {
  cv::Mat grey;
  if (image.channels() == 3)
    cv::cvtColor(image, grey, cv::COLOR_BGR2GRAY);
  else
    grey = image;
  std::vector<std::vector<cv::Point2f>> corners;
  std::vector<int> ids;
  auto parameters = cv::aruco::DetectorParameters::create();
  parameters->cornerRefinementMethod = cv::aruco::CORNER_REFINE_SUBPIX;
  cv::aruco::detectMarkers(grey, dictionary(), corners, ids, parameters);
  std::vector<FoundMarker> found;
  for (std::size_t k = 0; k < ids.size(); ++k)
    found.push_back({ids[k], diagonal_crossing(corners[k])});
  return found;
}

std::vector<PointPair> aruco_point_pairs(const cv::Mat& image,
                                         const std::vector<MarkerPosition>& layout) {
  const auto found = find_aruco_markers(image);
  std::vector<PointPair> pairs;
  std::string missing;
  for (const auto& m : layout) {
    bool seen = false;
    for (const auto& f : found) {
      if (f.id != m.id) continue;
      pairs.push_back({f.centre, m.arena});
      seen = true;
      break;
    }
    if (!seen) missing += (missing.empty() ? "" : ", ") + std::to_string(m.id);
  }
  if (pairs.size() < 4)
    throw core::Error("ArUco calibration: " + std::to_string(pairs.size()) +
                          " of the layout's markers found, 4 are needed (missing: " +
                          (missing.empty() ? "none" : missing) + ")",
                      "markers are DICT_4X4_50; make sure each is wholly in view and in focus");
  return pairs;
}

cv::Mat aruco_marker_image(int id, int side) {
  const int cells = 6 + 2;  // 4×4 bits, a black border of one cell, a white quiet zone of one
  const int cell = std::max(1, side / cells);
  cv::Mat marker;
  cv::aruco::drawMarker(dictionary(), id, cell * 6, marker, 1);
  cv::Mat out(cell * cells, cell * cells, CV_8UC1, cv::Scalar(255));
  marker.copyTo(out(cv::Rect(cell, cell, cell * 6, cell * 6)));
  cv::Mat resized;
  cv::resize(out, resized, cv::Size(side, side), 0, 0, cv::INTER_NEAREST);
  return resized;
}

}  // namespace coral::robots::vision
