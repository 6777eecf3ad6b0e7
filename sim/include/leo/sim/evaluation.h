#pragma once
// Scores detections against the rendered ground truth. Each window is compared with the truth at
// its mid time (the nearest labels.csv row). Centre errors are given against both definitions:
// the projection of the ring's 3D centre (detection: the image of the recovered 3D centre) and the
// centre of the ring's image ellipse (detection: the fitted ellipse's centre).
#include <filesystem>
#include <nlohmann/json.hpp>
#include <vector>

#include "leo/detect/pipeline.h"
#include "leo/sim/labels_csv.h"
#include "leo/sim/time_series_plot.h"

namespace leo::sim {

struct ErrorStats {
  std::size_t count = 0;
  double mean = 0, median = 0, p95 = 0, max = 0;
  nlohmann::json json() const;
};
ErrorStats errorStats(std::vector<double> values);

struct WindowScore {
  double t_mid_s = 0.0;
  bool visible = false, found = false;
  double centre_error_px = -1.0, ellipse_centre_error_px = -1.0;  // -1 when not both visible and found
  double position_error_m = -1.0, normal_error_deg = -1.0;
};

struct Evaluation {
  std::vector<WindowScore> windows;
  std::size_t visible = 0, detected_visible = 0, not_visible = 0, false_positives = 0;
  ErrorStats centre_px, ellipse_centre_px, position_m, normal_deg;
  double detectionRate() const { return visible ? static_cast<double>(detected_visible) / static_cast<double>(visible) : 0.0; }
  double falsePositiveRate() const { return not_visible ? static_cast<double>(false_positives) / static_cast<double>(not_visible) : 0.0; }
  nlohmann::json json() const;  // the summary.json "detection" block
};

double windowMidS(const detect::EventWindow& window);
// The labels.csv row nearest to t_s (InputError when there are none).
const LabelRow& nearestLabel(const std::vector<LabelRow>& labels, double t_s);

Evaluation evaluateDetections(const std::vector<detect::WindowDetection>& detections, const std::vector<LabelRow>& labels);

// Pixel error against time (the seed paper's Fig. 6): as a plot panel, and alone as a PNG.
PlotPanel centreErrorPanel(const Evaluation& evaluation);
void plotCentreErrors(const std::filesystem::path& png, const Evaluation& evaluation);

}  // namespace leo::sim
