#include "leo/render/diffuse_filter.h"

#include <algorithm>
#include <cmath>

namespace leo::render {

std::int64_t diffuseSurfaceKey(int shape, const Eigen::Vector3d& geometric_normal) {
  if (shape < 0) return -1;
  // Seven steps a unit of each component: faces of a box land far apart, a curved shape breaks into
  // patches whose normals differ by under about 8°.
  auto step = [](double c) { return static_cast<std::int64_t>(std::lround((std::clamp(c, -1.0, 1.0) + 1.0) * 7.0)); };
  return ((static_cast<std::int64_t>(shape) * 16 + step(geometric_normal.x())) * 16 + step(geometric_normal.y())) * 16 + step(geometric_normal.z());
}

std::vector<Rgb> filterIncidentRadiance(int width, int height, const std::vector<Rgb>& incident_sum, const std::vector<float>& split_count,
                                        const std::vector<std::int64_t>& surface_key, int radius_px) {
  const size_t n = static_cast<size_t>(width) * static_cast<size_t>(height);
  auto at = [width](int x, int y) { return static_cast<size_t>(y) * static_cast<size_t>(width) + static_cast<size_t>(x); };
  // Rows, then columns, each over the pixels whose key is the centre's.
  std::vector<Rgb> row_sum(n, Rgb::Zero());
  std::vector<double> row_count(n, 0.0);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      const size_t i = at(x, y);
      if (surface_key[i] < 0) continue;
      Rgb s = Rgb::Zero();
      double c = 0.0;
      for (int u = std::max(0, x - radius_px); u <= std::min(width - 1, x + radius_px); ++u) {
        const size_t j = at(u, y);
        if (surface_key[j] != surface_key[i]) continue;
        s += incident_sum[j];
        c += static_cast<double>(split_count[j]);
      }
      row_sum[i] = s, row_count[i] = c;
    }
  std::vector<Rgb> mean(n, Rgb::Zero());
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      const size_t i = at(x, y);
      if (surface_key[i] < 0) continue;
      Rgb s = Rgb::Zero();
      double c = 0.0;
      for (int v = std::max(0, y - radius_px); v <= std::min(height - 1, y + radius_px); ++v) {
        const size_t j = at(x, v);
        if (surface_key[j] != surface_key[i]) continue;
        s += row_sum[j];
        c += row_count[j];
      }
      if (c > 0.0) mean[i] = s / c;
    }
  return mean;
}

}  // namespace leo::render
