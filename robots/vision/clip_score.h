#pragma once
/// \file
/// How a tracker's fixes compare with a clip's truth (footage_clip.h), robot-frame by
/// robot-frame: position error over the fixes (mean, 95th percentile, largest), identity swaps (a
/// fix nearer another robot's true position than its own, and more than 5 units from its own),
/// hidden robots reported detected (must be 0: never a made-up position), and visible robots
/// missed.

#include <cstddef>
#include <string>
#include <vector>

#include "robots/vision/footage_clip.h"

namespace coral::robots::vision {

struct ClipScore {
  std::size_t robot_frames = 0;
  std::size_t fixes = 0;            ///< detected, and visible in the truth
  std::size_t hidden = 0;           ///< truth: not visible
  std::size_t hidden_detected = 0;  ///< truth not visible, fix detected
  std::size_t missed = 0;           ///< truth visible, fix not detected
  std::size_t swaps = 0;
  double mean_error = 0, p95_error = 0, max_error = 0;
  /// One line: "fixes 480/480, mean 0.41, p95 0.93, max 1.8 units, swaps 0, hidden 30 (0 detected),
  /// missed 2".
  std::string summary() const;
};

/// Scores `fixes` against `truth` (rows matched by frame and robot; a fix missing for a
/// robot-frame counts as not detected).
ClipScore score_fixes(const std::vector<TruthRow>& truth, const std::vector<TruthRow>& fixes);

}  // namespace coral::robots::vision
