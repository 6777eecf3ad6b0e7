#pragma once
// Some libraries say what went wrong on stderr before they return an error code (libpng's "libpng
// error: IDAT: Read error", FFmpeg's "moov atom not found"); leosim then says it again in its one
// line. While one of these is alive, file descriptor 2 goes to /dev/null. Counted, so that nested or
// concurrent holders restore the real stderr only when the last one ends.
namespace leo {

class QuietStderr {
 public:
  QuietStderr();
  ~QuietStderr();
  QuietStderr(const QuietStderr&) = delete;
  QuietStderr& operator=(const QuietStderr&) = delete;
};

}  // namespace leo
