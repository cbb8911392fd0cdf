#pragma once
/// \file
/// Small text helpers of the ACL code.

#include <string_view>

namespace coral::acl {

/// ASCII case-insensitive equality (FIPA names, performatives and keywords are ASCII).
inline bool equals_ignore_case(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i) {
    char x = a[i], y = b[i];
    if (x >= 'A' && x <= 'Z') x = static_cast<char>(x - 'A' + 'a');
    if (y >= 'A' && y <= 'Z') y = static_cast<char>(y - 'A' + 'a');
    if (x != y) return false;
  }
  return true;
}

}  // namespace coral::acl
