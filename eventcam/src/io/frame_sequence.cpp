#include "leo/eventcam/io/frame_sequence.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <fstream>

#include "leo/core/atomic_file.h"
#include "leo/core/error.h"
#include "leo/core/time.h"

namespace leo::eventcam {
namespace fs = std::filesystem;

std::vector<FrameEntry> readFrameIndex(const fs::path& dir) {
  const fs::path index = dir / "timestamps.csv";
  std::ifstream in(index);
  if (!in) throw InputError(index.string() + ": cannot open (a frames folder needs timestamps.csv with 'file,t_s' rows)");
  std::string line;
  // A file saved on Windows ends its lines in CRLF: the \r is not part of a name or a number.
  const auto next_line = [&] {
    if (!std::getline(in, line)) return false;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    return true;
  };
  next_line();
  if (line != "file,t_s") throw InputError(index.string() + ":1: expected the header 'file,t_s', got '" + line + "'");
  std::vector<FrameEntry> frames;
  for (int line_no = 2; next_line(); ++line_no) {
    if (line.empty()) continue;
    const auto comma = line.find(',');
    char* end = nullptr;
    const double t = comma == std::string::npos ? 0.0 : std::strtod(line.c_str() + comma + 1, &end);
    if (comma == std::string::npos || comma == 0 || !end || *end != '\0' || end == line.c_str() + comma + 1)
      throw InputError(fmt::format("{}:{}: expected 'file,t_s', got '{}'", index.string(), line_no, line));
    // Times become int64 nanoseconds: beyond ±kMaxTimeS they would overflow.
    if (!(std::abs(t) <= kMaxTimeS))
      throw InputError(fmt::format("{}:{}: t_s: expected a finite time in seconds within ±1e9, got '{}'", index.string(), line_no,
                                   line.substr(comma + 1)));
    if (!frames.empty() && !(t > frames.back().t_s))
      throw InputError(fmt::format("{}:{}: t_s {} is not after the previous frame's {}", index.string(), line_no, t, frames.back().t_s));
    frames.push_back({dir / line.substr(0, comma), t});
  }
  if (frames.size() < 2) throw InputError(index.string() + ": expected at least 2 frames");
  return frames;
}

void writeFrameIndex(const fs::path& dir, const std::vector<FrameEntry>& frames) {
  std::string text = "file,t_s\n";
  // Times to the nanosecond the emulator keeps, divided rather than multiplied by 1e-9 so that
  // 2.005 s reads "2.005" (the shortest form that reads back to the same nanosecond).
  for (const auto& f : frames)
    text += fmt::format("{},{}\n", f.file.string(), static_cast<double>(std::llround(f.t_s * kNsPerSecond)) / kNsPerSecond);
  writeFileAtomically(dir / "timestamps.csv", text);
}

}  // namespace leo::eventcam
