#pragma once
// `leosim characterise`: a sensor file's DVS measured as a lab characterises a camera
// (eventcam/dvs_characterisation.h) over five decades of sensor-plane illuminance, written as
// tables, plots and, beside them, the published measurements of the real camera.
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "leo/eventcam/dvs.h"

namespace leo::sim {

// A measurement of the real camera, from a CSV (quantity,illuminance_lux,value,unit,source), where
// quantity is one of background_activity_hz, leak_rate_hz, latency_s, jitter_s, bandwidth_hz.
struct PublishedPoint {
  std::string quantity;
  double illuminance_lux = 0.0, value = 0.0;
  std::string unit, source;
};
std::vector<PublishedPoint> readPublishedPoints(const std::filesystem::path& csv);

struct SensorCharacterisationOptions {
  std::vector<double> illuminances_lux{0.01, 0.1, 1.0, 10.0, 161.0, 1000.0, 10000.0};  // sensor plane; 161: the latency's cited point
  double still_s = 10.0;                                                               // per illuminance, 64 × 64 pixels
  double step_contrast = 1.0;                                                          // the latency step: light doubled
  std::vector<double> s_curve_contrasts{0.05, 0.1, 0.15, 0.2, 0.25, 0.3, 0.35, 0.4, 0.5, 0.7};
  double s_curve_lux = 161.0;
};

struct SensorCharacterisationRow {
  double illuminance_lux = 0.0;
  double background_hz = 0.0, background_model_hz = 0.0, on_share = 0.0, shot_hz = 0.0, leak_hz = 0.0;
  double latency_median_s = 0.0, latency_model_s = 0.0, jitter_s = 0.0;
  double bandwidth_hz = 0.0, bandwidth_model_hz = 0.0;
};

struct SensorCharacterisation {
  std::vector<SensorCharacterisationRow> rows;
  struct SCurvePoint {
    double contrast = 0.0, probability = 0.0, model = 0.0;
  };
  std::vector<SCurvePoint> s_curve;
};

// on_illuminance(k, n): progress, after each of the n illuminances.
SensorCharacterisation characteriseSensor(const eventcam::DvsOptions& sensor, const SensorCharacterisationOptions& options,
                                          const std::function<void(int, int)>& on_illuminance = {});
// characterisation.csv, s_curve.csv and four plots (background activity, latency and jitter,
// bandwidth, S-curve), the published points drawn beside the emulator's.
void writeSensorCharacterisation(const std::filesystem::path& dir, const SensorCharacterisation& c,
                                 const std::vector<PublishedPoint>& published);

}  // namespace leo::sim
