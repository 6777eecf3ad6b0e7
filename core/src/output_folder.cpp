#include "leo/core/output_folder.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "leo/core/error.h"

namespace leo {
namespace fs = std::filesystem;

namespace {

[[noreturn]] void refuse(const std::string& flag, const fs::path& path, const std::string& why) {
  throw InputError(flag + " " + path.string() + ": " + why);
}

// The nearest part of path that exists, to say why a folder cannot be made under it.
fs::path existingAncestor(const fs::path& path) {
  std::error_code ec;
  fs::path p = path;
  while (!p.empty() && !fs::exists(p, ec)) p = p.parent_path();
  return p;
}

}  // namespace

void prepareOutputFolder(const fs::path& dir, const std::string& flag) {
  const fs::path where = dir.empty() ? fs::path(".") : dir;
  std::error_code ec;
  const fs::file_status status = fs::status(where, ec);
  if (fs::exists(status) && !fs::is_directory(status)) refuse(flag, dir, "is a file, expected a folder (or a path where one can be made)");
  if (!fs::exists(status)) {
    const fs::path above = existingAncestor(where);
    if (!above.empty() && !fs::is_directory(above)) refuse(flag, dir, "cannot make a folder here: " + above.string() + " is a file");
    fs::create_directories(where, ec);
    if (ec) refuse(flag, dir, "cannot make the folder (" + ec.message() + ")");
  }
  // access(W_OK) answers for root as if every folder were writable; only a real file tells (a
  // read-only mount, /proc, a full quota).
  const fs::path probe = where / (".leosim-write-probe-" + std::to_string(::getpid()));
  const int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_EXCL, 0600);
  if (fd < 0) refuse(flag, dir, std::string("cannot write in the folder (") + std::strerror(errno) + ")");
  ::close(fd);
  fs::remove(probe, ec);
}

void prepareOutputFile(const fs::path& file, const std::string& flag) {
  std::error_code ec;
  if (fs::is_directory(file, ec)) refuse(flag, file, "is a folder, expected a file name");
  prepareOutputFolder(file.parent_path(), flag);
}

}  // namespace leo
