#include <hdf5.h>

#include <filesystem>
#include <memory>

#include <fmt/format.h>

#include "leo/core/atomic_file.h"
#include "leo/core/error.h"
#include "leo/eventcam/io/event_files.h"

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

void writeHdf5File(const std::filesystem::path& path, const std::filesystem::path& tmp, const EventStream& events, const EventFileInfo& info) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);  // errors come back as return codes, reported below
  Id file{H5Fcreate(tmp.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), H5Fclose};
  if (file.id < 0) throw InputError(path.string() + ": cannot create HDF5 file" + spaceNote(path));
  {
    const hsize_t dims[2] = {events.size(), 4};
    Id space{H5Screate_simple(2, dims, nullptr), H5Sclose};
    Id props{H5Pcreate(H5P_DATASET_CREATE), H5Pclose};
    H5Pset_obj_track_times(props.id, false);  // no creation time in the file: identical events, identical bytes
    if (!events.empty()) {
      const hsize_t chunk[2] = {std::min<hsize_t>(events.size(), 65536), 4};
      H5Pset_chunk(props.id, 2, chunk);
      H5Pset_deflate(props.id, 4);
    }
    Id dset{H5Dcreate2(file.id, "events", H5T_STD_I64LE, space.id, H5P_DEFAULT, props.id, H5P_DEFAULT), H5Dclose};
    std::vector<std::int64_t> rows(events.size() * 4);
    for (size_t i = 0; i < events.size(); ++i) {
      const Event& e = events[i];
      rows[4 * i] = (e.t_ns >= 0 ? e.t_ns + 500 : e.t_ns - 500) / 1000;
      rows[4 * i + 1] = e.x, rows[4 * i + 2] = e.y, rows[4 * i + 3] = e.polarity > 0 ? 1 : 0;
    }
    if (dset.id < 0 || (!rows.empty() && H5Dwrite(dset.id, H5T_NATIVE_INT64, H5S_ALL, H5S_ALL, H5P_DEFAULT, rows.data()) < 0))
      throw InputError(path.string() + ": writing the HDF5 events dataset failed" + spaceNote(path));
    writeIntAttribute(dset.id, "sensor_width", info.width);
    writeIntAttribute(dset.id, "sensor_height", info.height);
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

EventStream readEventsHdf5(const std::filesystem::path& path, EventFileInfo* info) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  if (H5Fis_hdf5(path.c_str()) <= 0) throw InputError(path.string() + ": not an HDF5 file");
  Id file{H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose};
  if (file.id < 0) throw InputError(path.string() + ": cannot open HDF5 file (truncated or corrupt)");
  if (H5Lexists(file.id, "events", H5P_DEFAULT) <= 0) throw InputError(path.string() + ": no dataset 'events' (expected v2e's layout)");
  Id dset{H5Dopen2(file.id, "events", H5P_DEFAULT), H5Dclose};
  Id space{H5Dget_space(dset.id), H5Sclose};
  hsize_t dims[2] = {0, 0};
  if (dset.id < 0 || H5Sget_simple_extent_ndims(space.id) != 2 || H5Sget_simple_extent_dims(space.id, dims, nullptr) < 0 || dims[1] != 4)
    throw InputError(path.string() + ": dataset 'events' must be N x 4 (t_us, x, y, p)");
  // Checked before allocating: a header may promise any number of rows.
  if (dims[0] > kMaxEventsInMemory)
    throw InputError(fmt::format("{}: dataset 'events' has {} rows, more than the {} leosim reads into memory", path.string(), dims[0], kMaxEventsInMemory));
  std::vector<std::int64_t> rows(dims[0] * 4);
  if (!rows.empty() && H5Dread(dset.id, H5T_NATIVE_INT64, H5S_ALL, H5S_ALL, H5P_DEFAULT, rows.data()) < 0)
    throw InputError(path.string() + ": reading dataset 'events' failed (truncated or corrupt)");
  if (info) {
    readIntAttribute(dset.id, "sensor_width", info->width);
    readIntAttribute(dset.id, "sensor_height", info->height);
  }
  EventStream events(dims[0]);
  for (size_t i = 0; i < events.size(); ++i) {
    const std::int64_t x = rows[4 * i + 1], y = rows[4 * i + 2], p = rows[4 * i + 3];
    if (x < 0 || x > 65535 || y < 0 || y > 65535 || (p != 0 && p != 1) || rows[4 * i] < 0 || rows[4 * i] > kMaxEventSeconds * 1'000'000)
      throw InputError(path.string() + ": row " + std::to_string(i) + " of 'events' is out of range");
    events[i] = {rows[4 * i] * 1000, static_cast<std::uint16_t>(x), static_cast<std::uint16_t>(y), static_cast<std::int8_t>(p ? 1 : -1), EventLabel::kSignal};
  }
  return events;
}

}  // namespace leo::eventcam
