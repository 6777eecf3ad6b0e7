#include "leo/sim/studies/sensor_characterisation.h"

#include <fmt/format.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <set>

#include "leo/core/atomic_file.h"
#include "leo/core/csv_row.h"
#include "leo/core/error.h"
#include "leo/eventcam/dvs_characterisation.h"
#include "leo/sim/io/time_series_plot.h"

namespace leo::sim {
namespace {

const std::set<std::string>& publishedQuantities() {
  static const std::set<std::string> kQuantities{"background_activity_hz", "leak_rate_hz", "latency_s", "jitter_s", "bandwidth_hz"};
  return kQuantities;
}

// A plot's x: decades of light, since the measurements span five of them.
double decade(double lux) { return std::log10(lux); }

PlotSeries series(const std::string& name, const cv::Scalar& bgr, PlotSeries::Style style) {
  PlotSeries s;
  s.name = name, s.colour_bgr = bgr, s.style = style;
  return s;
}

const cv::Scalar kEmulator{180, 90, 30}, kModel{60, 60, 60}, kPublished{30, 30, 220};

// A point at log10(scale × value) over the light's decade; a value ≤ 0 or infinite (no event, no
// low-pass) has no place on a log axis and is left out.
void addDecadePoint(PlotSeries& s, double lux, double value, double scale) {
  if (value > 0.0 && std::isfinite(value)) s.points.emplace_back(decade(lux), std::log10(scale * value));
}

// One column of the rows over the decades of light.
PlotSeries overLight(const std::string& name, const cv::Scalar& bgr, PlotSeries::Style style,
                     const std::vector<SensorCharacterisationRow>& rows, double SensorCharacterisationRow::*column, double scale = 1.0) {
  PlotSeries s = series(name, bgr, style);
  for (const auto& r : rows) addDecadePoint(s, r.illuminance_lux, r.*column, scale);
  return s;
}

// The published values of these quantities, as crosses where there are any.
void addPublished(PlotPanel& panel, const std::vector<PublishedPoint>& published, const std::set<std::string>& quantities,
                  double scale = 1.0) {
  PlotSeries s = series("published", kPublished, PlotSeries::Style::kCrosses);
  for (const auto& p : published)
    if (quantities.count(p.quantity)) addDecadePoint(s, p.illuminance_lux, p.value, scale);
  if (!s.points.empty()) panel.series.push_back(std::move(s));
}

void writeTable(const std::filesystem::path& csv, const SensorCharacterisation& c) {
  std::string out =
      "illuminance_lux,background_hz,background_model_hz,on_share,shot_hz,leak_hz,latency_median_s,latency_model_s,jitter_s,"
      "bandwidth_hz,bandwidth_model_hz\n";
  for (const auto& r : c.rows)
    out += fmt::format("{},{:.6g},{:.6g},{:.4f},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g}\n", r.illuminance_lux, r.background_hz,
                       r.background_model_hz, r.on_share, r.shot_hz, r.leak_hz, r.latency_median_s, r.latency_model_s, r.jitter_s,
                       r.bandwidth_hz, r.bandwidth_model_hz);
  writeFileAtomically(csv, out);
  std::string s_curve = "contrast,probability,model\n";
  for (const auto& p : c.s_curve) s_curve += fmt::format("{},{:.6f},{:.6f}\n", p.contrast, p.probability, p.model);
  writeFileAtomically(csv.parent_path() / "s_curve.csv", s_curve);
}

}  // namespace

std::vector<PublishedPoint> readPublishedPoints(const std::filesystem::path& csv) {
  std::ifstream in(csv);
  if (!in) throw InputError(csv.string() + ": cannot read the published measurements");
  const std::string file = csv.string();
  std::string line;
  std::getline(in, line);
  if (line != "quantity,illuminance_lux,value,unit,source")
    throw InputError(fmt::format("{}:1: expected the header 'quantity,illuminance_lux,value,unit,source', got '{}'", file, line));
  std::vector<PublishedPoint> points;
  for (int line_no = 2; std::getline(in, line); ++line_no) {
    if (line.empty() || line[0] == '#') continue;
    const std::vector<std::string> cells = splitCsvRow(line);
    if (cells.size() != 5) throw InputError(fmt::format("{}:{}: expected 5 columns, got {}", file, line_no, cells.size()));
    if (!publishedQuantities().count(cells[0]))
      throw InputError(
          fmt::format("{}:{}: quantity '{}' (expected background_activity_hz, leak_rate_hz, latency_s, jitter_s or bandwidth_hz)", file,
                      line_no, cells[0]));
    PublishedPoint p{cells[0], parseCsvNumber(file, line_no, 2, cells[1]), parseCsvNumber(file, line_no, 3, cells[2]), cells[3], cells[4]};
    if (!(p.illuminance_lux > 0.0))
      throw InputError(fmt::format("{}:{}: illuminance_lux: expected a number > 0, got {}", file, line_no, cells[1]));
    points.push_back(std::move(p));
  }
  return points;
}

SensorCharacterisation characteriseSensor(const eventcam::DvsOptions& sensor, const SensorCharacterisationOptions& options,
                                          const std::function<void(int, int)>& on_illuminance) {
  SensorCharacterisation c;
  eventcam::StillLight still;
  still.duration_s = options.still_s;
  const eventcam::LightStep step;
  const int n = static_cast<int>(options.illuminances_lux.size());
  for (int k = 0; k < n; ++k) {
    const double lux = options.illuminances_lux[static_cast<std::size_t>(k)];
    const eventcam::BackgroundActivity ba = eventcam::measureBackgroundActivity(sensor, lux, still);
    const eventcam::StepResponse st = eventcam::measureStep(sensor, lux, options.step_contrast, step);
    SensorCharacterisationRow r;
    r.illuminance_lux = lux;
    r.background_hz = ba.rateHz(), r.background_model_hz = eventcam::modelBackgroundRateHz(sensor, lux);
    r.on_share = ba.events > 0 ? static_cast<double>(ba.on_events) / static_cast<double>(ba.events) : 0.0;
    r.shot_hz = static_cast<double>(ba.shot_events) / ba.pixel_seconds, r.leak_hz = static_cast<double>(ba.leak_events) / ba.pixel_seconds;
    r.latency_median_s = st.median_s, r.latency_model_s = eventcam::modelStepLatencyS(sensor, lux, options.step_contrast);
    r.jitter_s = st.sigma_s;
    r.bandwidth_hz = eventcam::measurePhotoreceptorBandwidthHz(sensor, lux);
    r.bandwidth_model_hz = sensor.lowpass ? eventcam::lowpassCutoffHz(lux, sensor) : std::numeric_limits<double>::infinity();
    c.rows.push_back(r);
    if (on_illuminance) on_illuminance(k + 1, n);
  }
  for (const double contrast : options.s_curve_contrasts) {
    const eventcam::StepResponse st = eventcam::measureStep(sensor, options.s_curve_lux, contrast, step);
    c.s_curve.push_back({contrast, st.probability(), eventcam::modelEventProbability(sensor, contrast)});
  }
  return c;
}

void writeSensorCharacterisation(const std::filesystem::path& dir, const SensorCharacterisation& c,
                                 const std::vector<PublishedPoint>& published) {
  writeTable(dir / "characterisation.csv", c);
  const std::string x_label = "log10 sensor-plane illuminance (lux)";
  using Row = SensorCharacterisationRow;
  const auto dots = PlotSeries::Style::kDots, line = PlotSeries::Style::kLine;
  constexpr double kMsPerS = 1e3;
  PlotPanel ba{"Background activity, still uniform light", "log10 events per pixel per s", {}, -4.0, 2.0, x_label};
  ba.series = {overLight("model", kModel, line, c.rows, &Row::background_model_hz),
               overLight("emulator", kEmulator, dots, c.rows, &Row::background_hz),
               overLight("emulator, leak", {40, 160, 40}, dots, c.rows, &Row::leak_hz)};
  addPublished(ba, published, {"background_activity_hz", "leak_rate_hz"});
  writeTimeSeriesPlot(dir / "background_activity.png", {ba});

  PlotPanel latency{"Latency of a step (light doubled)", "log10 latency (ms)", {}, -2.0, 4.0, x_label};
  latency.series = {overLight("model", kModel, line, c.rows, &Row::latency_model_s, kMsPerS),
                    overLight("emulator median", kEmulator, dots, c.rows, &Row::latency_median_s, kMsPerS)};
  addPublished(latency, published, {"latency_s"}, kMsPerS);
  PlotPanel jitter{"Jitter of that step", "log10 sigma (ms)", {}, -3.0, 3.0, x_label};
  jitter.series = {overLight("emulator", kEmulator, dots, c.rows, &Row::jitter_s, kMsPerS)};
  addPublished(jitter, published, {"jitter_s"}, kMsPerS);
  writeTimeSeriesPlot(dir / "latency.png", {latency, jitter});

  PlotPanel bandwidth{"Photoreceptor bandwidth (-3 dB)", "log10 cutoff (Hz)", {}, -1.0, 4.0, x_label};
  bandwidth.series = {overLight("model", kModel, line, c.rows, &Row::bandwidth_model_hz),
                      overLight("emulator", kEmulator, dots, c.rows, &Row::bandwidth_hz)};
  addPublished(bandwidth, published, {"bandwidth_hz"});
  writeTimeSeriesPlot(dir / "bandwidth.png", {bandwidth});

  PlotPanel s_curve{"Probability of an ON event after a step", "probability", {}, 0.0, 1.0, "contrast step dE/E"};
  PlotSeries p_measured = series("emulator", kEmulator, PlotSeries::Style::kDots),
             p_model = series("model", kModel, PlotSeries::Style::kLine);
  for (const auto& p : c.s_curve)
    p_measured.points.emplace_back(p.contrast, p.probability), p_model.points.emplace_back(p.contrast, p.model);
  s_curve.series = {p_model, p_measured};
  writeTimeSeriesPlot(dir / "s_curve.png", {s_curve});
}

}  // namespace leo::sim
