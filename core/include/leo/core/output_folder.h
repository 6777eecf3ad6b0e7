#pragma once
// Where a command will write, proved writable before it does any work: a run that renders for an
// hour and then cannot create its folder has wasted the hour. Failures are bad input (InputError),
// one line naming the flag, the path and why.
#include <filesystem>
#include <string>

namespace leo {

// Creates dir and its parents where missing and writes and removes a probe file in it. Throws when
// dir is a file, lies under a file, cannot be created or cannot be written.
void prepareOutputFolder(const std::filesystem::path& dir, const std::string& flag = "--out");

// For a command that writes one file: the path is not a folder, and its folder is prepared as above.
void prepareOutputFile(const std::filesystem::path& file, const std::string& flag = "--out");

}  // namespace leo
