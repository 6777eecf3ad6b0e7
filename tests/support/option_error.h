#pragma once
// The bad-option error a call must raise, so that a test can check its key and message in one line.
#include <gtest/gtest.h>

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

}  // namespace leo::testing
