#include "web/run_curves.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "core/error.h"

namespace coral::web {
namespace {

namespace fs = std::filesystem;

/// A CSV file with a header row; fields by column name.
struct Table {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  fs::path path;

  int column(const std::string& name, bool required = true) const {
    auto it = std::find(header.begin(), header.end(), name);
    if (it == header.end()) {
      if (required) throw core::Error(path.string() + ": no column \"" + name + "\" in its header");
      return -1;
    }
    return static_cast<int>(it - header.begin());
  }
  double number(size_t row, int column) const {
    const std::string& text = rows[row].at(static_cast<size_t>(column));
    try {
      size_t used = 0;
      double value = std::stod(text, &used);
      if (used == text.size()) return value;
    } catch (const std::exception&) {
    }
    throw core::Error(path.string() + ":" + std::to_string(row + 2) + ": \"" + text +
                      "\" in column \"" + header[static_cast<size_t>(column)] +
                      "\" is not a number");
  }
};

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> fields;
  std::stringstream in(line);
  std::string field;
  while (std::getline(in, field, ',')) fields.push_back(field);
  if (!line.empty() && line.back() == ',') fields.emplace_back();
  return fields;
}

Table read_table(const fs::path& path) {
  std::ifstream in(path);
  if (!in) throw core::Error("cannot open " + path.string());
  Table table;
  table.path = path;
  std::string line;
  if (!std::getline(in, line)) throw core::Error(path.string() + ": empty file (no header)");
  if (!line.empty() && line.back() == '\r') line.pop_back();
  table.header = split(line);
  for (size_t number = 2; std::getline(in, line); ++number) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    auto fields = split(line);
    if (fields.size() != table.header.size()) {
      throw core::Error(path.string() + ":" + std::to_string(number) + ": " +
                        std::to_string(fields.size()) + " fields, the header has " +
                        std::to_string(table.header.size()));
    }
    table.rows.push_back(std::move(fields));
  }
  return table;
}

void mean_std(const std::vector<double>& values, double& mean, double& std) {
  mean = 0;
  for (double v : values) mean += v;
  mean /= static_cast<double>(values.size());
  double squares = 0;
  for (double v : values) squares += (v - mean) * (v - mean);
  std = std::sqrt(squares / static_cast<double>(values.size()));
}

/// Block statistics of one metrics.csv: mean and std of returns per block of episodes.
std::vector<CurvePoint> blocks_of_metrics(const fs::path& path, int per_block) {
  Table table = read_table(path);
  int returns = table.column("return");
  int outcome = table.column("outcome", false);
  std::vector<CurvePoint> points;
  for (size_t start = 0; start < table.rows.size(); start += static_cast<size_t>(per_block)) {
    size_t end = std::min(table.rows.size(), start + static_cast<size_t>(per_block));
    std::vector<double> values;
    int successes = 0;
    for (size_t row = start; row < end; ++row) {
      values.push_back(table.number(row, returns));
      if (outcome >= 0) {
        const std::string& o = table.rows[row][static_cast<size_t>(outcome)];
        successes +=
            o == "1" || o == "success";  // coral writes 1 success, -1 collision, 0 cut by the cap
      }
    }
    CurvePoint point;
    point.block = static_cast<int>(points.size());
    mean_std(values, point.mean, point.std);
    if (outcome >= 0) point.success_rate = successes / static_cast<double>(values.size());
    points.push_back(point);
  }
  return points;
}

}  // namespace

RunCurve load_run_curve(const fs::path& path, int episodes_per_block) {
  core::require(episodes_per_block > 0,
                "episodes per block must be positive, not " + std::to_string(episodes_per_block));
  core::require(fs::is_directory(path), path.string() + " is not a run folder (no such directory)");
  RunCurve curve;
  curve.path = path;
  curve.name = fs::path(path).lexically_normal().filename().string();
  if (curve.name.empty())
    curve.name = fs::path(path).lexically_normal().parent_path().filename().string();

  if (fs::exists(path / "blocks.csv")) {
    Table table = read_table(path / "blocks.csv");
    int block = table.column("block"), mean = table.column("mean"), std = table.column("std");
    int success = table.column("success_rate", false);
    for (size_t row = 0; row < table.rows.size(); ++row) {
      CurvePoint point;
      point.block = static_cast<int>(table.number(row, block));
      point.mean = table.number(row, mean);
      point.std = table.number(row, std);
      if (success >= 0) point.success_rate = table.number(row, success);
      curve.points.push_back(point);
    }
    curve.source = "blocks.csv";
    return curve;
  }
  curve.episodes_per_block = episodes_per_block;
  if (fs::exists(path / "metrics.csv")) {
    curve.points = blocks_of_metrics(path / "metrics.csv", episodes_per_block);
    curve.source = "metrics.csv";
    return curve;
  }
  std::vector<fs::path> seeds;
  for (const auto& entry : fs::directory_iterator(path)) {
    if (entry.path().filename().string().rfind("seed-", 0) == 0 &&
        fs::exists(entry.path() / "metrics.csv")) {
      seeds.push_back(entry.path() / "metrics.csv");
    }
  }
  if (seeds.empty()) {
    throw core::Error(path.string() + " holds no blocks.csv, metrics.csv or seed-*/metrics.csv",
                      "pass a folder written by `coral grid learn` or `coral marl train`");
  }
  std::sort(seeds.begin(), seeds.end());
  std::vector<std::vector<CurvePoint>> per_seed;
  size_t blocks = static_cast<size_t>(-1);
  for (const auto& seed : seeds) {
    per_seed.push_back(blocks_of_metrics(seed, episodes_per_block));
    blocks = std::min(blocks, per_seed.back().size());
  }
  for (size_t b = 0; b < blocks; ++b) {
    std::vector<double> means;
    for (const auto& seed : per_seed) means.push_back(seed[b].mean);
    CurvePoint point;
    point.block = static_cast<int>(b);
    mean_std(means, point.mean, point.std);
    curve.points.push_back(point);
  }
  curve.source = "seed-*/metrics.csv (" + std::to_string(seeds.size()) + " seeds)";
  return curve;
}

nlohmann::json to_json(const RunCurve& curve) {
  nlohmann::json points = nlohmann::json::array();
  for (const auto& p : curve.points) {
    nlohmann::json point = {{"block", p.block}, {"mean", p.mean}, {"std", p.std}};
    if (p.success_rate) point["success_rate"] = *p.success_rate;
    points.push_back(std::move(point));
  }
  return {{"name", curve.name},
          {"path", curve.path.string()},
          {"source", curve.source},
          {"episodes_per_block", curve.episodes_per_block},
          {"points", std::move(points)}};
}

}  // namespace coral::web
