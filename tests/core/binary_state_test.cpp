// Snapshot strings: written as a vector of char, read back without knowing their size, and refused
// when longer than the reader allows or cut short.
#include "leo/core/binary_state.h"

#include <gtest/gtest.h>

#include <sstream>

namespace leo {
namespace {

TEST(BinaryState, TextRoundTripsAndIsBoundedAndComplete) {
  std::stringstream buf;
  StateWriter w(buf);
  w.text("key {\"a\": 1}");
  w.text("");
  w.value(42);
  StateReader r(buf, "snapshot");
  EXPECT_EQ(r.text(100), "key {\"a\": 1}");
  EXPECT_EQ(r.text(100), "");
  EXPECT_EQ(r.value<int>(), 42);

  std::stringstream long_text;
  StateWriter(long_text).text(std::string(20, 'x'));
  StateReader bounded(long_text, "snapshot");
  try {
    bounded.text(10);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("snapshot: unusable resume state (not a string of at most 10 bytes)"), std::string::npos)
        << e.what();
  }

  std::stringstream cut;
  StateWriter(cut).text("abcdef");
  std::stringstream shorter(cut.str().substr(0, cut.str().size() - 2));
  StateReader truncated(shorter, "snapshot");
  EXPECT_THROW(truncated.text(100), InputError);
}

}  // namespace
}  // namespace leo
