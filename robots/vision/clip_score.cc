#include "robots/vision/clip_score.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

namespace coral::robots::vision {

std::string ClipScore::summary() const {
  char text[256];
  std::snprintf(text, sizeof text,
                "fixes %zu/%zu, mean %.2f, p95 %.2f, max %.2f units, swaps %zu, hidden %zu (%zu "
                "detected), missed %zu",
                fixes, robot_frames - hidden, mean_error, p95_error, max_error, swaps, hidden,
                hidden_detected, missed);
  return text;
}

ClipScore score_fixes(const std::vector<TruthRow>& truth, const std::vector<TruthRow>& fixes) {
  std::map<std::pair<int, int>, const TruthRow*> fix_of;
  for (const auto& f : fixes) fix_of[{f.frame, f.robot}] = &f;
  std::map<int, std::vector<const TruthRow*>> frames;
  for (const auto& t : truth) frames[t.frame].push_back(&t);
  ClipScore s;
  std::vector<double> errors;
  for (const auto& [frame, rows] : frames) {
    for (const TruthRow* t : rows) {
      ++s.robot_frames;
      const auto it = fix_of.find({frame, t->robot});
      const bool detected = it != fix_of.end() && it->second->detected;
      if (!t->detected) {
        ++s.hidden;
        if (detected) ++s.hidden_detected;
        continue;
      }
      if (!detected) {
        ++s.missed;
        continue;
      }
      const TruthRow& f = *it->second;
      const double e = std::hypot(f.x - t->x, f.y - t->y);
      errors.push_back(e);
      for (const TruthRow* other : rows) {
        if (other->robot == t->robot) continue;
        if (e > 5.0 && std::hypot(f.x - other->x, f.y - other->y) < e) {
          ++s.swaps;
          break;
        }
      }
    }
  }
  s.fixes = errors.size();
  if (!errors.empty()) {
    double sum = 0;
    for (double e : errors) sum += e;
    s.mean_error = sum / static_cast<double>(errors.size());
    std::sort(errors.begin(), errors.end());
    s.max_error = errors.back();
    s.p95_error =
        errors[static_cast<std::size_t>(std::ceil(0.95 * static_cast<double>(errors.size()))) - 1];
  }
  return s;
}

}  // namespace coral::robots::vision
