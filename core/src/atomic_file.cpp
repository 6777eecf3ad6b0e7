#include "leo/core/atomic_file.h"

#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <mutex>
#include <set>
#include <string>

#include "leo/core/error.h"

namespace leo {
namespace fs = std::filesystem;

fs::path temporaryPathFor(const fs::path& path) {
  // Hidden and pid-tagged: two processes never share a temporary, and globbing *.csv skips it.
  return path.parent_path() / ("." + path.filename().string() + ".tmp-" + std::to_string(::getpid()));
}

namespace {
// A writer killed between creating its temporary and renaming it leaves the temporary behind (a
// Slurm task cancelled mid-run, a ^C). The first atomic write into a folder in a process removes
// the temporaries there whose process is gone, so a resumed build ends with the same files as one
// that never stopped; a live writer's (kill(pid, 0) succeeds, or says it is someone else's) is left
// alone. Once per folder and process: a frames folder can hold thousands of files.
void removeStaleTemporaries(const fs::path& dir) {
  static std::mutex mutex;
  static std::set<std::string> scanned;
  static pid_t owner = 0;  // a forked child is another process: it scans again
  {
    const std::lock_guard<std::mutex> lock(mutex);
    if (owner != ::getpid()) scanned.clear(), owner = ::getpid();
    if (!scanned.insert(dir.lexically_normal().string()).second) return;
  }
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    const size_t tag = name.rfind(".tmp-");
    if (name.empty() || name[0] != '.' || tag == std::string::npos || tag == 0) continue;
    const std::string digits = name.substr(tag + 5);
    if (digits.empty() || digits.size() > 9 || digits.find_first_not_of("0123456789") != std::string::npos) continue;
    const pid_t pid = static_cast<pid_t>(std::stol(digits));
    if (pid == ::getpid() || ::kill(pid, 0) == 0 || errno == EPERM) continue;
    std::error_code ignored;
    fs::remove(it->path(), ignored);
  }
}

void syncFile(const fs::path& path) {
  const int fd = ::open(path.c_str(), O_RDONLY);
  if (fd < 0) return;
  ::fsync(fd);
  ::close(fd);
}
}  // namespace

void commitTemporaryFile(const fs::path& temporary, const fs::path& path) {
  syncFile(temporary);
  fs::rename(temporary, path);
}

void writeFileAtomically(const fs::path& path, const std::function<void(std::ostream&)>& write) {
  const fs::path tmp = temporaryPathFor(path);
  if (!path.parent_path().empty()) {
    std::error_code ec;
    fs::create_directories(path.parent_path(), ec);
    if (ec) throw InputError(path.string() + ": cannot create directory: " + ec.message());
  }
  try {
    {
      std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
      if (!out) throw InputError(path.string() + ": cannot write: " + std::strerror(errno));
      write(out);
      out.flush();
      if (!out) throw InputError(path.string() + ": write failed: " + std::strerror(errno));
    }
    syncFile(tmp);
    fs::rename(tmp, path);
    removeStaleTemporaries(path.parent_path().empty() ? fs::path(".") : path.parent_path());
  } catch (...) {
    std::error_code ignored;
    fs::remove(tmp, ignored);
    throw;
  }
}

void writeFileAtomically(const fs::path& path, std::string_view contents) {
  writeFileAtomically(path, [&](std::ostream& out) { out.write(contents.data(), static_cast<std::streamsize>(contents.size())); });
}

}  // namespace leo
