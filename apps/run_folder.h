#pragma once
/// \file
/// The run folder: where a command writes what it produced (`--out DIR`), and where `coral plot`
/// and the dashboard read it back. The files a learning run writes:
///
///     config.json   everything that produced it: {"command", "learner", "env": {"name", "config"}}
///     metrics.csv   one row per episode (episode,steps,return[,outcome])
///     policy.json   the policy file (policy/policy_file.h), the one the platform consumes
///     summary.json  the result (evaluation, timings)
///     blocks.csv    coral marl train: block statistics pooled over the seeds (seed-N/ inside)
///
/// and a command's folder may hold run folders of its own (`seed-N/`, the demo's `train-TASK/`)
/// and pictures (the demo's `mission.png`).

#include <filesystem>
#include <string>

#include "core/json.h"
#include "policy/policy_file.h"

namespace coral::apps {

class RunFolder {
 public:
  static constexpr const char* kConfig = "config.json";
  static constexpr const char* kMetrics = "metrics.csv";
  static constexpr const char* kPolicy = "policy.json";
  static constexpr const char* kSummary = "summary.json";
  static constexpr const char* kBlocks = "blocks.csv";

  /// Creates the folder `dir` (and its parents) unless it exists; throws `core::Error` naming it
  /// when that fails or when `dir` is a file.
  explicit RunFolder(std::filesystem::path dir);

  const std::filesystem::path& path() const { return dir_; }
  /// The file `name` in this folder.
  std::filesystem::path file(const std::string& name) const { return dir_ / name; }
  /// The run folder `name` inside this one, created.
  RunFolder folder(const std::string& name) const { return RunFolder(dir_ / name); }

  /// Writes config.json: what `command` ran, the learner's settings and the environment.
  void write_config(const std::string& command, const core::Json& learner,
                    const std::string& env_name, const core::Json& env_config) const;
  /// Writes policy.json; returns its path.
  std::filesystem::path write_policy(const policy::PolicyDocument& document) const;
  /// Writes metrics.csv (the caller formats its rows) and summary.json.
  void write_metrics(const std::string& csv) const;
  void write_summary(const core::Json& summary) const;

 private:
  std::filesystem::path dir_;
};

}  // namespace coral::apps
