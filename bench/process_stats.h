#pragma once
/// \file
/// What the benchmarks read of their own process.

#include <filesystem>

namespace coral::bench {

/// The threads of this process now (the entries of /proc/self/task).
inline int thread_count() {
  int n = 0;
  for ([[maybe_unused]] const auto& entry : std::filesystem::directory_iterator("/proc/self/task"))
    ++n;
  return n;
}

}  // namespace coral::bench
