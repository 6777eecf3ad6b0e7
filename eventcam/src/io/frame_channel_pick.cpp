#include "frame_channel_pick.h"

#include <fmt/format.h>

#include <algorithm>
#include <initializer_list>

#include "leo/core/error.h"

namespace leo::eventcam {
namespace {

int indexOf(const std::vector<std::string>& names, const std::string& name) {
  const auto it = std::find(names.begin(), names.end(), name);
  return it == names.end() ? -1 : static_cast<int>(it - names.begin());
}

ChannelPick range(int part, std::initializer_list<int> channels) {
  ChannelPick p;
  p.part = part;
  p.first = *std::min_element(channels.begin(), channels.end());
  p.count = *std::max_element(channels.begin(), channels.end()) - p.first + 1;
  return p;
}

}  // namespace

ChannelPick pickRgb(const std::vector<std::vector<std::string>>& parts) {
  for (int part = 0; part < static_cast<int>(parts.size()); ++part) {
    const auto& names = parts[static_cast<size_t>(part)];
    const int r = indexOf(names, "R"), g = indexOf(names, "G"), b = indexOf(names, "B");
    if (r >= 0 && g >= 0 && b >= 0) {
      ChannelPick p = range(part, {r, g, b});
      p.r = r - p.first, p.g = g - p.first, p.b = b - p.first;
      return p;
    }
  }
  return {};
}

ChannelPick pickLuminance(const std::vector<std::vector<std::string>>& parts, const std::string& wanted, int grey_part,
                          const std::string& what) {
  const std::string name = wanted.empty() ? "Y" : wanted;
  for (int part = 0; part < static_cast<int>(parts.size()); ++part)
    if (const int c = indexOf(parts[static_cast<size_t>(part)], name); c >= 0) {
      ChannelPick p = range(part, {c});
      p.y = 0;
      return p;
    }
  std::string list;
  for (const auto& names : parts)
    for (const auto& n : names) list += (list.empty() ? "" : " ") + n;
  if (!wanted.empty()) throw InputError(fmt::format("{}: no channel '{}' (it has: {})", what, wanted, list));
  if (ChannelPick p = pickRgb(parts); p.part >= 0) return p;
  if (grey_part >= 0) {
    ChannelPick p = range(grey_part, {0});
    p.y = 0;
    return p;
  }
  throw InputError(fmt::format("{}: expected a Y channel, R G B, or one grey channel, got {} (name one with --channel)", what, list));
}

}  // namespace leo::eventcam
