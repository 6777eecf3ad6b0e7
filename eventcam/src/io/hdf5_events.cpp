#include <hdf5.h>
#include <zlib.h>

#include <unistd.h>

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <memory>
#include <stdexcept>

#include <fmt/format.h>

#include "leo/core/atomic_file.h"
#include "leo/core/error.h"
#include "leo/core/time.h"
#include "leo/eventcam/io/event_files.h"
#include "hdf5_events_in_process.h"
#include "hdf5_file_within_bounds.h"
#include "isolated_reader.h"

namespace leo::eventcam {
namespace {

// RAII for HDF5 ids.
struct Id {
  hid_t id;
  herr_t (*close)(hid_t);
  ~Id() {
    if (id >= 0) close(id);
  }
};

void writeIntAttribute(hid_t obj, const char* name, int value) {
  Id space{H5Screate(H5S_SCALAR), H5Sclose};
  Id attr{H5Acreate2(obj, name, H5T_NATIVE_INT, space.id, H5P_DEFAULT, H5P_DEFAULT), H5Aclose};
  H5Awrite(attr.id, H5T_NATIVE_INT, &value);
}

bool readIntAttribute(hid_t obj, const char* name, int& value) {
  if (H5Aexists(obj, name) <= 0) return false;
  Id attr{H5Aopen(obj, name, H5P_DEFAULT), H5Aclose};
  return H5Aread(attr.id, H5T_NATIVE_INT, &value) >= 0;
}

}  // namespace

namespace {
// Why a write failed, where the file system can tell: HDF5 reports only that it did.
std::string spaceNote(const std::filesystem::path& path) {
  std::error_code ec;
  const auto space = std::filesystem::space(path.parent_path().empty() ? "." : path.parent_path(), ec);
  if (ec || space.available > (1u << 20)) return "";
  return fmt::format(" (no space left: {} bytes free on its file system)", space.available);
}

// A dataset of `columns` values per event (0: one per event, one-dimensional), chunked and deflated,
// holding `values` of memory_type; the open dataset, or -1 when it could not be made or written.
hid_t writeDataset(hid_t file, const char* name, hsize_t rows, hsize_t columns, hid_t file_type, hid_t memory_type, const void* values) {
  const int rank = columns == 0 ? 1 : 2;
  const hsize_t dims[2] = {rows, columns}, chunk[2] = {std::min<hsize_t>(rows, 65536), columns};
  Id space{H5Screate_simple(rank, dims, nullptr), H5Sclose};
  Id props{H5Pcreate(H5P_DATASET_CREATE), H5Pclose};
  H5Pset_obj_track_times(props.id, false);  // no creation time in the file: identical events, identical bytes
  if (rows > 0) {
    H5Pset_chunk(props.id, rank, chunk);
    H5Pset_deflate(props.id, 4);
  }
  const hid_t dset = H5Dcreate2(file, name, file_type, space.id, H5P_DEFAULT, props.id, H5P_DEFAULT);
  if (dset >= 0 && rows > 0 && H5Dwrite(dset, memory_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, values) < 0) {
    H5Dclose(dset);
    return -1;
  }
  return dset;
}

void writeHdf5File(const std::filesystem::path& path, const std::filesystem::path& tmp, const EventStream& events,
                   const EventFileInfo& info) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);  // errors come back as return codes, reported below
  Id file{H5Fcreate(tmp.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), H5Fclose};
  if (file.id < 0) throw InputError(path.string() + ": cannot create HDF5 file" + spaceNote(path));
  {
    std::vector<std::int64_t> rows(events.size() * 4);
    for (size_t i = 0; i < events.size(); ++i) {
      const Event& e = events[i];
      rows[4 * i] = nsToNearestMicroseconds(e.t_ns);
      rows[4 * i + 1] = e.x, rows[4 * i + 2] = e.y, rows[4 * i + 3] = e.polarity > 0 ? 1 : 0;
    }
    Id dset{writeDataset(file.id, "events", events.size(), 4, H5T_STD_I64LE, H5T_NATIVE_INT64, rows.data()), H5Dclose};
    if (dset.id < 0) throw InputError(path.string() + ": writing the HDF5 events dataset failed" + spaceNote(path));
    writeIntAttribute(dset.id, "sensor_width", info.width);
    writeIntAttribute(dset.id, "sensor_height", info.height);
  }
  {  // beside v2e's layout, which readers of it do not look for: what made each event
    std::vector<std::uint8_t> labels(events.size());
    for (size_t i = 0; i < events.size(); ++i) labels[i] = static_cast<std::uint8_t>(events[i].label);
    Id dset{writeDataset(file.id, "labels", events.size(), 0, H5T_STD_U8LE, H5T_NATIVE_UINT8, labels.data()), H5Dclose};
    if (dset.id < 0) throw InputError(path.string() + ": writing the HDF5 labels dataset failed" + spaceNote(path));
  }
  // Most of the file reaches the disk at close: a full disk often shows only here.
  const herr_t closed = H5Fclose(file.id);
  file.id = -1;
  if (closed < 0) throw InputError(path.string() + ": writing the HDF5 file failed" + spaceNote(path));
}
}  // namespace

