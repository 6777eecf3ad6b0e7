#pragma once
// The index of a folder of frames: DIR/timestamps.csv with a header "file,t_s" and one row per frame
// (the file relative to DIR, its time in seconds). `leosim run` writes one beside its frames;
// frame_source.h reads the folder.
#include <filesystem>
#include <string>
#include <vector>

namespace leo::eventcam {

struct FrameEntry {
  std::filesystem::path file;  // read: DIR / the row's file; written: as given, relative to DIR
  double t_s = 0.0;
};

// Throws InputError naming timestamps.csv:line for malformed rows and times that do not increase.
std::vector<FrameEntry> readFrameIndex(const std::filesystem::path& dir);
// Writes DIR/timestamps.csv atomically, times rounded to the nanosecond (the emulator's clock).
void writeFrameIndex(const std::filesystem::path& dir, const std::vector<FrameEntry>& frames);

}  // namespace leo::eventcam
