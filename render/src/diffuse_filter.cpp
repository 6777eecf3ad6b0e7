#include "leo/render/diffuse_filter.h"

#include <algorithm>
#include <cmath>

namespace leo::render {

std::int64_t diffuseSurfaceKey(int shape, const Eigen::Vector3d& geometric_normal) {
  if (shape < 0) return -1;
  // Seven steps a unit of each component: faces of a box land far apart, a curved shape breaks into
  // patches whose normals differ by under about 8°.
  auto step = [](double c) { return static_cast<std::int64_t>(std::lround((std::clamp(c, -1.0, 1.0) + 1.0) * 7.0)); };
  return ((static_cast<std::int64_t>(shape) * 16 + step(geometric_normal.x())) * 16 + step(geometric_normal.y())) * 16 +
         step(geometric_normal.z());
}

namespace {

// One pass of the separable box: each pixel's sums over the pixels within radius_px along rows
// (along_rows) or columns that carry its surface key.
void boxPass(int width, int height, bool along_rows, const std::vector<Rgb>& sum_in, const std::vector<double>& count_in,
             const std::vector<std::int64_t>& surface_key, int radius_px, std::vector<Rgb>& sum_out, std::vector<double>& count_out) {
  auto at = [width](int x, int y) { return static_cast<size_t>(y) * static_cast<size_t>(width) + static_cast<size_t>(x); };
  const int extent = along_rows ? width : height;
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      const size_t i = at(x, y);
      if (surface_key[i] < 0) continue;
      const int centre = along_rows ? x : y;
      Rgb s = Rgb::Zero();
      double c = 0.0;
      for (int u = std::max(0, centre - radius_px); u <= std::min(extent - 1, centre + radius_px); ++u) {
        const size_t j = along_rows ? at(u, y) : at(x, u);
        if (surface_key[j] != surface_key[i]) continue;
        s += sum_in[j];
        c += count_in[j];
      }
      sum_out[i] = s, count_out[i] = c;
    }
}

}  // namespace

std::vector<Rgb> filterIncidentRadiance(int width, int height, const std::vector<Rgb>& incident_sum, const std::vector<float>& split_count,
                                        const std::vector<std::int64_t>& surface_key, int radius_px) {
  const size_t n = static_cast<size_t>(width) * static_cast<size_t>(height);
  const std::vector<double> count(split_count.begin(), split_count.end());
  // Rows, then columns, each over the pixels whose key is the centre's.
  std::vector<Rgb> row_sum(n, Rgb::Zero()), sum(n, Rgb::Zero());
  std::vector<double> row_count(n, 0.0), total(n, 0.0);
  boxPass(width, height, true, incident_sum, count, surface_key, radius_px, row_sum, row_count);
  boxPass(width, height, false, row_sum, row_count, surface_key, radius_px, sum, total);
  std::vector<Rgb> mean(n, Rgb::Zero());
  for (size_t i = 0; i < n; ++i)
    if (total[i] > 0.0) mean[i] = sum[i] / total[i];
  return mean;
}

}  // namespace leo::render
