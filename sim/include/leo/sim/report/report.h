#pragma once
// `leosim report DIR`: one self-contained HTML page (report.html) for each kind of folder leosim
// writes, told apart by the files only that kind has.
//   run              summary.json + labels.csv: summary, APS saturation over time, centre and pose
//                    errors per window, an event-frame viewer (10 ms frames, true and found ellipse,
//                    the APS frame beside)
//   lighting study   study.csv: the table and heat maps over the grid
//   benchmark        benchmark.csv: per-scenario table and charts, pooled error distributions
//   convergence      convergence.csv: the table and the agreement against samples per pixel
//   dataset          samples.csv: counts and a gallery of samples with their labels
// A report holds no wall-clock figure, so the same folder gives the same page.
#include <filesystem>
#include <string>

namespace leo::sim {

enum class ReportKind { kRun, kLightingStudy, kBenchmark, kConvergenceStudy, kDataset };
const char* reportKindName(ReportKind kind);
// InputError naming the folder and what was expected when it is none of them.
ReportKind reportKindOf(const std::filesystem::path& dir);
// Writes the page (out empty: DIR/report.html) and returns its path.
std::filesystem::path writeReport(const std::filesystem::path& dir, const std::filesystem::path& out = {});

// One page of each kind (DIR the folder, out the page).
void writeRunPage(const std::filesystem::path& dir, const std::filesystem::path& out);
void writeLightingStudyPage(const std::filesystem::path& dir, const std::filesystem::path& out);
void writeBenchmarkPage(const std::filesystem::path& dir, const std::filesystem::path& out);
void writeConvergencePage(const std::filesystem::path& dir, const std::filesystem::path& out);
void writeDatasetPage(const std::filesystem::path& dir, const std::filesystem::path& out);

}  // namespace leo::sim
