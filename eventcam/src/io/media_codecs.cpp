#include "leo/eventcam/io/media_codecs.h"

#include <fmt/format.h>

#include "leo/eventcam/io/aps_files.h"
#include "media_frame_decoders.h"

namespace leo::eventcam {
namespace {

void writeApsFrameFiles(const std::filesystem::path& dir, const ApsFrame& frame, int adc_bits) {
  writeApsPng(dir / fmt::format("{:06d}.png", frame.index), frame, adc_bits);
  writeApsExr(dir / fmt::format("{:06d}.exr", frame.index), frame);
}

}  // namespace

void useMediaCodecs() {
  MediaCodecs& table = const_cast<MediaCodecs&>(mediaCodecs());
  table.decode_image = decodeImageWithOiio;
  table.open_video = openVideoSource;
  table.write_aps_frame = writeApsFrameFiles;
}

}  // namespace leo::eventcam
