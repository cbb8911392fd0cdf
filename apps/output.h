#pragma once
/// \file
/// Whole lines on stdout (or stderr) from several threads (the line protocols of `coral platform`
/// and `coral robot`, read by their tests and by `coral demo --mqtt`).

#include <iostream>
#include <mutex>
#include <string>

namespace coral::apps {

inline std::mutex& output_mutex() {
  static std::mutex mutex;
  return mutex;
}

/// Prints `line` and a newline, flushed, never interleaved with another thread's line.
inline void print_line(const std::string& line) {
  std::lock_guard lock(output_mutex());
  std::cout << line << std::endl;
}

/// The same on stderr (what a person reads beside a line protocol on stdout).
inline void print_error_line(const std::string& line) {
  std::lock_guard lock(output_mutex());
  std::cerr << line << std::endl;
}

}  // namespace coral::apps
