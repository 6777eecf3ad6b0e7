#include "leo/sim/report/report.h"

#include "leo/core/error.h"

namespace leo::sim {
namespace fs = std::filesystem;

const char* reportKindName(ReportKind kind) {
  switch (kind) {
    case ReportKind::kRun: return "run";
    case ReportKind::kLightingStudy: return "lighting study";
    case ReportKind::kBenchmark: return "detection benchmark";
    case ReportKind::kConvergenceStudy: return "convergence study";
    case ReportKind::kDataset: return "dataset";
  }
  return "?";
}

ReportKind reportKindOf(const fs::path& dir) {
  if (!fs::is_directory(dir))
    throw InputError(dir.string() + ": not a folder (expected one leosim wrote: a run, a study, a benchmark or a dataset)");
  if (fs::exists(dir / "summary.json") && fs::exists(dir / "labels.csv")) return ReportKind::kRun;
  if (fs::exists(dir / "study.csv")) return ReportKind::kLightingStudy;
  if (fs::exists(dir / "benchmark.csv")) return ReportKind::kBenchmark;
  if (fs::exists(dir / "convergence.csv")) return ReportKind::kConvergenceStudy;
  if (fs::exists(dir / "samples.csv")) return ReportKind::kDataset;
  throw InputError(dir.string() +
                   ": not a finished folder leosim wrote (expected summary.json and labels.csv of a run, study.csv, benchmark.csv, "
                   "convergence.csv or samples.csv)");
}

fs::path writeReport(const fs::path& dir, const fs::path& out) {
  const ReportKind kind = reportKindOf(dir);
  const fs::path page = out.empty() ? dir / "report.html" : out;
  switch (kind) {
    case ReportKind::kRun: writeRunPage(dir, page); break;
    case ReportKind::kLightingStudy: writeLightingStudyPage(dir, page); break;
    case ReportKind::kBenchmark: writeBenchmarkPage(dir, page); break;
    case ReportKind::kConvergenceStudy: writeConvergencePage(dir, page); break;
    case ReportKind::kDataset: writeDatasetPage(dir, page); break;
  }
  return page;
}

}  // namespace leo::sim
