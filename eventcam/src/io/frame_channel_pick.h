#pragma once
// Which channels of an image hold the frame: shared by the OpenEXR reader and the OpenImageIO one so
// that a file gives the same frame whichever reads it.
#include <string>
#include <vector>

namespace leo::eventcam {

struct ChannelPick {
  int part = -1;
  int first = 0, count = 0;            // the channel range read from the part
  int y = -1, r = -1, g = -1, b = -1;  // indices within the range; y < 0: luminance from r g b
};

// parts: each part's channel names, in file order; grey_part: a part with one grey channel (plus
// alpha), or -1. The luminance: the wanted channel, else Y, else R G B of one part, else the grey
// channel; throws InputError naming `what` and the channels it has.
ChannelPick pickLuminance(const std::vector<std::vector<std::string>>& parts, const std::string& wanted, int grey_part,
                          const std::string& what);
// R G B of one part, or part -1 when no part has all three.
ChannelPick pickRgb(const std::vector<std::vector<std::string>>& parts);

}  // namespace leo::eventcam
