// NumPy .npy (format version 1.0) with one structured record per event. Written by hand: Debian has
// no C++ npy library (cnpy is not packaged), and the format is a short text header plus raw records.
#include <cstring>
#include <fstream>
#include <regex>

#include "leo/core/atomic_file.h"
#include "leo/core/error.h"
#include "leo/core/time.h"
#include "leo/eventcam/io/event_files.h"

namespace leo::eventcam {
namespace {

const char kMagic[] = "\x93NUMPY";
const char kDescr[] = "[('t_ns', '<i8'), ('x', '<u2'), ('y', '<u2'), ('p', 'i1'), ('label', 'u1')]";
constexpr size_t kRecord = 8 + 2 + 2 + 1 + 1;

}  // namespace

void writeEventsNpy(const std::filesystem::path& path, const EventStream& events) {
  std::string header =
      std::string("{'descr': ") + kDescr + ", 'fortran_order': False, 'shape': (" + std::to_string(events.size()) + ",), }";
  // Pad with spaces so the data starts on a 64-byte boundary; the header ends in '\n'.
  const size_t prefix = 6 + 2 + 2;
  header.append(64 - (prefix + header.size() + 1) % 64, ' ');
  header += '\n';
  writeFileAtomically(path, [&](std::ostream& out) {
    out.write(kMagic, 6);
    out.put('\x01');
    out.put('\x00');
    const auto len = static_cast<std::uint16_t>(header.size());
    out.put(static_cast<char>(len & 0xFF));
    out.put(static_cast<char>(len >> 8));
    out << header;
    std::vector<char> buffer(kRecord * 65536);
    for (size_t start = 0; start < events.size(); start += 65536) {
      const size_t n = std::min<size_t>(65536, events.size() - start);
      for (size_t i = 0; i < n; ++i) {
        const Event& e = events[start + i];
        char* r = &buffer[i * kRecord];
        std::memcpy(r, &e.t_ns, 8);  // x86-64 and aarch64 are little-endian, as the descr says
        std::memcpy(r + 8, &e.x, 2);
        std::memcpy(r + 10, &e.y, 2);
        std::memcpy(r + 12, &e.polarity, 1);
        r[13] = static_cast<char>(e.label);
      }
      out.write(buffer.data(), static_cast<std::streamsize>(n * kRecord));
    }
  });
}

EventStream readEventsNpy(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path.string() + ": cannot open event file");
  char magic[8] = {};
  in.read(magic, 8);
  if (!in || std::memcmp(magic, kMagic, 6) != 0 || magic[6] != 1) throw InputError(path.string() + ": not a NumPy .npy file (version 1.0)");
  unsigned char len_bytes[2];
  in.read(reinterpret_cast<char*>(len_bytes), 2);
  const size_t len = static_cast<size_t>(len_bytes[0]) | (static_cast<size_t>(len_bytes[1]) << 8);
  std::string header(len, '\0');
  in.read(header.data(), static_cast<std::streamsize>(len));
  if (!in) throw InputError(path.string() + ": truncated .npy header");
  std::smatch m;
  if (header.find(kDescr) == std::string::npos || header.find("'fortran_order': False") == std::string::npos ||
      !std::regex_search(header, m, std::regex(R"('shape': \((\d+),\))")))
    throw InputError(path.string() + ": expected a leosim event array with dtype " + kDescr);
  // Checked against the bytes there are before allocating: a header may promise any count.
  const std::string count_text = m[1].str();
  const auto data_bytes = static_cast<std::uintmax_t>(std::filesystem::file_size(path)) - static_cast<std::uintmax_t>(in.tellg());
  if (count_text.size() > 18 || std::stoull(count_text) > data_bytes / kRecord)
    throw InputError(path.string() + ": truncated: the header promises " + count_text + " events, the file holds " +
                     std::to_string(data_bytes / kRecord));
  const size_t n = std::stoull(count_text);
  EventStream events(n);
  std::vector<char> buffer(kRecord * std::min<size_t>(n, 65536));
  for (size_t start = 0; start < n; start += 65536) {
    const size_t count = std::min<size_t>(65536, n - start);
    in.read(buffer.data(), static_cast<std::streamsize>(count * kRecord));
    if (static_cast<size_t>(in.gcount()) != count * kRecord)
      throw InputError(path.string() + ": truncated: the header promises " + std::to_string(n) + " events, the file holds " +
                       std::to_string(start + static_cast<size_t>(in.gcount()) / kRecord));
    for (size_t i = 0; i < count; ++i) {
      Event& e = events[start + i];
      const char* r = &buffer[i * kRecord];
      std::memcpy(&e.t_ns, r, 8);
      std::memcpy(&e.x, r + 8, 2);
      std::memcpy(&e.y, r + 10, 2);
      std::memcpy(&e.polarity, r + 12, 1);
      if ((e.polarity != 1 && e.polarity != -1) || static_cast<unsigned char>(r[13]) > 3 || e.t_ns < 0 || e.t_ns > kMaxEventNs)
        throw InputError(path.string() + ": corrupt record " + std::to_string(start + i) + " (time, polarity or label out of range)");
      e.label = static_cast<EventLabel>(r[13]);
    }
  }
  return events;
}

}  // namespace leo::eventcam
