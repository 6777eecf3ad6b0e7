#include "leo/core/log.h"

#include <unistd.h>

#include <spdlog/sinks/stdout_color_sinks.h>

namespace leo {

bool stderrIsTerminal() { return ::isatty(STDERR_FILENO) == 1; }

void configureLogging(Verbosity verbosity) {
  auto logger = spdlog::stderr_color_mt("leosim");
  logger->set_pattern(stderrIsTerminal() ? "%^[%l]%$ %v" : "%Y-%m-%dT%H:%M:%S [%l] %v");
  spdlog::set_default_logger(logger);
  switch (verbosity) {
    case Verbosity::kQuiet: spdlog::set_level(spdlog::level::warn); break;
    case Verbosity::kNormal: spdlog::set_level(stderrIsTerminal() ? spdlog::level::info : spdlog::level::warn); break;
    case Verbosity::kVerbose: spdlog::set_level(spdlog::level::debug); break;
  }
}

}  // namespace leo
