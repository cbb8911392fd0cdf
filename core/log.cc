#include "core/log.h"

#include <cstdlib>

#include <spdlog/sinks/stdout_color_sinks.h>

#include "core/error.h"

namespace coral::core {

void setup_logging(const std::string& level) {
  std::string name = level;
  if (name.empty()) {
    const char* env = std::getenv("CORAL_LOG");
    name = env ? env : "warn";
  }
  const auto parsed = spdlog::level::from_str(name);
  if (parsed == spdlog::level::off && name != "off") {
    throw Error("unknown log level \"" + name + "\"", "use trace, debug, info, warn, error or off");
  }
  auto logger = spdlog::stderr_color_mt("coral");
  logger->set_pattern("[%l] %v");
  logger->set_level(parsed);
  spdlog::set_default_logger(logger);
}

}  // namespace coral::core
