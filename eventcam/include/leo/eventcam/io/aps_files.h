#pragma once
// APS frame files, written atomically.
//   .png  16-bit, 1 (mono) or 3 (RGB) channels; the 10-bit DN are left-justified (DN << 6), the
//         usual unpacked-raw convention, so the image is viewable as it is.
//   .exr  32-bit float channels R G B (or Y) holding the DN, plus "saturated" (0/1).
#include <filesystem>

#include "leo/eventcam/aps.h"

namespace leo::eventcam {

void writeApsPng(const std::filesystem::path& path, const ApsFrame& frame, int adc_bits);
// DN only (the PNG has no saturation map); throws InputError for unreadable or non-16-bit files.
ApsFrame readApsPng(const std::filesystem::path& path, int adc_bits);
void writeApsExr(const std::filesystem::path& path, const ApsFrame& frame);
ApsFrame readApsExr(const std::filesystem::path& path);

}  // namespace leo::eventcam
