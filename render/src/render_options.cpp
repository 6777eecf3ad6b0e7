// The render options' checks, apart from the path tracer so that a program that reads configs
// without rendering does not link Embree.
#include <fmt/format.h>

#include <cmath>
#include <string>

#include "leo/core/error.h"
#include "leo/render/path_tracer.h"

namespace leo::render {

void AdaptiveSamplingOptions::check() const {
  if (!enabled) return;
  if (min_samples_per_pixel < 1 || min_samples_per_pixel > 1 << 20)
    throw OptionError("min_samples_per_pixel", "an integer in 1..1048576", std::to_string(min_samples_per_pixel));
  if (max_samples_per_pixel < min_samples_per_pixel || max_samples_per_pixel > 1 << 20)
    throw OptionError("max_samples_per_pixel",
                      fmt::format("an integer in {}..1048576 (at least min_samples_per_pixel)", min_samples_per_pixel),
                      std::to_string(max_samples_per_pixel));
  if (!(target_log_error > 0.0 && target_log_error <= 10.0))
    throw OptionError("target_log_error", "a number in (0, 10]", fmt::format("{}", target_log_error));
  if (!(log_floor_cd_m2 > 0.0 && std::isfinite(log_floor_cd_m2)))
    throw OptionError("log_floor_cd_m2", "a number > 0", fmt::format("{}", log_floor_cd_m2));
}

void checkDiffuseFilterOptions(int radius_px, double path_share) {
  if (radius_px < 0 || radius_px > 256)
    throw OptionError("diffuse_filter_radius_px", "an integer in 0..256 (0: off)", std::to_string(radius_px));
  if (!(path_share > 0.0 && path_share <= 1.0))
    throw OptionError("diffuse_filter_path_share", "a number in (0, 1]", fmt::format("{}", path_share));
}

void RenderOptions::check() const {
  adaptive.check();
  if (samples_per_pixel < 1 || samples_per_pixel > 1 << 20)
    throw OptionError("samples_per_pixel", "an integer in 1..1048576", std::to_string(samples_per_pixel));
  if (max_depth < 1 || max_depth > 1000) throw OptionError("max_depth", "an integer in 1..1000", std::to_string(max_depth));
  if (roulette_start_depth < 1) throw OptionError("roulette_start_depth", "an integer >= 1", std::to_string(roulette_start_depth));
  checkDiffuseFilterOptions(diffuse_filter_radius_px, diffuse_filter_path_share);
  if (threads < 0) throw OptionError("threads", "an integer >= 0 (0: all cores)", std::to_string(threads));
}

}  // namespace leo::render
