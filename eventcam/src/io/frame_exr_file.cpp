// EXR frames through OpenEXR itself rather than OpenImageIO, whose shared libraries cost a process
// more to load than a run's frames cost to read (media_codecs.h). Parts are independent: only the
// part holding the wanted channel is decompressed, and only that channel is converted.
#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfInputPart.h>
#include <OpenEXR/ImfMultiPartInputFile.h>

#include <exception>

#include "frame_channel_pick.h"
#include "frame_exr_file.h"
#include "frame_pixels.h"
#include "leo/core/error.h"

namespace leo::eventcam {
namespace {

// The pick's channel range of its part, interleaved per pixel like OpenImageIO's read.
std::vector<float> readRange(Imf::MultiPartInputFile& file, const ChannelPick& p, const std::vector<std::vector<std::string>>& parts, int w,
                             int h) {
  Imf::InputPart part(file, p.part);
  const Imath::Box2i window = part.header().dataWindow();
  std::vector<float> values(static_cast<size_t>(w) * static_cast<size_t>(h) * static_cast<size_t>(p.count));
  const size_t x_stride = sizeof(float) * static_cast<size_t>(p.count), y_stride = x_stride * static_cast<size_t>(w);
  Imf::FrameBuffer buffer;
  for (int c = 0; c < p.count; ++c) {
    // OpenEXR addresses the buffer by absolute pixel coordinates: shift the base to the window's origin.
    char* base = reinterpret_cast<char*>(values.data() + c) -
                 static_cast<std::ptrdiff_t>(window.min.x) * static_cast<std::ptrdiff_t>(x_stride) -
                 static_cast<std::ptrdiff_t>(window.min.y) * static_cast<std::ptrdiff_t>(y_stride);
    buffer.insert(parts[static_cast<size_t>(p.part)][static_cast<size_t>(p.first + c)], Imf::Slice(Imf::FLOAT, base, x_stride, y_stride));
  }
  part.setFrameBuffer(buffer);
  part.readPixels(window.min.y, window.max.y);
  return values;
}

}  // namespace

DecodedFrame decodeExrFile(const std::filesystem::path& file, const FrameSourceOptions& o) {
  const std::string what = file.string();
  try {
    Imf::MultiPartInputFile in(what.c_str());
    std::vector<std::vector<std::string>> parts;
    int w = 0, h = 0, grey_part = -1;
    for (int k = 0; k < in.parts(); ++k) {
      const Imath::Box2i window = in.header(k).dataWindow();
      const int pw = window.max.x - window.min.x + 1, ph = window.max.y - window.min.y + 1;
      if (k == 0) w = pw, h = ph;
      if (pw != w || ph != h) throw InputError(what + ": parts of different sizes");
      std::vector<std::string> names;
      for (auto c = in.header(k).channels().begin(); c != in.header(k).channels().end(); ++c) names.emplace_back(c.name());
      if (grey_part < 0 && names.size() == 1) grey_part = k;
      parts.push_back(std::move(names));
    }
    return decodePickedChannels(parts, grey_part, w, h, o, what, [&](const ChannelPick& pick) { return readRange(in, pick, parts, w, h); });
  } catch (const InputError&) {
    throw;
  } catch (const std::exception& e) {
    throw InputError(what + ": cannot read EXR: " + e.what());
  }
}

}  // namespace leo::eventcam
