// Apart from the run itself so that reading a scenario does not link the renderer, the detector
// and the plots.
#include <fmt/format.h>

#include <iterator>
#include <string>
#include <utility>

#include "leo/core/error.h"
#include "leo/sim/run/run.h"

namespace leo::sim {

void BagFrameNames::check() const {
  const std::pair<const char*, const std::string*> names[] = {{"world", &world},   {"base", &base}, {"tool", &tool},
                                                              {"mockup", &mockup}, {"ring", &ring}, {"camera", &camera}};
  for (size_t i = 0; i < std::size(names); ++i) {
    if (names[i].second->empty()) throw OptionError(names[i].first, "a frame name", "''");
    for (size_t j = 0; j < i; ++j)
      if (*names[i].second == *names[j].second)
        throw OptionError(names[i].first, fmt::format("a name other than {}'s (each frame its own)", names[j].first),
                          "'" + *names[i].second + "'");
  }
}

void RunOptions::check() const {
  sampling.check();
  if (samples_per_pixel < 1) throw OptionError("samples_per_pixel", "an integer >= 1", std::to_string(samples_per_pixel));
  if (adaptive_sampling.enabled) {
    render::AdaptiveSamplingOptions a = adaptive_sampling;
    if (a.log_floor_cd_m2 == 0.0) a.log_floor_cd_m2 = 1.0;  // 0 stands for the sensor's dark level, resolved later
    try {
      a.check();
    } catch (const OptionError& e) {
      throw OptionError("adaptive_sampling." + e.field(), e.expected(), e.got());
    }
  }
  if (max_depth < 1) throw OptionError("max_depth", "an integer >= 1", std::to_string(max_depth));
  render::checkDiffuseFilterOptions(diffuse_filter_radius_px, diffuse_filter_path_share);
  if (end_s >= 0.0 && !(end_s > start_s))
    throw OptionError("end_s", fmt::format("a time after start_s = {}", start_s), fmt::format("{}", end_s));
  if (!(segment_s > 0.0)) throw OptionError("segment_s", "a number > 0", fmt::format("{}", segment_s));
  for (const auto& f : event_formats)
    if (f != "txt" && f != "npy" && f != "aedat4" && f != "bag")
      throw OptionError("event_formats", "a list of txt, npy, aedat4, bag (events.h5 is always written)", "'" + f + "'");
  bag_frames.check();
}

}  // namespace leo::sim
