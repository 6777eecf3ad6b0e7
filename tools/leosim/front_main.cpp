// leosim: the program users run. It runs `leosim events` itself and hands every other command to
// leosim-full beside it (exec, same arguments), like git's built-in and external commands. The
// reason is start-up: leosim-full links LibTorch, Embree, OpenImageIO and OpenCV, whose shared
// libraries take 0.9 s to load and initialise, while `events` turns a run's 307 EXR frames into
// events in a fraction of that. This program links only what `events` needs on EXR frames
// (OpenEXR, HDF5, TBB, the config reader); when the command needs more (an image or video source,
// APS output) it hands that to leosim-full too, before anything is written.
#include <unistd.h>

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>

#include "cli_main.h"
#include "leo/eventcam/io/media_codecs.h"

namespace {

// exec leosim-full with our arguments; returns only on failure.
int handToFullProgram(char** argv) {
  std::error_code ec;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", ec);
  const std::filesystem::path full = (ec ? std::filesystem::path(argv[0]) : self).parent_path() / "leosim-full";
  ::execv(full.c_str(), argv);
  std::fprintf(stderr, "leosim: internal error: cannot run %s: %s\n", full.c_str(), std::strerror(errno));
  return 1;
}

// The subcommand: the first argument that is not one of the global flags.
std::string subcommand(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a != "-q" && a != "--quiet" && a != "-v" && a != "--verbose") return a;
  }
  return "";
}

}  // namespace

int main(int argc, char** argv) {
  if (subcommand(argc, argv) != "events") return handToFullProgram(argv);
  try {
    return leo::cli::runCli(argc, argv, [](CLI::App& app, leo::cli::Action& action) { leo::cli::addEventsCommand(app, action); });
  } catch (const leo::eventcam::MediaCodecsMissing&) {
    return handToFullProgram(argv);
  }
}
