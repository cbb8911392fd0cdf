#pragma once
/// \file
/// Subcommand registration for the `coral` binary: each `apps/<name>_command.cc` defines a
/// function that adds its subcommand to the root CLI11 app, and registers it with
/// `CORAL_REGISTER_COMMAND`. `main.cc` adds them all in name order.
///
/// Exit statuses: 0 success; 1 a run-time failure (`core::Error`: bad file, bad data);
/// 2 wrong arguments (any `CLI::ParseError`, including `CLI::ValidationError` thrown by a
/// command for a semantic argument error).

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace coral::apps {

using CommandSetup = std::function<void(CLI::App& root)>;

struct RegisteredCommand {
  std::string name;
  CommandSetup setup;
};

/// The registry (filled by static initializers before main runs).
std::vector<RegisteredCommand>& command_registry();

struct CommandRegistrar {
  CommandRegistrar(std::string name, CommandSetup setup) {
    command_registry().push_back({std::move(name), std::move(setup)});
  }
};

/// The subcommand `name` of `parent`, created (with `description`) on first use, so that several
/// files can add to one group ("grid dp", "grid learn", ...).
inline CLI::App& command_group(CLI::App& parent, const std::string& name,
                               const std::string& description) {
  for (CLI::App* sub : parent.get_subcommands({})) {
    if (sub->get_name() == name) return *sub;
  }
  CLI::App* group = parent.add_subcommand(name, description);
  group->require_subcommand(1);
  return *group;
}

/// A setting a preset decides and the command line may override: `--NAME` turns it on,
/// `--no-NAME` off, neither leaves `value` empty (the preset's).
inline void add_preset_flag(CLI::App& app, const std::string& name, std::optional<bool>& value,
                            const std::string& description) {
  app.add_flag_function(
      "--" + name + ",!--no-" + name, [&value](std::int64_t count) { value = count > 0; },
      description);
}

#define CORAL_REGISTER_COMMAND(name, setup_function)                                    \
  static ::coral::apps::CommandRegistrar coral_command_registrar_##setup_function(name, \
                                                                                  setup_function)

}  // namespace coral::apps
