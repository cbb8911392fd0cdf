#pragma once
/// \file
/// A scenario's constructor options as MPE2's raw_env takes them (`N=3, local_ratio=0.5, …`),
/// read by name from a JSON object (a reference file's `params`, the command line's `--option
/// key=value`, Python's keyword arguments). Every option read is checked for its type and range;
/// `finish()` refuses an option the scenario does not have, naming it and the accepted ones.
/// MPE2's `render_mode` is not a scenario option (Env and the Python module handle it).

#include <optional>
#include <string>
#include <vector>

#include "core/json.h"

namespace coral::envs::mpe {

class Options {
 public:
  /// `values` must be an object (or null for none); `scenario` names it in errors, and `where`
  /// (e.g. "ep.json.params.") is where the values came from.
  Options(const core::Json& values, std::string scenario, std::string where = "");

  int integer(const std::string& key, int fallback, int min, int max);
  double real(const std::string& key, double fallback, double min, double max);
  bool flag(const std::string& key, bool fallback);
  /// An integer or null (MPE2's `int | None`), null by default.
  std::optional<int> optional_integer(const std::string& key, int min, int max);

  /// The options every MPE2 scenario has: max_cycles, continuous_actions, dynamic_rescaling
  /// (drawing only) and benchmark_data (infos only).
  struct Common {
    int max_cycles = 25;
    bool continuous_actions = false;
    bool dynamic_rescaling = false;
    bool benchmark_data = false;
  };
  Common common();

  /// Throws core::Error for an option no getter read.
  void finish() const;

 private:
  const core::Json* find(const std::string& key);
  [[noreturn]] void wrong(const std::string& key, const std::string& want) const;

  core::Json values_;
  std::string scenario_, where_;
  std::vector<std::string> read_;
};

/// Parses `key=value` (the command line's `--option`): true/false, null/None, an integer, a
/// number, else a string; throws core::Error for text without '='.
std::pair<std::string, core::Json> parse_option(const std::string& text);

}  // namespace coral::envs::mpe
