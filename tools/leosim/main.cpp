#include <cstdio>
#include <exception>

#include "commands.h"
#include "leo/core/build_info.h"
#include "leo/core/error.h"
#include "leo/core/log.h"

int main(int argc, char** argv) {
  CLI::App app{"leosim: a photometric software twin of a LEO satellite-docking test bench with a DAVIS-346 event camera"};
  app.require_subcommand(1);
  bool quiet = false, verbose = false;
  app.add_flag("-q,--quiet", quiet, "Only warnings and errors");
  app.add_flag("-v,--verbose", verbose, "Debug output");
  app.set_version_flag("--version", [] { return leo::versionText(); });

  leo::cli::Action action;
  leo::cli::addAssetsCommand(app, action);
  leo::cli::addCheckCommand(app, action);
  leo::cli::addTruthCommand(app, action);
  leo::cli::addRenderCommand(app, action);
  leo::cli::addRunCommand(app, action);
  leo::cli::addDatasetCommand(app, action);
  leo::cli::addTrainCommand(app, action);
  leo::cli::addDetectCommand(app, action);
  leo::cli::addEvalCommand(app, action);
  leo::cli::addEventsCommand(app, action);
  leo::cli::addStudyCommand(app, action);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);
    return rc == 0 ? 0 : 2;
  }
  leo::configureLogging(quiet ? leo::Verbosity::kQuiet : verbose ? leo::Verbosity::kVerbose : leo::Verbosity::kNormal);
  try {
    return action ? action() : 0;
  } catch (const leo::InputError& e) {
    std::fprintf(stderr, "leosim: error: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "leosim: internal error: %s\n", e.what());
    return 1;
  }
}
