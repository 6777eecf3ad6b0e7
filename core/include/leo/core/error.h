#pragma once
// Two kinds of failure (docs/bad-input.md): bad user input is an InputError, printed as one line by the CLI
// with exit code 2; a broken internal invariant is an assertion or any other exception (exit 1).
#include <stdexcept>
#include <string>

namespace leo {

class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A plain option struct's check() throws this; it names the field (dotted, relative to the struct)
// so that the config layer can point at the file:line where that field was written.
class OptionError : public InputError {
 public:
  OptionError(std::string field, std::string expected, std::string got)
      : InputError("key '" + field + "': expected " + expected + ", got " + got),
        field_(std::move(field)),
        expected_(std::move(expected)),
        got_(std::move(got)) {}
  const std::string& field() const { return field_; }
  const std::string& expected() const { return expected_; }
  const std::string& got() const { return got_; }

 private:
  std::string field_, expected_, got_;
};

}  // namespace leo
