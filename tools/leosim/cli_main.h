#pragma once
// What both leosim programs do around their subcommands: the global flags, parsing, logging, and the
// one place that turns exceptions into exit codes (0 ok, 2 bad input, 1 internal; 3 from --expect).
#include <functional>

#include "commands.h"

namespace leo::cli {

// add registers the program's subcommands. A MediaCodecsMissing escapes to the caller (the lean
// front hands the command to the full program then); every other exception becomes an exit code.
int runCli(int argc, char** argv, const std::function<void(CLI::App&, Action&)>& add);

}  // namespace leo::cli
