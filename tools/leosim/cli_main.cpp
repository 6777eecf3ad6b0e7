#include "cli_main.h"

#include <cstdio>
#include <exception>
#include <filesystem>
#include <string>

#include "leo/core/build_info.h"
#include "leo/core/error.h"
#include "leo/core/heap.h"
#include "leo/core/log.h"
#include "leo/eventcam/io/media_codecs.h"

namespace leo::cli {
namespace {
// An error may quote what it read (a line of a binary file, a decoder's message): the user still
// gets one line of text, control bytes shown as '?'.
std::string printableLine(const std::string& text) {
  std::string out;
  for (const char c : text) out += static_cast<unsigned char>(c) < ' ' || c == '\x7f' ? '?' : c;
  return out;
}
}  // namespace

int runCli(int argc, char** argv, const std::function<void(CLI::App&, Action&)>& add) {
  keepFreedMemoryForReuse();
  CLI::App app{"leosim: a photometric software twin of a LEO satellite-docking test bench with a DAVIS-346 event camera"};
  app.require_subcommand(1);
  bool quiet = false, verbose = false;
  app.add_flag("-q,--quiet", quiet, "Only warnings and errors");
  app.add_flag("-v,--verbose", verbose, "Debug output");
  app.set_version_flag("--version", [] { return leo::versionText(); });
  // Every option's help shows its default as the option struct sets it, so no help text repeats one.
  app.option_defaults()->always_capture_default();
  Action action;
  add(app, action);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // CLI11 says only "A subcommand is required" for a misspelt one: name it, and what there is.
    for (int i = 1; i < argc; ++i) {
      const std::string word = argv[i];
      if (word.empty() || word[0] == '-') continue;
      const auto known = app.get_subcommands([](const CLI::App*) { return true; });
      std::string names;
      bool found = false;
      for (const CLI::App* sub : known) {
        found = found || sub->get_name() == word;
        names += (names.empty() ? "" : ", ") + sub->get_name();
      }
      if (!found) {
        std::fprintf(stderr, "leosim: error: unknown subcommand '%s' (expected one of: %s; leosim --help lists them)\n", word.c_str(),
                     names.c_str());
        return 2;
      }
      break;
    }
    // --help and --version print and succeed; anything else is a bad command line, said in one line.
    if (e.get_exit_code() == 0) return app.exit(e);
    std::string sub;
    for (const CLI::App* s = &app; !s->get_subcommands().empty();) s = s->get_subcommands().front(), sub += " " + s->get_name();
    std::fprintf(stderr, "leosim: error: %s (leosim%s --help lists the options)\n", e.what(), sub.c_str());
    return 2;
  }
  configureLogging(quiet ? Verbosity::kQuiet : verbose ? Verbosity::kVerbose : Verbosity::kNormal);
  try {
    return action ? action() : 0;
  } catch (const eventcam::MediaCodecsMissing&) {
    throw;
  } catch (const InputError& e) {
    std::fprintf(stderr, "leosim: error: %s\n", printableLine(e.what()).c_str());
    return 2;
  } catch (const std::filesystem::filesystem_error& e) {
    // The outputs are checked before the work; what fails after (a full disk, a folder removed
    // meanwhile) is the file system's answer about the user's path, said as such.
    std::fprintf(stderr, "leosim: error: %s: %s\n", e.path1().string().c_str(), e.code().message().c_str());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "leosim: internal error: %s\n", e.what());
    return 1;
  }
}

}  // namespace leo::cli
