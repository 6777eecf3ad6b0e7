#pragma once
// A picture of one window's detection stages, side by side: the event histogram (log scale), the
// ring filter's probability, and the skeleton (grey) with RANSAC's inliers (green), the fitted
// ellipse (red) and, when known, the true ellipse (blue).
#include <filesystem>
#include <optional>

#include "leo/detect/pipeline.h"

namespace leo::detect {

void writeTraceImage(const std::filesystem::path& png, const DetectionTrace& trace, const WindowDetection& detection,
                     const std::optional<Ellipse>& truth = std::nullopt);

}  // namespace leo::detect
