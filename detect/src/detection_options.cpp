// DetectionOptions::check() apart from the pipeline, so that reading a config (sim/config) does not
// pull the pipeline's object, and LibTorch with it, into programs that never detect.
#include <fmt/format.h>

#include "leo/core/error.h"
#include "leo/detect/pipeline.h"

namespace leo::detect {
namespace {

// A nested struct's error at its dotted field ("ransac.min_inliers"), the key a config writes.
template <class Options>
void checkWithin(const char* section, const Options& options) {
  try {
    options.check();
  } catch (const OptionError& e) {
    throw OptionError(std::string(section) + "." + e.field(), e.expected(), e.got());
  }
}

}  // namespace

void DetectionOptions::check() const {
  checkWithin("noise_filter", noise_filter);
  window.check();  // the window's and the skeleton's keys sit in detect: itself
  skeleton.check();
  checkWithin("ransac", ransac);
  checkWithin("refine", refine);
  if (!(ring_radius_m > 0.0)) throw OptionError("ring_radius_m", "a number > 0", fmt::format("{}", ring_radius_m));
  if (!(roi_scale >= 1.0)) throw OptionError("roi_scale", "a number >= 1", fmt::format("{}", roi_scale));
  if (roi_margin_px < 0) throw OptionError("roi_margin_px", "an integer >= 0", std::to_string(roi_margin_px));
  checkWithin("tracker", tracker);
  if (!(min_marker_contrast >= 1.0)) throw OptionError("min_marker_contrast", "a number >= 1", fmt::format("{}", min_marker_contrast));
  if (!(markers.radius_m > 0.0 && markers.length_m > 0.0 && markers.width_m > 0.0))
    throw OptionError("markers", "a marker radius, length and width > 0",
                      fmt::format("{}, {}, {}", markers.radius_m, markers.length_m, markers.width_m));
}

}  // namespace leo::detect
