#pragma once
/// \file
/// Whole lines on stdout from several threads (the line protocols of `coral platform` and
/// `coral robot`, read by their tests and by `coral demo --mqtt`).

#include <iostream>
#include <mutex>
#include <string>

namespace coral::apps {

/// Prints `line` and a newline, flushed, never interleaved with another thread's line.
inline void print_line(const std::string& line) {
  static std::mutex mutex;
  std::lock_guard lock(mutex);
  std::cout << line << std::endl;
}

}  // namespace coral::apps
