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

// shown: the path as the user gave it (the file, where the folder is a file's).
void prepare(const fs::path& dir, const std::string& flag, const fs::path& shown) {
  const fs::path where = dir.empty() ? fs::path(".") : dir;
  std::error_code ec;
  const fs::file_status status = fs::status(where, ec);
  if (fs::exists(status) && !fs::is_directory(status))
    refuse(flag, shown,
           shown == dir ? "is a file, expected a folder (or a path where one can be made)"
                        : "cannot make a folder here: " + dir.string() + " is a file");
  if (!fs::exists(status)) {
    const fs::path above = existingAncestor(where);
    if (!above.empty() && !fs::is_directory(above)) refuse(flag, shown, "cannot make a folder here: " + above.string() + " is a file");
    fs::create_directories(where, ec);
    if (ec) refuse(flag, shown, "cannot make the folder" + (shown == dir ? std::string() : " " + dir.string()) + " (" + ec.message() + ")");
  }
  // access(W_OK) answers for root as if every folder were writable; only a real file tells (a
  // read-only mount, /proc, a full quota).
  const fs::path probe = where / (".leosim-write-probe-" + std::to_string(::getpid()));
  const int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_EXCL, 0600);
  if (fd < 0) refuse(flag, shown, std::string("cannot write in the folder (") + std::strerror(errno) + ")");
  ::close(fd);
  fs::remove(probe, ec);
}

}  // namespace

void prepareOutputFolder(const fs::path& dir, const std::string& flag) { prepare(dir, flag, dir); }

void prepareOutputFile(const fs::path& file, const std::string& flag) {
  std::error_code ec;
  if (fs::is_directory(file, ec)) refuse(flag, file, "is a folder, expected a file name");
  prepare(file.parent_path(), flag, file);
}

}  // namespace leo
