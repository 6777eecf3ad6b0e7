#pragma once
// The frame decoders and APS writers that need OpenImageIO (PNG, TIFF, JPEG and the APS image files)
// and OpenCV's videoio (videos). Their shared libraries and those they pull in cost a process some
// 0.6 s to load, more than `leosim events` takes to turn a run's 307 EXR frames into events, so they
// are reached through this table and linked only into programs that call useMediaCodecs() (the full
// leosim, the tests). EXR frames are read by OpenEXR itself, always. Without the table, a frame
// source or APS output that needs it throws MediaCodecsMissing, which the lean `leosim` front takes
// as its cue to hand the command to the full program (tools/leosim/front_main.cpp).
#include <filesystem>
#include <memory>
#include <string>

#include "leo/core/error.h"
#include "leo/eventcam/aps.h"
#include "leo/eventcam/io/frame_source.h"

namespace leo::eventcam {

class MediaCodecsMissing : public InputError {
 public:
  explicit MediaCodecsMissing(const std::string& what) : InputError(what + ": this program reads EXR frames only (run the full leosim)") {}
};

struct MediaCodecs {
  DecodedFrame (*decode_image)(const std::filesystem::path& file, const FrameSourceOptions& o) = nullptr;
  std::unique_ptr<FrameSource> (*open_video)(const std::filesystem::path& file, const FrameSourceOptions& o) = nullptr;
  // NNNNNN.png and NNNNNN.exr of one APS frame in dir.
  void (*write_aps_frame)(const std::filesystem::path& dir, const ApsFrame& frame, int adc_bits) = nullptr;
};

// The table as installed (all null until useMediaCodecs()).
const MediaCodecs& mediaCodecs();
// Installs OpenImageIO's and OpenCV's codecs; linking a call to it links those libraries.
void useMediaCodecs();

}  // namespace leo::eventcam
