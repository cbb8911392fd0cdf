#pragma once
/// \file
/// Logging set-up: one spdlog logger writing to stderr, level from `--log-level` or CORAL_LOG.

#include <string>

#include <spdlog/spdlog.h>

namespace coral::core {

/// Configures the default logger: stderr, "[level] message"; `level` is one of trace, debug,
/// info, warn, error, off. An empty level reads the CORAL_LOG environment variable (default warn).
void setup_logging(const std::string& level = "");

}  // namespace coral::core
