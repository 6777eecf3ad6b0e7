#pragma once
// Writes that are all-or-nothing: data goes to a temporary file beside the target, is flushed to disk,
// then renamed over the target. A process killed mid-write leaves the old file (or none), never a
// truncated one, which is what makes run folders resumable.
#include <filesystem>
#include <functional>
#include <ostream>
#include <string_view>

namespace leo {

// Calls write(stream) on a temporary file and renames it to path when write returns normally.
// Throws InputError when the directory cannot be written; removes the temporary on failure.
void writeFileAtomically(const std::filesystem::path& path, const std::function<void(std::ostream&)>& write);
void writeFileAtomically(const std::filesystem::path& path, std::string_view contents);

// For writers that fill a temporary themselves (a library that opens the file by name): flushes it
// to disk and renames it to path.
void commitTemporaryFile(const std::filesystem::path& temporary, const std::filesystem::path& path);
// The temporary name used for path (exposed so tests and cleanup can recognise leftovers).
std::filesystem::path temporaryPathFor(const std::filesystem::path& path);

}  // namespace leo
