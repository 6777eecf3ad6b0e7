#include "leo/sim/studies/convergence_metrics.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "leo/core/order_statistics.h"

namespace leo::sim {

EventCountStats eventCountStats(const eventcam::EventStream& events, int width, int height) {
  EventCountStats s;
  std::vector<std::uint8_t> seen(static_cast<size_t>(width) * static_cast<size_t>(height), 0);
  for (const auto& e : events) {
    ++s.events;
    s.on += e.polarity > 0;
    std::uint8_t& px = seen[static_cast<size_t>(e.y) * static_cast<size_t>(width) + e.x];
    s.pixels_with_events += px == 0;
    px = 1;
  }
  return s;
}

std::vector<double> eventCountsPerTile(const eventcam::EventStream& events, int width, int height, int block) {
  const int tiles_x = (width + block - 1) / block, tiles_y = (height + block - 1) / block;
  std::vector<double> counts(static_cast<size_t>(tiles_x) * static_cast<size_t>(tiles_y), 0.0);
  for (const auto& e : events)
    counts[static_cast<size_t>(e.y / block) * static_cast<size_t>(tiles_x) + static_cast<size_t>(e.x / block)] += 1.0;
  return counts;
}

std::vector<double> eventCountsPerTileAndBin(const eventcam::EventStream& events, int width, int height, int block, std::int64_t start_ns,
                                             std::int64_t bin_ns, int bins) {
  const int tiles_x = (width + block - 1) / block, tiles_y = (height + block - 1) / block;
  const size_t tiles = static_cast<size_t>(tiles_x) * static_cast<size_t>(tiles_y);
  std::vector<double> counts(tiles * static_cast<size_t>(std::max(0, bins)), 0.0);
  for (const auto& e : events) {
    if (e.t_ns < start_ns) continue;
    const std::int64_t bin = (e.t_ns - start_ns) / bin_ns;
    if (bin >= bins) continue;
    counts[static_cast<size_t>(bin) * tiles + static_cast<size_t>(e.y / block) * static_cast<size_t>(tiles_x) +
           static_cast<size_t>(e.x / block)] += 1.0;
  }
  return counts;
}

double pearsonCorrelation(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() != b.size()) throw std::invalid_argument("pearsonCorrelation: sizes differ");
  const double n = static_cast<double>(a.size());
  if (a.empty()) return 0.0;
  double ma = 0.0, mb = 0.0;
  for (size_t i = 0; i < a.size(); ++i) ma += a[i], mb += b[i];
  ma /= n, mb /= n;
  double sab = 0.0, saa = 0.0, sbb = 0.0;
  for (size_t i = 0; i < a.size(); ++i) {
    const double da = a[i] - ma, db = b[i] - mb;
    sab += da * db, saa += da * da, sbb += db * db;
  }
  return saa > 0.0 && sbb > 0.0 ? sab / std::sqrt(saa * sbb) : 0.0;
}

namespace {

double rms(const std::vector<double>& v) {
  double s = 0.0;
  for (double x : v) s += x * x;
  return v.empty() ? 0.0 : std::sqrt(s / static_cast<double>(v.size()));
}

}  // namespace

LogInputError logInputError(const std::vector<std::vector<float>>& lux, const std::vector<std::vector<float>>& reference_lux,
                            double dark_lux, double change_limit) {
  if (lux.size() != reference_lux.size()) throw std::invalid_argument("logInputError: frame counts differ");
  std::vector<double> errors, changes;
  std::vector<double> last;
  for (size_t k = 0; k < lux.size(); ++k) {
    if (lux[k].size() != reference_lux[k].size()) throw std::invalid_argument("logInputError: frame sizes differ");
    std::vector<double> e(lux[k].size());
    for (size_t i = 0; i < e.size(); ++i)
      e[i] = std::log(static_cast<double>(lux[k][i]) + dark_lux) - std::log(static_cast<double>(reference_lux[k][i]) + dark_lux);
    for (size_t i = 0; i < e.size(); ++i) {
      errors.push_back(std::abs(e[i]));
      if (!last.empty()) changes.push_back(std::abs(e[i] - last[i]));
    }
    last = std::move(e);
  }
  LogInputError out;
  out.rms = rms(errors);
  out.p99 = errors.empty() ? 0.0 : lowerQuantile(errors, 0.99);
  out.change_rms = rms(changes);
  const auto over = std::count_if(changes.begin(), changes.end(), [&](double c) { return c > change_limit; });
  out.change_over_limit = changes.empty() ? 0.0 : static_cast<double>(over) / static_cast<double>(changes.size());
  return out;
}

}  // namespace leo::sim