void writeEventsHdf5(const std::filesystem::path& path, const EventStream& events, const EventFileInfo& info) {
  const std::filesystem::path tmp = temporaryPathFor(path);
  try {
    writeHdf5File(path, tmp, events, info);
  } catch (...) {
    std::error_code ignored;
    std::filesystem::remove(tmp, ignored);  // nothing half-written is left behind
    throw;
  }
  std::filesystem::rename(tmp, path);
}

namespace {
// libhdf5 1.10.8 (Debian 12) trusts a chunk's deflate stream to fill the chunk: a crafted file whose
// stream inflates to less makes H5Dread copy past its own buffer (found by tests/fuzz; a segfault
// in a normal build). So every chunk is inflated here first and must come out at its full size, and
// a pipeline of other filters (none written by leosim or v2e) is refused.
// Rows with no storage behind them read as the fill value, so a header may promise a billion rows
// in a file of a few kilobytes, and the buffer for them would be filled before any error: every row
// must be stored (in the file, for a contiguous layout; in a chunk, for a chunked one).
const char* typeClassName(H5T_class_t type_class) {
  switch (type_class) {
    case H5T_INTEGER: return "integer";
    case H5T_FLOAT: return "float";
    case H5T_TIME: return "time";
    case H5T_STRING: return "string";
    case H5T_BITFIELD: return "bitfield";
    case H5T_OPAQUE: return "opaque";
    case H5T_COMPOUND: return "compound";
    case H5T_REFERENCE: return "reference";
    case H5T_ENUM: return "enum";
    case H5T_VLEN: return "variable-length";
    case H5T_ARRAY: return "array";
    default: return "unknown-class";
  }
}

// `columns` 4 for 'events' (N x 4), 0 for a one-dimensional dataset ('labels', N).
void checkStorage(const std::filesystem::path& path, const char* name, hid_t dset, hid_t space, hid_t file_type, hsize_t rows,
                  hsize_t columns) {
  const std::string what = fmt::format("{}: dataset '{}'", path.string(), name);
  const int rank = columns == 0 ? 1 : 2;
  const hsize_t row_elements = columns == 0 ? 1 : columns;
  // First, as every bound below is in bytes: an element of no bytes (a crafted type message) would
  // make millions of rows need none and pass them all (found by tests/fuzz).
  const H5T_class_t type_class = H5Tget_class(file_type);
  const size_t element = H5Tget_size(file_type);
  if ((type_class != H5T_INTEGER && type_class != H5T_FLOAT) || element == 0 || element > 8)
    throw InputError(
        fmt::format("{} has {}-byte {} elements (expected integers or floats of 1 to 8 bytes)", what, element, typeClassName(type_class)));
  Id dcpl{H5Dget_create_plist(dset), H5Pclose};
  const H5D_layout_t layout = dcpl.id < 0 ? H5D_LAYOUT_ERROR : H5Pget_layout(dcpl.id);
  const hsize_t stored = H5Dget_storage_size(dset), needed = rows * row_elements * element;
  if (layout == H5D_CONTIGUOUS) {
    if (stored < needed || stored > std::filesystem::file_size(path))
      throw InputError(fmt::format("{} stores {} of the {} bytes its {} rows need (truncated or corrupt)", what, stored, needed, rows));
    return;
  }
  if (layout == H5D_COMPACT) {  // the rows are inside the header, which must hold them all
    if (stored != needed)
      throw InputError(fmt::format("{} holds {} of the {} bytes its {} rows need (corrupt)", what, stored, needed, rows));
    return;
  }
  if (layout != H5D_CHUNKED) throw InputError(what + " has an unknown storage layout (corrupt)");
  hsize_t chunk[2] = {0, 1};
  if (H5Pget_chunk(dcpl.id, rank, chunk) != rank || chunk[0] == 0 || chunk[0] > kMaxEventsInMemory ||
      (rank == 2 && (chunk[1] == 0 || chunk[1] > columns)))
    throw InputError(what + " has a corrupt chunk layout");
  if (rank == 1) chunk[1] = 1;
  bool deflate = false;
  for (int i = 0, n = H5Pget_nfilters(dcpl.id); i < n; ++i) {
    unsigned flags = 0, config = 0;
    size_t count = 0;
    const H5Z_filter_t id = H5Pget_filter2(dcpl.id, static_cast<unsigned>(i), &flags, &count, nullptr, 0, nullptr, &config);
    if (id == H5Z_FILTER_DEFLATE && !deflate)
      deflate = true;
    else
      throw InputError(fmt::format("{} uses HDF5 filter {} (expected none or gzip, as v2e and leosim write)", what, id));
  }
  const size_t chunk_bytes = static_cast<size_t>(chunk[0] * chunk[1]) * element;
  // HDF5 allows chunks up to 4 GiB; v2e's (h5py's choice) and leosim's are a few MiB at most, and a
  // crafted header's would be allocated here before a byte of it was read.
  if (chunk_bytes > (64u << 20))
    throw InputError(fmt::format("{} has chunks of {} bytes, more than the 64 MiB leosim reads", what, chunk_bytes));
  const auto file_bytes = std::filesystem::file_size(path);
  // zlib's deflate compresses at most 1032:1 (zlib's FAQ): a chunk larger than that many times the
  // whole file cannot be stored in it, and its buffer is not allocated.
  if (chunk_bytes / (deflate ? 1032 : 1) > file_bytes)
    throw InputError(fmt::format("{} has chunks of {} bytes, more than its {}-byte file can hold{} (corrupt)", what, chunk_bytes,
                                 file_bytes, deflate ? " compressed" : ""));
  hsize_t chunks = 0;
  if (H5Dget_num_chunks(dset, space, &chunks) < 0) throw InputError(what + " has a corrupt chunk index");
  std::vector<unsigned char> raw;
  // Inflated into, never read before: not zeroed (64 MiB of zeros cost more than the file's reading).
  std::unique_ptr<unsigned char[]> plain;
  std::vector<hsize_t> first_rows;  // of the chunks, to count the rows they cover
  for (hsize_t c = 0; c < chunks; ++c) {
    hsize_t offset[2] = {0, 0};
    unsigned mask = 0;
    haddr_t addr = 0;
    hsize_t size = 0;
    if (H5Dget_chunk_info(dset, space, c, offset, &mask, &addr, &size) < 0 || offset[0] >= rows || (rank == 2 && offset[1] != 0) ||
        addr + size > file_bytes || size > file_bytes)
      throw InputError(fmt::format("{} chunk {} lies outside the file", what, c));
    first_rows.push_back(offset[0]);
    if (!deflate || mask != 0) {
      if (size != chunk_bytes) throw InputError(fmt::format("{} chunk {} holds {} bytes, expected {}", what, c, size, chunk_bytes));
      continue;
    }
    heartbeat();
    raw.resize(static_cast<size_t>(size));
    if (H5Dread_chunk(dset, H5P_DEFAULT, offset, &mask, raw.data()) < 0)
      throw InputError(fmt::format("{} chunk {} cannot be read (truncated or corrupt)", what, c));
    if (!plain) plain.reset(new unsigned char[chunk_bytes]);
    uLongf out = static_cast<uLongf>(chunk_bytes);
    if (uncompress(plain.get(), &out, raw.data(), static_cast<uLong>(raw.size())) != Z_OK || out != chunk_bytes)
      throw InputError(fmt::format("{} chunk {} does not inflate to its {} bytes (corrupt)", what, c, chunk_bytes));
  }
  std::sort(first_rows.begin(), first_rows.end());
  const auto distinct = static_cast<hsize_t>(std::unique(first_rows.begin(), first_rows.end()) - first_rows.begin());
  if (distinct * chunk[0] < rows)
    throw InputError(fmt::format("{} has {} rows but chunks for {} of them (truncated or corrupt)", what, rows, distinct * chunk[0]));
}

// The rows in slabs of this many (32 MiB), each checked, converted and handed to the parent.
constexpr hsize_t kSlabRows = hsize_t{1} << 20;

}  // namespace

