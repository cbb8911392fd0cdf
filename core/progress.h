#pragma once
/// \file
/// A progress line on stderr for long runs: done/total, rate per second and ETA, redrawn at most
/// ten times a second. Silent when stderr is not a terminal (CI logs, pipes) or when disabled.

#include <chrono>
#include <cstdint>
#include <string>

namespace coral::core {

class Progress {
 public:
  /// `label` prefixes the line, `unit` names what is counted ("episodes").
  Progress(std::string label, std::uint64_t total, std::string unit = "episodes");
  ~Progress();
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  /// Records that `done` items are complete (cheap: checks the clock every 256 calls).
  void update(std::uint64_t done) {
    done_ = done;
    if (enabled_ && (++calls_ & 255u) == 0) maybe_draw();
  }
  /// Draws the final line and moves to the next one.
  void finish();

  /// Whether the line is drawn (stderr is a terminal and CORAL_PROGRESS is not 0).
  bool enabled() const { return enabled_; }

 private:
  void maybe_draw();
  void draw(bool final);

  std::string label_;
  std::string unit_;
  std::uint64_t total_;
  std::uint64_t done_ = 0;
  std::uint64_t calls_ = 0;
  bool enabled_;
  bool finished_ = false;
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_draw_;
};

/// Formats seconds as "1h02m", "3m05s" or "4.2s".
std::string format_duration(double seconds);

}  // namespace coral::core
