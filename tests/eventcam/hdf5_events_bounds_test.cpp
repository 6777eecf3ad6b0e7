// The HDF5 reader against files that promise more than they hold: each must be an InputError
// naming the file, before any buffer for the promised rows is filled.
#include <fmt/format.h>
#include <hdf5.h>

#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "leo/core/error.h"
#include "leo/eventcam/io/event_files.h"
#include "io/hdf5_file_within_bounds.h"
#include "temp_dir.h"

namespace leo::eventcam {
namespace {
namespace fs = std::filesystem;
using leo::testing::TempDir;

std::string readError(const fs::path& path) {
  try {
    readEvents(path);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

// An N x 4 int64 'events' dataset of `rows` rows, of which only the first `written` are written.
// chunk_rows 0: contiguous.
void writeEventsDataset(const fs::path& path, hsize_t rows, hsize_t written, hsize_t chunk_rows, bool deflate = false) {
  const hid_t file = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  const hsize_t dims[2] = {rows, 4};
  const hid_t space = H5Screate_simple(2, dims, nullptr);
  const hid_t dcpl = H5Pcreate(H5P_DATASET_CREATE);
  if (chunk_rows > 0) {
    const hsize_t chunk[2] = {chunk_rows, 4};
    H5Pset_chunk(dcpl, 2, chunk);
    if (deflate) H5Pset_deflate(dcpl, 6);
  } else {
    H5Pset_alloc_time(dcpl, H5D_ALLOC_TIME_LATE);
  }
  const hid_t dset = H5Dcreate2(file, "events", H5T_STD_I64LE, space, H5P_DEFAULT, dcpl, H5P_DEFAULT);
  if (written > 0) {
    std::vector<std::int64_t> values(written * 4);
    for (hsize_t i = 0; i < written; ++i)
      values[4 * i] = static_cast<std::int64_t>(i), values[4 * i + 1] = 1, values[4 * i + 2] = 2, values[4 * i + 3] = 1;
    const hsize_t start[2] = {0, 0}, count[2] = {written, 4};
    const hid_t memory = H5Screate_simple(2, count, nullptr);
    H5Sselect_hyperslab(space, H5S_SELECT_SET, start, nullptr, count, nullptr);
    H5Dwrite(dset, H5T_NATIVE_INT64, memory, space, H5P_DEFAULT, values.data());
    H5Sclose(memory);
  }
  H5Dclose(dset);
  H5Pclose(dcpl);
  H5Sclose(space);
  H5Fclose(file);
}

TEST(Hdf5EventsBounds, ChunkedRowsWithoutChunksAreRefused) {
  TempDir dir;
  const fs::path path = dir.path() / "e.h5";
  writeEventsDataset(path, 1'000'000'000, 100, 100);  // a billion rows promised, one chunk stored
  EXPECT_EQ(readError(path), path.string() + ": dataset 'events' has 1000000000 rows but chunks for 100 of them (truncated or corrupt)");
}

TEST(Hdf5EventsBounds, ChunksLargerThanTheFileCouldHoldAreRefused) {
  TempDir dir;
  // 2^20-row chunks (32 MiB), none stored: a file of a few kB cannot hold one, even deflated.
  for (const bool deflate : {false, true}) {
    const fs::path path = dir.path() / (deflate ? "deflated.h5" : "plain.h5");
    writeEventsDataset(path, hsize_t{1} << 20, 0, hsize_t{1} << 20, deflate);
    const auto bytes = fs::file_size(path);
    EXPECT_EQ(readError(path),
              fmt::format("{}: dataset 'events' has chunks of 33554432 bytes, more than its {}-byte file can hold{} (corrupt)",
                          path.string(), bytes, deflate ? " compressed" : ""));
  }
  // The same chunk stored and deflated (a few MB for 32 MiB of rows) is admitted and reads.
  const fs::path stored = dir.path() / "stored.h5";
  writeEventsDataset(stored, hsize_t{1} << 20, hsize_t{1} << 20, hsize_t{1} << 20, true);
  EXPECT_LT(fs::file_size(stored), 8u << 20);
  EXPECT_EQ(readEvents(stored).size(), std::size_t{1} << 20);
}

TEST(Hdf5EventsBounds, ContiguousRowsWithoutStorageAreRefused) {
  TempDir dir;
  const fs::path path = dir.path() / "e.h5";
  writeEventsDataset(path, 1'000'000'000, 0, 0);
  EXPECT_EQ(readError(path),
            path.string() + ": dataset 'events' stores 0 of the 32000000000 bytes its 1000000000 rows need (truncated or corrupt)");
}

TEST(Hdf5EventsBounds, FullyStoredDatasetsOfEitherLayoutRead) {
  TempDir dir;
  for (const hsize_t chunk_rows : {hsize_t{0}, hsize_t{64}}) {
    const fs::path path = dir.path() / ("e" + std::to_string(chunk_rows) + ".h5");
    writeEventsDataset(path, 1000, 1000, chunk_rows);
    const EventStream events = readEvents(path);
    ASSERT_EQ(events.size(), 1000u);
    EXPECT_EQ(events[999].t_ns, 999'000);
    EXPECT_EQ(events[999].label, EventLabel::kSignal);  // no 'labels' dataset, as in v2e's files
  }
}

// A 'labels' dataset (leosim's, beside v2e's layout) of `rows` uint8 values, `written` of them
// stored, each `value`; chunk_rows 0: contiguous.
void addLabelsDataset(const fs::path& path, hsize_t rows, hsize_t written, hsize_t chunk_rows, std::uint8_t value) {
  const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  const hsize_t dims[1] = {rows};
  const hid_t space = H5Screate_simple(1, dims, nullptr);
  const hid_t dcpl = H5Pcreate(H5P_DATASET_CREATE);
  if (chunk_rows > 0)
    H5Pset_chunk(dcpl, 1, &chunk_rows);
  else
    H5Pset_alloc_time(dcpl, H5D_ALLOC_TIME_LATE);
  const hid_t dset = H5Dcreate2(file, "labels", H5T_STD_U8LE, space, H5P_DEFAULT, dcpl, H5P_DEFAULT);
  if (written > 0) {
    const std::vector<std::uint8_t> values(written, value);
    const hsize_t start[1] = {0}, count[1] = {written};
    const hid_t memory = H5Screate_simple(1, count, nullptr);
    H5Sselect_hyperslab(space, H5S_SELECT_SET, start, nullptr, count, nullptr);
    H5Dwrite(dset, H5T_NATIVE_UINT8, memory, space, H5P_DEFAULT, values.data());
    H5Sclose(memory);
  }
  H5Dclose(dset), H5Pclose(dcpl), H5Sclose(space), H5Fclose(file);
}

TEST(Hdf5EventsBounds, LabelsAreOnePerEventStoredAndKnown) {
  TempDir dir;
  const auto labelled = [&](const std::string& name, hsize_t rows, hsize_t written, hsize_t chunk_rows, std::uint8_t value) {
    const fs::path path = dir.path() / name;
    writeEventsDataset(path, 100, 100, 0);
    addLabelsDataset(path, rows, written, chunk_rows, value);
    return path;
  };
  const fs::path shot = labelled("shot.h5", 100, 100, 0, 2);
  const EventStream events = readEvents(shot);
  ASSERT_EQ(events.size(), 100u);
  EXPECT_EQ(events[99].label, EventLabel::kShot);
  const fs::path short_labels = labelled("short.h5", 99, 99, 0, 0);
  EXPECT_EQ(readError(short_labels), short_labels.string() + ": dataset 'labels' must be one value per event (100)");
  const fs::path unknown = labelled("unknown.h5", 100, 100, 10, 7);
  EXPECT_EQ(readError(unknown), unknown.string() + ": row 0 of 'labels' is 7 (expected 0 signal, 1 leak, 2 shot or 3 hot)");
  // The same bounds as the events: rows promised without storage are refused before they are read.
  const fs::path unstored = labelled("unstored.h5", 100, 0, 0, 0);
  EXPECT_EQ(readError(unstored),
            unstored.string() + ": dataset 'labels' stores 0 of the 100 bytes its 100 rows need (truncated or corrupt)");
  const fs::path few_chunks = labelled("chunks.h5", 100, 10, 10, 1);
  EXPECT_EQ(readError(few_chunks),
            few_chunks.string() + ": dataset 'labels' has 100 rows but chunks for 10 of them (truncated or corrupt)");
}

// A type message may give the elements no bytes: then any number of rows "needs" the 0 bytes
// stored, and every bound in bytes passes. The type is checked first (a fuzz finding: 7.5 million
// rows from 7.7 kB, read and range-checked one by one).
TEST(Hdf5EventsBounds, ElementsOfNoBytesAreRefused) {
  TempDir dir;
  const fs::path path = dir.path() / "e.h5";
  {
    const hid_t file = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
    const hsize_t dims[2] = {3, 4};
    const hid_t space = H5Screate_simple(2, dims, nullptr);
    const hid_t dset = H5Dcreate2(file, "events", H5T_IEEE_F32LE, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    const std::vector<float> zeros(12, 0.0f);
    H5Dwrite(dset, H5T_NATIVE_FLOAT, H5S_ALL, H5S_ALL, H5P_DEFAULT, zeros.data());
    H5Dclose(dset), H5Sclose(space), H5Fclose(file);
  }
  std::string bytes = leo::testing::readFile(path);
  // The version-1 float type message: class and version, IEEE little-endian bit field, size 4.
  const std::string float32("\x11\x20\x1f\x00\x04\x00\x00\x00", 8);
  const auto at = bytes.find(float32);
  ASSERT_NE(at, std::string::npos);
  ASSERT_EQ(bytes.find(float32, at + 1), std::string::npos);
  bytes[at + 4] = 0;
  dir.write("e.h5", bytes);
  EXPECT_EQ(readError(path), path.string() + ": dataset 'events' has 0-byte float elements (expected integers or floats of 1 to 8 bytes)");
}

// The driver itself: libhdf5's default one extends the address space past the end of the file and
// reads zeros there; this one refuses both, and reads what is inside.
TEST(Hdf5EventsBounds, TheDriverKeepsAddressesAndReadsInsideTheFile) {
  TempDir dir;
  const fs::path path = dir.path() / "e.h5";
  writeEventsDataset(path, 10, 10, 0);
  const auto size = static_cast<haddr_t>(fs::file_size(path));
  std::vector<unsigned char> bytes(8);
  const hid_t access = hdf5AccessWithinFileBounds();
  ASSERT_GE(access, 0);
  for (const bool bounded : {false, true}) {
    H5FD_t* file = H5FDopen(path.c_str(), H5F_ACC_RDONLY, bounded ? access : H5P_DEFAULT, HADDR_UNDEF);
    ASSERT_NE(file, nullptr);
    ASSERT_GE(H5FDset_eoa(file, H5FD_MEM_SUPER, size), 0);
    EXPECT_EQ(H5FDset_eoa(file, H5FD_MEM_SUPER, size + (haddr_t{16} << 30)) < 0, bounded);
    EXPECT_EQ(H5FDread(file, H5FD_MEM_SUPER, H5P_DEFAULT, size - 4, 8, bytes.data()) < 0, bounded);
    EXPECT_EQ(H5FDread(file, H5FD_MEM_SUPER, H5P_DEFAULT, 0, 8, bytes.data()), 0);
    EXPECT_EQ(std::string(bytes.begin(), bytes.end()), "\x89HDF\r\n\x1a\n");
    H5FDclose(file);
  }
  H5Pclose(access);
}

}  // namespace
}  // namespace leo::eventcam
