#include <fmt/format.h>

#include <memory>

#include "commands.h"
#include "leo/core/error.h"
#include "leo/sim/report/report.h"

namespace leo::cli {

void addReportCommand(CLI::App& app, Action& action) {
  auto* cmd = app.add_subcommand("report",
                                 "Write one self-contained HTML page (opened from disk, offline) for a folder leosim wrote: a run, a "
                                 "lighting or convergence study, a detection benchmark or a dataset");
  struct Args {
    std::string dir, out;
  };
  auto a = std::make_shared<Args>();
  cmd->add_option("DIR", a->dir, "The folder")->required();
  cmd->add_option("-o,--out", a->out, "The page (empty: DIR/report.html)");
  cmd->callback([&action, a] {
    action = [a] {
      const sim::ReportKind kind = sim::reportKindOf(a->dir);
      if (!a->out.empty() && std::filesystem::is_directory(a->out))
        throw InputError("--out: expected a file to write the page to, got the folder '" + a->out + "'");
      const std::filesystem::path page = sim::writeReport(a->dir, a->out);
      fmt::print("{} report: wrote {}\n", sim::reportKindName(kind), page.string());
      return 0;
    };
  });
}

}  // namespace leo::cli
