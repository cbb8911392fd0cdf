#pragma once
/// \file
/// Calibration from printed ArUco markers (OpenCV's aruco module, dictionary DICT_4X4_50) at
/// known arena positions: each marker found in the image gives one point pair, its centre (the
/// crossing of its diagonals, which perspective keeps) and the arena position of that centre.

#include <vector>

#include <opencv2/core.hpp>

#include "robots/vision/calibration.h"

namespace coral::robots::vision {

/// The dictionary of the markers (cv::aruco::DICT_4X4_50).
int aruco_dictionary_id();

/// A marker found in an image: its id and the pixel of its centre.
struct FoundMarker {
  int id = 0;
  cv::Point2d centre;
};

/// Every DICT_4X4_50 marker in `image` (BGR or grey).
std::vector<FoundMarker> find_aruco_markers(const cv::Mat& image);

/// The point pairs of the markers of `layout` found in `image` (markers not in the layout are
/// ignored); throws core::Error naming the missing markers when fewer than 4 are found.
std::vector<PointPair> aruco_point_pairs(const cv::Mat& image,
                                         const std::vector<MarkerPosition>& layout);

/// The image of marker `id` (white quiet zone of one cell around it), `side` pixels square.
cv::Mat aruco_marker_image(int id, int side);

}  // namespace coral::robots::vision
