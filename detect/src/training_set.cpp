#include "leo/detect/training_set.h"

#include <fmt/format.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <iterator>
#include <map>
#include <regex>
#include <set>
#include <sstream>

#include "leo/core/atomic_file.h"
#include "leo/core/csv_row.h"
#include "leo/core/error.h"
#include "leo/core/angle.h"

namespace leo::detect {
namespace fs = std::filesystem;

namespace {
constexpr const char* kLegacyIndexHeader = "sample,file,sequence,width,height,t_start_s,t_end_s";
constexpr const char* kIndexHeader =
    "sample,file,sequence,width,height,t_start_s,t_end_s,visible,tx_m,ty_m,tz_m,qw,qx,qy,qz,ellipse_cx_px,ellipse_cy_px,ellipse_a_px,ellipse_b_px,"
    "ellipse_angle_deg";
}  // namespace

std::string trainingSampleFile(const std::string& sequence, int index) { return fmt::format("samples/{}/{:06d}.npy", sequence, index); }

void writeTrainingSample(const fs::path& dir, const std::string& file, const TrainingSample& s) {
  const int planes = s.marker_label.empty() ? 2 : 3;
  std::string header = fmt::format("{{'descr': '<f4', 'fortran_order': False, 'shape': ({}, {}, {}), }}", planes, s.height, s.width);
  header.append(64 - (10 + header.size() + 1) % 64, ' ');
  header += '\n';
  writeFileAtomically(dir / file, [&](std::ostream& out) {
    out.write("\x93NUMPY\x01\x00", 8);
    const auto len = static_cast<std::uint16_t>(header.size());
    out.put(static_cast<char>(len & 0xFF));
    out.put(static_cast<char>(len >> 8));
    out << header;
    out.write(reinterpret_cast<const char*>(s.histogram.data()), static_cast<std::streamsize>(s.histogram.size() * sizeof(float)));
    for (const auto* mask : {&s.label, &s.marker_label})
      for (std::uint8_t v : *mask) {
        const float f = v ? 1.0f : 0.0f;
        out.write(reinterpret_cast<const char*>(&f), sizeof f);
      }
  });
}

void writeTrainingIndex(const fs::path& csv_path, const std::vector<TrainingSampleInfo>& infos, int width, int height) {
  std::ostringstream csv;
  csv << kIndexHeader << "\n";
  for (size_t i = 0; i < infos.size(); ++i) {
    const SampleTruth& g = infos[i].truth;
    csv << fmt::format("{},{},{},{},{},{:.9f},{:.9f},{:d}", i, infos[i].file, infos[i].sequence, width, height, infos[i].t_start_s,
                       infos[i].t_end_s, g.visible ? 1 : 0);
    // Shortest exact round trip ({}) for the geometry; the pose is written even when the ring is not
    // visible (behind the camera, edge-on), the ellipse only when there is one.
    csv << fmt::format(",{},{},{},{},{},{},{}", g.t_m.x(), g.t_m.y(), g.t_m.z(), g.q.w(), g.q.x(), g.q.y(), g.q.z());
    if (g.ellipse_valid) {
      csv << fmt::format(",{},{},{},{},{}\n", g.ellipse.centre_px.x(), g.ellipse.centre_px.y(), g.ellipse.semi_major_px,
                         g.ellipse.semi_minor_px, degreesFromRadians(g.ellipse.angle_rad));
    } else {
      csv << ",,,,,\n";
    }
  }
  writeFileAtomically(csv_path, csv.str());
}

std::vector<TrainingSampleInfo> readTrainingIndex(const fs::path& index, int* width, int* height) {
  std::ifstream in(index);
  if (!in)
    throw InputError(index.string() + ": cannot open the training-set index (is " + index.parent_path().string() + " a leosim dataset?)");
  std::string line;
  std::getline(in, line);
  const bool legacy = line == kLegacyIndexHeader;
  if (line != kIndexHeader && !legacy)
    throw InputError(index.string() + ":1: not a leosim training-set index (expected the header '" + kIndexHeader + "')");
  std::vector<TrainingSampleInfo> infos;
  const std::regex head(R"((\d+),([^,]+),([^,]+),(\d+),(\d+),([-0-9.eE]+),([-0-9.eE]+)(,.*)?)");
  for (int line_no = 2; std::getline(in, line); ++line_no) {
    if (line.empty()) continue;
    std::smatch m;
    const std::string expected = legacy ? kLegacyIndexHeader : kIndexHeader;
    if (!std::regex_match(line, m, head) || (legacy && m[8].matched))
      throw InputError(fmt::format("{}:{}: expected {}, got '{}'", index.string(), line_no, expected, line));
    const int w = std::stoi(m[4].str()), h = std::stoi(m[5].str());
    if (!infos.empty() && (w != *width || h != *height))
      throw InputError(fmt::format("{}:{}: sample is {} x {}, the others {} x {}", index.string(), line_no, w, h, *width, *height));
    *width = w, *height = h;
    TrainingSampleInfo info{m[2].str(), m[3].str(), std::stod(m[6].str()), std::stod(m[7].str()), {}};
    if (!legacy) {
      const std::vector<std::string> f = splitCsvRow(m[8].str().substr(1));
      if (f.size() != 13)
        throw InputError(fmt::format("{}:{}: expected 20 columns ({}), got {}", index.string(), line_no, expected, 7 + f.size()));
      auto number = [&](size_t k) { return parseCsvNumber(index.string(), line_no, 8 + k, f[k]); };
      SampleTruth& g = info.truth;
      if (f[0] != "0" && f[0] != "1")
        throw InputError(fmt::format("{}:{}: column 8 (visible): expected 0 or 1, got '{}'", index.string(), line_no, f[0]));
      g.visible = f[0] == "1";
      g.t_m = {number(1), number(2), number(3)};
      g.q = Eigen::Quaterniond(number(4), number(5), number(6), number(7));
      g.ellipse_valid = !f[8].empty();
      if (g.ellipse_valid) {
        g.ellipse.centre_px = {number(8), number(9)};
        g.ellipse.semi_major_px = number(10), g.ellipse.semi_minor_px = number(11), g.ellipse.angle_rad = radiansFromDegrees(number(12));
      }
    }
    infos.push_back(std::move(info));
  }
  return infos;
}

TrainingSample readTrainingSample(const fs::path& file, int width, int height) {
  TrainingSample s;
  s.width = width;
  s.height = height;
  std::ifstream f(file, std::ios::binary);
  char head[10];
  f.read(head, 10);
  if (!f || std::memcmp(head, "\x93NUMPY", 6) != 0) throw InputError(file.string() + ": missing or not a .npy file");
  const size_t hlen = static_cast<unsigned char>(head[8]) | (static_cast<size_t>(static_cast<unsigned char>(head[9])) << 8);
  std::string header(hlen, '\0');
  f.read(header.data(), static_cast<std::streamsize>(hlen));
  const bool with_markers = header.find(fmt::format("'shape': (3, {}, {})", s.height, s.width)) != std::string::npos;
  if ((!with_markers && header.find(fmt::format("'shape': (2, {}, {})", s.height, s.width)) == std::string::npos) ||
      header.find("'<f4'") == std::string::npos)
    throw InputError(
        fmt::format("{}: expected float32 of shape (3, {}, {}) (or (2, ...)) as samples.csv says", file.string(), s.height, s.width));
  const size_t plane = static_cast<size_t>(s.width) * static_cast<size_t>(s.height);
  std::vector<float> data((with_markers ? 3 : 2) * plane);
  f.read(reinterpret_cast<char*>(data.data()), static_cast<std::streamsize>(data.size() * sizeof(float)));
  if (static_cast<size_t>(f.gcount()) != data.size() * sizeof(float)) throw InputError(file.string() + ": truncated sample");
  s.histogram.assign(data.begin(), data.begin() + static_cast<std::ptrdiff_t>(plane));
  s.label.resize(plane);
  for (size_t i = 0; i < plane; ++i) s.label[i] = data[plane + i] > 0.5f ? 1 : 0;
  if (with_markers) {
    s.marker_label.resize(plane);
    for (size_t i = 0; i < plane; ++i) s.marker_label[i] = data[2 * plane + i] > 0.5f ? 1 : 0;
  }
  return s;
}

std::vector<TrainingSample> readTrainingSet(const fs::path& dir) {
  int width = 0, height = 0;
  const std::vector<TrainingSampleInfo> infos = readTrainingIndex(dir / "samples.csv", &width, &height);
  std::vector<TrainingSample> samples;
  for (const auto& info : infos) {
    TrainingSample s = readTrainingSample(dir / info.file, width, height);
    s.sequence = info.sequence;
    samples.push_back(std::move(s));
  }
  return samples;
}

std::vector<TrainingSample> readTrainingSets(const std::vector<fs::path>& dirs) {
  std::vector<TrainingSample> all;
  std::map<std::string, fs::path> source_of;
  for (const fs::path& dir : dirs) {
    std::vector<TrainingSample> samples = readTrainingSet(dir);
    std::set<std::string> here;
    for (const auto& s : samples) here.insert(s.sequence);
    for (const auto& name : here) {
      const auto [it, added] = source_of.emplace(name, dir);
      if (!added)
        throw InputError(
            fmt::format("{}: sequence '{}' is also in {}; training splits by sequence name, so each may come from one dataset only",
                        dir.string(), name, it->second.string()));
    }
    all.insert(all.end(), std::make_move_iterator(samples.begin()), std::make_move_iterator(samples.end()));
  }
  return all;
}

}  // namespace leo::detect