EventFileInfo readEventsHdf5InThisProcess(const std::filesystem::path& path, EventFileInfo info) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  if (H5Fis_hdf5(path.c_str()) <= 0) throw InputError(path.string() + ": not an HDF5 file");
  Id access{hdf5AccessWithinFileBounds(), H5Pclose};
  if (access.id < 0) throw std::runtime_error("libhdf5: cannot set up the file driver");
  Id file{H5Fopen(path.c_str(), H5F_ACC_RDONLY, access.id), H5Fclose};
  if (file.id < 0) throw InputError(path.string() + ": cannot open HDF5 file (truncated or corrupt)");
  if (H5Lexists(file.id, "events", H5P_DEFAULT) <= 0) throw InputError(path.string() + ": no dataset 'events' (expected v2e's layout)");
  Id dset{H5Dopen2(file.id, "events", H5P_DEFAULT), H5Dclose};
  Id space{H5Dget_space(dset.id), H5Sclose};
  hsize_t dims[2] = {0, 0};
  if (dset.id < 0 || H5Sget_simple_extent_ndims(space.id) != 2 || H5Sget_simple_extent_dims(space.id, dims, nullptr) < 0 || dims[1] != 4)
    throw InputError(path.string() + ": dataset 'events' must be N x 4 (t_us, x, y, p)");
  // Checked before allocating: a header may promise any number of rows.
  if (dims[0] > kMaxEventsInMemory)
    throw InputError(fmt::format("{}: dataset 'events' has {} rows, more than the {} leosim reads into memory", path.string(), dims[0],
                                 kMaxEventsInMemory));
  {
    Id file_type{H5Dget_type(dset.id), H5Tclose};
    checkStorage(path, "events", dset.id, space.id, file_type.id, dims[0], 4);
  }
  // leosim's own files carry each event's label; v2e's and older files do not, and read as signal.
  Id label_set{-1, H5Dclose}, label_space{-1, H5Sclose};
  const htri_t has_labels = H5Lexists(file.id, "labels", H5P_DEFAULT);
  if (has_labels < 0) throw InputError(path.string() + ": cannot look up dataset 'labels' (corrupt)");
  if (has_labels > 0) {
    label_set.id = H5Dopen2(file.id, "labels", H5P_DEFAULT);
    label_space.id = label_set.id < 0 ? -1 : H5Dget_space(label_set.id);
    hsize_t label_rows = 0;
    if (label_space.id < 0 || H5Sget_simple_extent_ndims(label_space.id) != 1 ||
        H5Sget_simple_extent_dims(label_space.id, &label_rows, nullptr) < 0 || label_rows != dims[0])
      throw InputError(fmt::format("{}: dataset 'labels' must be one value per event ({})", path.string(), dims[0]));
    Id file_type{H5Dget_type(label_set.id), H5Tclose};
    checkStorage(path, "labels", label_set.id, label_space.id, file_type.id, label_rows, 0);
  }
  readIntAttribute(dset.id, "sensor_width", info.width);
  readIntAttribute(dset.id, "sensor_height", info.height);
  std::vector<std::int64_t> rows;
  std::vector<std::uint8_t> labels;
  EventStream events;
  for (hsize_t first = 0; first < dims[0]; first += kSlabRows) {
    const hsize_t start[2] = {first, 0}, count[2] = {std::min(kSlabRows, dims[0] - first), 4};
    rows.resize(count[0] * 4);
    Id memory{H5Screate_simple(2, count, nullptr), H5Sclose};
    if (H5Sselect_hyperslab(space.id, H5S_SELECT_SET, start, nullptr, count, nullptr) < 0 ||
        H5Dread(dset.id, H5T_NATIVE_INT64, memory.id, space.id, H5P_DEFAULT, rows.data()) < 0)
      throw InputError(path.string() + ": reading dataset 'events' failed (truncated or corrupt)");
    labels.assign(count[0], static_cast<std::uint8_t>(EventLabel::kSignal));
    if (label_set.id >= 0) {
      Id label_memory{H5Screate_simple(1, count, nullptr), H5Sclose};
      if (H5Sselect_hyperslab(label_space.id, H5S_SELECT_SET, start, nullptr, count, nullptr) < 0 ||
          H5Dread(label_set.id, H5T_NATIVE_UINT8, label_memory.id, label_space.id, H5P_DEFAULT, labels.data()) < 0)
        throw InputError(path.string() + ": reading dataset 'labels' failed (truncated or corrupt)");
    }
    events.resize(count[0]);
    for (size_t i = 0; i < events.size(); ++i) {
      const std::int64_t t = rows[4 * i], x = rows[4 * i + 1], y = rows[4 * i + 2], p = rows[4 * i + 3];
      if (x < 0 || x > 65535 || y < 0 || y > 65535 || (p != 0 && p != 1) || t < 0 || t > kMaxEventMicroseconds)
        throw InputError(path.string() + ": row " + std::to_string(first + i) + " of 'events' is out of range");
      if (labels[i] > static_cast<std::uint8_t>(EventLabel::kHot))
        throw InputError(
            fmt::format("{}: row {} of 'labels' is {} (expected 0 signal, 1 leak, 2 shot or 3 hot)", path.string(), first + i, labels[i]));
      events[i] = {microsecondsToNs(t), static_cast<std::uint16_t>(x), static_cast<std::uint16_t>(y), static_cast<std::int8_t>(p ? 1 : -1),
                   static_cast<EventLabel>(labels[i])};
    }
    sendToParent(events.data(), events.size() * sizeof(Event));
  }
  return info;
}

