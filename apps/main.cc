// The `coral` command line: one subcommand per file in apps/. The commands are spread over three
// executables built side by side (issue 26), so that a heavy library loads only where it is used:
// `coral` (everything but OpenCV and the robot's process), `coral-vision` (coral with the camera
// commands and `demo --camera vision`, on OpenCV) and `coral-robot` (the robot's own process,
// `coral robot`: platform, MQTT, policy, Sphero link and camera feed, nothing else). Each runs
// the others' commands by replacing itself with the executable beside it that has them (execv),
// with the same arguments, so every command is reachable from any of them.

#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <exception>
#include <filesystem>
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

namespace {

// A command another executable has: its name, the executable, and what `coral --help` says of it.
struct Elsewhere {
  const char* command;
  const char* executable;
  const char* description;
};
constexpr Elsewhere kElsewhere[] = {
    {"camera", "coral-vision",
     "the camera PC's vision on OpenCV: render footage, track LEDs, calibrate (runs coral-vision)"},
    {"robot", "coral-robot",
     "one robot agent in its own container, joined to a platform over MQTT (runs coral-robot)"},
};

// True if this executable has the command `name` or one of its group ("camera track").
bool registered(const std::string& name) {
  const auto& r = coral::apps::command_registry();
  return std::any_of(r.begin(), r.end(), [&](const auto& c) {
    return c.name == name || c.name.rfind(name + " ", 0) == 0;
  });
}

// The executable that has the command of `argv` when this one does not (`demo --camera vision`
// is coral-vision's), or nullptr.
const char* elsewhere(int argc, char** argv) {
  int i = 1;
  while (i < argc && argv[i][0] == '-')  // the root's options: --log-level LEVEL
    i += std::strcmp(argv[i], "--log-level") == 0 ? 2 : 1;
  if (i >= argc) return nullptr;
  for (const auto& e : kElsewhere)
    if (argv[i] == std::string(e.command) && !registered(e.command)) return e.executable;
  if (argv[i] == std::string("demo") && !registered("camera")) {
    for (int k = i + 1; k < argc; ++k)
      if ((std::strcmp(argv[k], "--camera") == 0 && k + 1 < argc &&
           std::strcmp(argv[k + 1], "vision") == 0) ||
          std::strcmp(argv[k], "--camera=vision") == 0)
        return "coral-vision";
  }
  return nullptr;
}

// Replaces this process with `executable` from this one's folder, same arguments; returns only
// when that fails (exit status 1, naming the file).
int run_elsewhere(const char* executable, char** argv) {
  std::error_code error;
  const auto self = std::filesystem::read_symlink("/proc/self/exe", error);
  const auto path = (error ? std::filesystem::path(".") : self.parent_path()) / executable;
  ::execv(path.c_str(), argv);
  std::cerr << "coral: error: " << path.string() << ": " << std::strerror(errno) << "\n"
            << "This command is in " << executable
            << ", which is built and installed beside coral (make build)\n";
  return 1;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace coral;
  if (const char* executable = elsewhere(argc, argv)) return run_elsewhere(executable, argv);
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
  for (const auto& e : kElsewhere)  // listed in --help; run by elsewhere() before parsing
    if (!registered(e.command)) app.add_subcommand(e.command, e.description);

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
