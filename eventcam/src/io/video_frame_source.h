#pragma once
#include <filesystem>
#include <memory>

#include "leo/eventcam/io/frame_source.h"

namespace leo::eventcam {

// A video through OpenCV's FFmpeg backend: decoded in order (the serial part), each frame's
// conversion to the sensor's units left to the decode step.
std::unique_ptr<FrameSource> openVideoSource(const std::filesystem::path& path, const FrameSourceOptions& o);

}  // namespace leo::eventcam
