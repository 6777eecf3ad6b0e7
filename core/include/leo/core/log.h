#pragma once
// Logging through spdlog. On a terminal leosim says what it is doing; in a log file or CI it keeps to
// warnings and errors unless asked for more (--verbose), so logs stay readable.
#include <spdlog/spdlog.h>

namespace leo {

enum class Verbosity { kQuiet, kNormal, kVerbose };

// Sets the global level: quiet → warnings only; normal → info on a terminal, warnings otherwise;
// verbose → debug everywhere.
void configureLogging(Verbosity verbosity);
bool stderrIsTerminal();

}  // namespace leo
