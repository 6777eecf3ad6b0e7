#pragma once
// What media_codecs.cpp installs: images through OpenImageIO, videos through OpenCV.
#include <filesystem>
#include <memory>

#include "leo/eventcam/io/frame_source.h"

namespace leo::eventcam {

DecodedFrame decodeImageWithOiio(const std::filesystem::path& file, const FrameSourceOptions& o);
std::unique_ptr<FrameSource> openVideoSource(const std::filesystem::path& path, const FrameSourceOptions& o);

}  // namespace leo::eventcam
