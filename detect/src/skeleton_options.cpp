// Apart from the skeleton itself so that reading a config does not link OpenCV's ximgproc.
#include <fmt/format.h>

#include <string>

#include "leo/core/error.h"
#include "leo/detect/skeleton.h"

namespace leo::detect {

void SkeletonOptions::check() const {
  if (!(binarise_threshold > 0.0f && binarise_threshold < 1.0f))
    throw OptionError("binarise_threshold", "a number in (0, 1)", fmt::format("{}", binarise_threshold));
  if (min_skeleton_px < 6) throw OptionError("min_skeleton_px", "an integer >= 6", std::to_string(min_skeleton_px));
}

}  // namespace leo::detect
