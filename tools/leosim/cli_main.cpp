#include "cli_main.h"

#include <cstdio>
#include <exception>

#include "leo/core/build_info.h"
#include "leo/core/error.h"
#include "leo/core/log.h"
#include "leo/eventcam/io/media_codecs.h"

namespace leo::cli {

int runCli(int argc, char** argv, const std::function<void(CLI::App&, Action&)>& add) {
  CLI::App app{"leosim: a photometric software twin of a LEO satellite-docking test bench with a DAVIS-346 event camera"};
  app.require_subcommand(1);
  bool quiet = false, verbose = false;
  app.add_flag("-q,--quiet", quiet, "Only warnings and errors");
  app.add_flag("-v,--verbose", verbose, "Debug output");
  app.set_version_flag("--version", [] { return leo::versionText(); });
  Action action;
  add(app, action);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);
    return rc == 0 ? 0 : 2;
  }
  configureLogging(quiet ? Verbosity::kQuiet : verbose ? Verbosity::kVerbose : Verbosity::kNormal);
  try {
    return action ? action() : 0;
  } catch (const eventcam::MediaCodecsMissing&) {
    throw;
  } catch (const InputError& e) {
    std::fprintf(stderr, "leosim: error: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "leosim: internal error: %s\n", e.what());
    return 1;
  }
}

}  // namespace leo::cli
