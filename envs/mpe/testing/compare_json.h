#pragma once
/// \file
/// The MPE tests' comparison of a recorded episode with coral's replay (gtest expectations).

#include <gtest/gtest.h>

#include <cstring>
#include <string>

#include "core/json.h"

namespace coral::envs::mpe {

// Every number of `want` equals the one at the same place in `got`, bit for bit (so −0.0 ≠ 0.0);
// strings and booleans equal. Returns the count of numbers compared.
inline long compare_json(const core::Json& want, const core::Json& got, const std::string& where) {
  if (want.is_number()) {
    EXPECT_TRUE(got.is_number()) << where;
    if (!got.is_number()) return 0;
    if (want.is_number_integer()) {
      EXPECT_EQ(want.get<long long>(), got.get<long long>()) << where;
    } else {
      const double w = want.get<double>(), g = got.get<double>();
      EXPECT_EQ(std::memcmp(&w, &g, sizeof w), 0) << where << ": MPE2 " << w << ", coral " << g;
    }
    return 1;
  }
  if (want.is_array()) {
    EXPECT_TRUE(got.is_array() && got.size() == want.size()) << where;
    if (!got.is_array() || got.size() != want.size()) return 0;
    long n = 0;
    for (std::size_t k = 0; k < want.size(); ++k)
      n += compare_json(want[k], got[k], where + "[" + std::to_string(k) + "]");
    return n;
  }
  if (want.is_object()) {
    long n = 0;
    for (const auto& [key, value] : want.items()) {
      EXPECT_TRUE(got.contains(key)) << where << "." << key;
      if (got.contains(key)) n += compare_json(value, got[key], where + "." + key);
    }
    return n;
  }
  EXPECT_EQ(want, got) << where;
  return 0;
}

}  // namespace coral::envs::mpe
