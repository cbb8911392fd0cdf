#pragma once
/// \file
/// The dashboard page's files (web/page/*), embedded into the binary at build time by
/// web/embed_assets.cmake, so the server needs no files at run time.

#include <string_view>
#include <vector>

namespace coral::web {

/// One embedded file.
struct Asset {
  /// URL path, "/" + the file name (e.g. "/index.html").
  std::string_view path;
  /// The Content-Type to serve it with.
  std::string_view content_type;
  /// The file's bytes.
  std::string_view body;
};

/// Every embedded file (generated).
const std::vector<Asset>& embedded_assets();

}  // namespace coral::web
