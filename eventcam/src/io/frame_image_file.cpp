// Frames from images OpenImageIO reads (PNG, TIFF, JPEG, ...; EXR has its own reader): the part
// holding the wanted channel is found first and only that channel range is read.
#include <OpenImageIO/imageio.h>

#include <cmath>

#include "frame_channel_pick.h"
#include "frame_pixels.h"
#include "leo/core/error.h"
#include "media_frame_decoders.h"

namespace leo::eventcam {
namespace {

// The channel range of the pick's part as floats in cd/m².
std::vector<float> readRange(OIIO::ImageInput& in, const ChannelPick& p, const FrameSourceOptions& o, const std::string& what) {
  in.seek_subimage(p.part, 0);
  const OIIO::ImageSpec& spec = in.spec();
  const size_t n = static_cast<size_t>(spec.width) * static_cast<size_t>(spec.height);
  std::vector<float> values(n * static_cast<size_t>(p.count));
  const auto base = static_cast<OIIO::TypeDesc::BASETYPE>(spec.format.basetype);
  if (base == OIIO::TypeDesc::UINT8) {
    // Through the table: sRGB decoding is not linear, so it needs the codes, not normalised floats.
    std::vector<std::uint8_t> codes(values.size());
    if (!in.read_image(p.part, 0, p.first, p.first + p.count, OIIO::TypeDesc::UINT8, codes.data()))
      throw InputError(what + ": truncated or corrupt image: " + in.geterror());
    const std::vector<float> table = eightBitTable(o);
    for (size_t i = 0; i < codes.size(); ++i) values[i] = table[codes[i]];
    return values;
  }
  if (!in.read_image(p.part, 0, p.first, p.first + p.count, OIIO::TypeDesc::FLOAT, values.data()))
    throw InputError(what + ": truncated or corrupt image: " + in.geterror());
  if (base != OIIO::TypeDesc::FLOAT && base != OIIO::TypeDesc::HALF && base != OIIO::TypeDesc::DOUBLE) {
    // Integer formats come back normalised to [0, 1]: back to (linear) counts, then cd/m².
    const double scale = o.cd_m2_per_count * (std::pow(2.0, 8.0 * static_cast<double>(spec.format.size())) - 1.0);
    for (auto& v : values) v = static_cast<float>(static_cast<double>(v) * scale);
  }
  return values;
}

}  // namespace

DecodedFrame decodeImageWithOiio(const std::filesystem::path& file, const FrameSourceOptions& o) {
  const std::string what = file.string();
  auto in = OIIO::ImageInput::open(what);
  if (!in) throw InputError(what + ": cannot read image: " + OIIO::geterror());
  const int w = in->spec().width, h = in->spec().height;
  std::vector<std::vector<std::string>> parts;
  int grey_part = -1;
  for (int part = 0; in->seek_subimage(part, 0); ++part) {
    const OIIO::ImageSpec& spec = in->spec();
    if (spec.width != w || spec.height != h) throw InputError(what + ": parts of different sizes");
    parts.push_back(spec.channelnames);
    if (grey_part < 0 && (spec.nchannels == 1 || (spec.nchannels == 2 && spec.alpha_channel == 1))) grey_part = part;
  }
  return decodePickedChannels(parts, grey_part, w, h, o, what, [&](const ChannelPick& pick) { return readRange(*in, pick, o, what); });
}

}  // namespace leo::eventcam
