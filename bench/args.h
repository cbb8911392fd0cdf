#pragma once
/// \file
/// The benchmarks' command-line numbers: a whole number within bounds, or a refusal the caller
/// turns into its usage (exit 2), never an uncaught exception.

#include <cstdlib>

namespace coral::bench {

/// `text` read as a whole number from `least` to `most` into `out`; false (out unchanged) for
/// anything else: empty, trailing characters, out of range.
inline bool whole_number(const char* text, long least, long most, int& out) {
  char* end = nullptr;
  const long n = std::strtol(text, &end, 10);
  if (end == text || *end != '\0' || n < least || n > most) return false;
  out = static_cast<int>(n);
  return true;
}

}  // namespace coral::bench
