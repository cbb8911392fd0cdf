// The `coral` command line: one binary, one subcommand per file in apps/.

#include <algorithm>
#include <cstdio>
#include <exception>
#include <iostream>

#include <CLI/CLI.hpp>

#include "apps/command.h"
#include "core/error.h"
#include "core/log.h"

namespace coral::apps {
std::vector<RegisteredCommand>& command_registry() {
  static std::vector<RegisteredCommand> registry;
  return registry;
}
}  // namespace coral::apps

int main(int argc, char** argv) {
  using namespace coral;
  CLI::App app{"coral: coordinated multi-agent learning, from simulation to robots", "coral"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "coral 0.1.0");
  std::string log_level;
  app.add_option("--log-level", log_level, "trace, debug, info, warn (default), error or off");
  app.parse_complete_callback([&] { core::setup_logging(log_level); });

  auto& registry = apps::command_registry();
  std::sort(registry.begin(), registry.end(),
            [](const auto& a, const auto& b) { return a.name < b.name; });
  for (const auto& command : registry) command.setup(app);

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "coral: error: " << e.what() << "\n"
              << "Run 'coral --help' or 'coral COMMAND --help' for the usage.\n";
    return 2;
  } catch (const core::Error& e) {
    std::cerr << "coral: error: " << e.what() << "\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "coral: internal error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