namespace {

// The child's address space beyond what it inherits: a slab (48 MiB), a chunk raw and inflated
// (at most 128 MiB), libhdf5's caches and metadata, several times over, and 4x the file; never more
// than half the machine. Small, so that a libhdf5 loop allocating without end stops at it within
// seconds, long before the no-progress stop.
std::size_t childMemoryBytes(const std::filesystem::path& path) {
  std::error_code ec;
  const auto file_bytes = static_cast<std::size_t>(std::filesystem::file_size(path, ec));
  const auto physical = static_cast<std::size_t>(sysconf(_SC_PHYS_PAGES)) * static_cast<std::size_t>(sysconf(_SC_PAGE_SIZE));
  return std::min(std::max(physical / 2, std::size_t{1} << 30), (std::size_t{512} << 20) + (ec ? 0 : 4 * file_bytes));
}

}  // namespace

EventStream readEventsHdf5(const std::filesystem::path& path, EventFileInfo* info) {
  IsolationLimits limits;
  limits.memory_bytes = childMemoryBytes(path);
  const EventFileInfo given = info ? *info : EventFileInfo{0, 0};
  return readEventsIsolated([&] { return readEventsHdf5InThisProcess(path, given); }, limits, path.string(), info);
}

}  // namespace leo::eventcam
