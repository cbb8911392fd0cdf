#pragma once
/// \file
/// Learning curves of run folders, as the dashboard plots them (thesis Fig 3.2: the mean return
/// per block of episodes with ± one standard deviation). Read from, in this order:
///   DIR/blocks.csv           (`coral marl train`: block,mean,std,success_rate), as written;
///   DIR/metrics.csv          (`coral grid learn`: episode,steps,return[,outcome]): mean and
///                            standard deviation of the returns in each block of episodes;
///   DIR/seed-*/metrics.csv   (seeds without blocks.csv): each seed's block means, then their
///                            mean and standard deviation across seeds.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace coral::web {

/// One point of a learning curve.
struct CurvePoint {
  /// Block index, from 0.
  int block = 0;
  double mean = 0;
  double std = 0;
  /// Fraction of successful episodes, when the run folder records outcomes.
  std::optional<double> success_rate;
};

/// A run folder's learning curve.
struct RunCurve {
  /// The folder's name (its last path component).
  std::string name;
  std::filesystem::path path;
  /// Which file(s) it came from, e.g. "blocks.csv".
  std::string source;
  /// Episodes per block (0 when blocks.csv gave the blocks).
  int episodes_per_block = 0;
  std::vector<CurvePoint> points;
};

/// Reads the curve of the run folder `path`, grouping `episodes_per_block` episodes when it
/// reads metrics. Throws core::Error naming the file and line that could not be read, or the
/// folder when it holds none of the files above.
RunCurve load_run_curve(const std::filesystem::path& path, int episodes_per_block = 200);

/// `{"name", "path", "source", "episodes_per_block", "points": [{"block", "mean", "std",
///   "success_rate"?}]}`.
nlohmann::json to_json(const RunCurve& curve);

}  // namespace coral::web
