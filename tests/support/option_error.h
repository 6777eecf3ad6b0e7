#pragma once
// The bad-input error a call must raise, so that a test can check its key and message in one line.
#include <gtest/gtest.h>

#include <functional>
#include <string>

#include "leo/core/error.h"

namespace leo::testing {

// Runs f and returns the OptionError it throws. A call that throws nothing fails the test and gives
// an error with empty fields, so that the caller's own checks fail too; any other exception escapes
// to the test, which fails on it.
template <typename F>
OptionError optionErrorFrom(F&& f) {
  try {
    f();
  } catch (const OptionError& e) {
    return e;
  }
  ADD_FAILURE() << "expected an OptionError";
  return OptionError("", "", "");
}

// The message of the InputError f throws, or "no error" (which no expected message equals).
inline std::string inputErrorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

}  // namespace leo::testing
