#pragma once
#include <filesystem>

#include "leo/eventcam/io/frame_source.h"

namespace leo::eventcam {

// An EXR frame: any parts and channels (frame_channel_pick.h), float, half or uint data.
DecodedFrame decodeExrFile(const std::filesystem::path& file, const FrameSourceOptions& o);

}  // namespace leo::eventcam
