#pragma once
/// \file
/// The HOST:PORT arguments of the command line (`--web`, ...).

#include <string>
#include <utility>

#include <CLI/CLI.hpp>

namespace coral::apps {

/// Splits "HOST:PORT" (PORT 0..65535, 0 = any free port); throws CLI::ValidationError naming
/// `option` otherwise.
inline std::pair<std::string, int> parse_host_port(const std::string& text,
                                                   const std::string& option) {
  const auto colon = text.rfind(':');
  const std::string port = colon == std::string::npos ? "" : text.substr(colon + 1);
  const bool digits = !port.empty() && port.size() <= 5 &&
                      port.find_first_not_of("0123456789") == std::string::npos;
  if (colon == 0 || !digits || std::stoi(port) > 65535) {
    throw CLI::ValidationError(
        option, "expected HOST:PORT (PORT 0 to 65535, 0 = any free port), not \"" + text + "\"");
  }
  return {text.substr(0, colon), std::stoi(port)};
}

}  // namespace coral::apps
