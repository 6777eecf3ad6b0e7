#pragma once
// Turning decoded pixels of any frame source into the sensor's input: counts into cd/m² (sRGB
// decoded for 8-bit data), luminance from linear RGB, and resizing to the sensor. Shared by the image
// folder and the video source so that an 8-bit PNG and the same picture in a video give one input.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "frame_channel_pick.h"
#include "leo/eventcam/io/frame_source.h"

namespace leo::eventcam {

// Rec.709 / sRGB primaries, as the renderer's luminance.
inline float luminanceOfLinearRgb(float r, float g, float b) { return 0.2126f * r + 0.7152f * g + 0.0722f * b; }

// cd/m² of each 8-bit code: sRGB-decoded unless linear, then × cd_m2_per_count (a linear count is
// 1/255 of white).
std::vector<float> eightBitTable(const FrameSourceOptions& o);

// The frame held by an image of w × h with these parts (each part's channel names; grey_part as for
// pickLuminance): the luminance picked and read by read(pick) (the pick's channel range in cd/m²,
// interleaved per pixel), with o.colour R G B too (a grey frame without them: R = G = B =
// luminance), fitted to the sensor. Shared by the OpenEXR and the OpenImageIO readers, which differ
// only in how they read a range.
DecodedFrame decodePickedChannels(const std::vector<std::vector<std::string>>& parts, int grey_part, int w, int h,
                                  const FrameSourceOptions& o, const std::string& what,
                                  const std::function<std::vector<float>(const ChannelPick&)>& read);

// Planes (luminance and, when o.colour, R G B interleaved) of w × h, resized to the sensor when they
// are of another size and o.resize allows it; else InputError naming `what`.
DecodedFrame fitToSensor(DecodedFrame frame, int w, int h, const FrameSourceOptions& o, const std::string& what);

// The frame of BGR 8-bit pixels (a video frame), w × h, in the sensor's units.
DecodedFrame decodeBgr8(const std::uint8_t* bgr, int w, int h, std::size_t row_bytes, const std::vector<float>& table,
                        const FrameSourceOptions& o, const std::string& what);

}  // namespace leo::eventcam
