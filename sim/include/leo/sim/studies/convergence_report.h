#pragma once
// The convergence study's files: convergence.csv (one row per quality, the reference first),
// convergence.md (the same as a table a person reads) and plots/convergence.png (event agreement
// and input noise against the wall time each quality costs).
#include <filesystem>
#include <vector>

#include "leo/sim/studies/convergence_study.h"

namespace leo::sim {

void writeConvergenceReport(const std::filesystem::path& out, const std::vector<ConvergenceRow>& rows,
                            const ConvergenceStudyOptions& options);

}  // namespace leo::sim
