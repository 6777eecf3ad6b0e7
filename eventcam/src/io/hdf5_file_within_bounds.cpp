#include "hdf5_file_within_bounds.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <cstdlib>
#include <limits>

namespace leo::eventcam {
namespace {

// libhdf5 allocates this struct's head as the H5FD_t it hands back to the callbacks.
struct FileWithinBounds {
  H5FD_t pub;
  int fd = -1;
  haddr_t eof = 0, eoa = 0;
  dev_t device = 0;
  ino_t inode = 0;
};

FileWithinBounds* self(const H5FD_t* file) { return reinterpret_cast<FileWithinBounds*>(const_cast<H5FD_t*>(file)); }

// Addresses as off_t: a larger one cannot be in a file.
constexpr haddr_t kMaxAddress = static_cast<haddr_t>(std::numeric_limits<off_t>::max());

H5FD_t* openFile(const char* name, unsigned flags, hid_t, haddr_t) {
  if (flags & (H5F_ACC_RDWR | H5F_ACC_TRUNC | H5F_ACC_CREAT)) return nullptr;  // reading only
  const int fd = ::open(name, O_RDONLY | O_CLOEXEC);
  if (fd < 0) return nullptr;
  struct stat st {};
  if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
    ::close(fd);
    return nullptr;
  }
  auto* f = static_cast<FileWithinBounds*>(std::calloc(1, sizeof(FileWithinBounds)));
  if (!f) {
    ::close(fd);
    return nullptr;
  }
  f->fd = fd;
  f->eof = static_cast<haddr_t>(st.st_size);
  f->eoa = 0;
  f->device = st.st_dev;
  f->inode = st.st_ino;
  return &f->pub;
}

herr_t closeFile(H5FD_t* file) {
  FileWithinBounds* f = self(file);
  const int rc = ::close(f->fd);
  std::free(f);
  return rc == 0 ? 0 : -1;
}

// Ordering for libhdf5's check that a file is not opened twice.
int compareFiles(const H5FD_t* a, const H5FD_t* b) {
  const FileWithinBounds *fa = self(a), *fb = self(b);
  if (fa->device != fb->device) return fa->device < fb->device ? -1 : 1;
  if (fa->inode != fb->inode) return fa->inode < fb->inode ? -1 : 1;
  return 0;
}

// No metadata accumulator (its failure path is the NULL copy); the raw-data sieve is harmless.
herr_t query(const H5FD_t*, unsigned long* flags) {
  *flags = H5FD_FEAT_DATA_SIEVE;
  return 0;
}

haddr_t getEoa(const H5FD_t* file, H5FD_mem_t) { return self(file)->eoa; }

// Space allocated past the end of a read-only file is a corrupt size or address.
herr_t setEoa(H5FD_t* file, H5FD_mem_t, haddr_t addr) {
  FileWithinBounds* f = self(file);
  if (addr > f->eof) return -1;
  f->eoa = addr;
  return 0;
}

haddr_t getEof(const H5FD_t* file, H5FD_mem_t) { return self(file)->eof; }

herr_t readBytes(H5FD_t* file, H5FD_mem_t, hid_t, haddr_t addr, size_t size, void* buffer) {
  FileWithinBounds* f = self(file);
  if (addr > f->eof || size > f->eof - addr) return -1;  // no zero-filling past the end
  auto* out = static_cast<unsigned char*>(buffer);
  while (size > 0) {
    const ssize_t n = ::pread(f->fd, out, size, static_cast<off_t>(addr));
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return -1;  // an error, or the file shrank under us
    out += n, addr += static_cast<haddr_t>(n), size -= static_cast<size_t>(n);
  }
  return 0;
}

herr_t writeBytes(H5FD_t*, H5FD_mem_t, hid_t, haddr_t, size_t, const void*) { return -1; }

const H5FD_class_t kFileWithinBounds = {
    "leosim_within_bounds",  // name
    kMaxAddress,             // maxaddr
    H5F_CLOSE_WEAK,          // fc_degree
    nullptr,                 // terminate
    nullptr,                 // sb_size
    nullptr,                 // sb_encode
    nullptr,                 // sb_decode
    0,                       // fapl_size
    nullptr,                 // fapl_get
    nullptr,                 // fapl_copy
    nullptr,                 // fapl_free
    0,                       // dxpl_size
    nullptr,                 // dxpl_copy
    nullptr,                 // dxpl_free
    openFile,
    closeFile,
    compareFiles,
    query,
    nullptr,  // get_type_map
    nullptr,  // alloc
    nullptr,  // free
    getEoa,
    setEoa,
    getEof,
    nullptr,  // get_handle
    readBytes,
    writeBytes,
    nullptr,  // flush
    nullptr,  // truncate
    nullptr,  // lock
    nullptr,  // unlock
    H5FD_FLMAP_DICHOTOMY,
};

}  // namespace

hid_t hdf5AccessWithinFileBounds() {
  static const hid_t driver = H5FDregister(&kFileWithinBounds);
  if (driver < 0) return -1;
  const hid_t access = H5Pcreate(H5P_FILE_ACCESS);
  if (access < 0) return -1;
  if (H5Pset_driver(access, driver, nullptr) < 0) {
    H5Pclose(access);
    return -1;
  }
  return access;
}

}  // namespace leo::eventcam
