// leosim-full: every subcommand, with every codec. Users run `leosim` (front_main.cpp), which hands
// it every command but `events` on EXR frames.
#include "cli_main.h"
#include "leo/eventcam/io/media_codecs.h"

int main(int argc, char** argv) {
  leo::eventcam::useMediaCodecs();
  return leo::cli::runCli(argc, argv, [](CLI::App& app, leo::cli::Action& action) {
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
    leo::cli::addBenchmarkCommand(app, action);
    leo::cli::addSlurmCommand(app, action);
    leo::cli::addConfigReferenceCommand(app, action);
    leo::cli::addReportCommand(app, action);
    leo::cli::addCharacteriseCommand(app, action);
  });
}
