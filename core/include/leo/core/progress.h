#pragma once
// A progress bar with rate and ETA, drawn on stderr only when it is a terminal; in logs and CI it is
// silent so long jobs do not fill them with carriage returns. Thread-safe: workers call advance().
#include <atomic>
#include <chrono>
#include <cstdint>
#include <mutex>
#include <string>

namespace leo {

class Progress {
 public:
  Progress(std::string label, std::uint64_t total, std::string unit = "items");
  // Also forceable, for tests and for `--progress` when piping through a pager.
  Progress(std::string label, std::uint64_t total, std::string unit, bool enabled);
  ~Progress();
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  void advance(std::uint64_t n = 1);
  void finish();
  bool enabled() const { return enabled_; }

  // "[=====>    ] 45% 90/200 frames 3.2 frames/s ETA 0:34", width-limited.
  static std::string formatLine(const std::string& label, std::uint64_t done, std::uint64_t total, const std::string& unit,
                                double elapsed_s);

 private:
  void draw(bool final_line);
  std::string label_, unit_;
  std::uint64_t total_;
  std::atomic<std::uint64_t> done_{0};
  bool enabled_, finished_ = false;
  std::chrono::steady_clock::time_point start_, last_draw_;
  std::mutex mutex_;
};

std::string formatDuration(double seconds);

}  // namespace leo
