#pragma once
/// \file
/// Text inside XML or HTML: the FIPA XML envelope (SC00085) the HTTP MTP writes, the pages the
/// dashboard serves.

#include <string>
#include <string_view>

namespace coral::core {

/// `text` with <, >, & and " written as entities, so that it stands as text in an element or a
/// quoted attribute.
inline std::string escape_markup(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    switch (c) {
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '&':
        out += "&amp;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

}  // namespace coral::core
