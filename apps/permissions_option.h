#pragma once
/// \file
/// `--permissions FILE` of the commands with an ACC (`coral platform main`, `coral robot
/// --jade-df`): who may send what to which agent (platform/permissions.h). A file that cannot be
/// read or is wrong exits with status 2, naming the file and the field.

#include <memory>
#include <string>

#include <CLI/CLI.hpp>

#include "core/error.h"
#include "platform/permissions.h"

namespace coral::apps {

/// The rules of `path`, or none when it is empty.
inline std::shared_ptr<platform::Permissions> read_permissions(const std::string& path) {
  if (path.empty()) return nullptr;
  try {
    return std::make_shared<platform::Permissions>(platform::Permissions::read_file(path));
  } catch (const core::Error& e) {
    throw CLI::ValidationError("--permissions", e.what());
  }
}

/// The help text of --permissions.
inline constexpr const char* kPermissionsHelp =
    "who may send what to which agent of this platform over the ACC (JSON rules, described in "
    "the README's \"A hostile network\"): a message not permitted is answered refuse and never "
    "delivered";

}  // namespace coral::apps
