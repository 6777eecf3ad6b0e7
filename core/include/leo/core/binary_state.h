#pragma once
// Binary snapshots of simulation state for resuming a killed run: plain little-endian dumps of
// trivially copyable values and vectors, each section tagged so a snapshot from a different build or
// sensor size is rejected instead of misread. Not an exchange format: only the binary that wrote a
// snapshot reads it back.
#include <cstdint>
#include <istream>
#include <ostream>
#include <string>
#include <type_traits>
#include <vector>

#include "leo/core/error.h"

namespace leo {

class StateWriter {
 public:
  explicit StateWriter(std::ostream& out) : out_(out) {}
  template <typename T>
  void value(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    out_.write(reinterpret_cast<const char*>(&v), sizeof(T));
  }
  template <typename T>
  void vector(const std::vector<T>& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    value<std::uint64_t>(v.size());
    value<std::uint64_t>(sizeof(T));
    out_.write(reinterpret_cast<const char*>(v.data()), static_cast<std::streamsize>(v.size() * sizeof(T)));
  }
  void tag(const char (&name)[9]) { out_.write(name, 8); }
  // Laid out as a vector of char, so a reader needs no size known in advance.
  void text(const std::string& s) { vector(std::vector<char>(s.begin(), s.end())); }

 private:
  std::ostream& out_;
};

class StateReader {
 public:
  StateReader(std::istream& in, std::string what) : in_(in), what_(std::move(what)) {}
  template <typename T>
  T value() {
    static_assert(std::is_trivially_copyable_v<T>);
    T v;
    if (!in_.read(reinterpret_cast<char*>(&v), sizeof(T))) fail("truncated");
    return v;
  }
  template <typename T>
  std::vector<T> vector(std::uint64_t expected_size) {
    const auto n = value<std::uint64_t>(), element = value<std::uint64_t>();
    if (element != sizeof(T) || n != expected_size) fail("written for another sensor size or build");
    std::vector<T> v(n);
    if (!in_.read(reinterpret_cast<char*>(v.data()), static_cast<std::streamsize>(n * sizeof(T)))) fail("truncated");
    return v;
  }
  // A string written by StateWriter::text, at most max_size bytes.
  std::string text(std::uint64_t max_size) {
    const auto n = value<std::uint64_t>(), element = value<std::uint64_t>();
    if (element != 1 || n > max_size) fail("not a string of at most " + std::to_string(max_size) + " bytes");
    std::string s(n, '\0');
    if (!in_.read(s.data(), static_cast<std::streamsize>(n))) fail("truncated");
    return s;
  }
  void tag(const char (&name)[9]) {
    char got[8];
    if (!in_.read(got, 8) || std::string(got, 8) != std::string(name, 8)) fail(std::string("expected section ") + name);
  }
  [[noreturn]] void fail(const std::string& why) const { throw InputError(what_ + ": unusable resume state (" + why + ")"); }

 private:
  std::istream& in_;
  std::string what_;
};

}  // namespace leo
