// AEDAT 4 (iniVation DV): "#!AER-DAT4.0\r\n", a little-endian int32 length and an IOHeader
// flatbuffer (compression, data-table position, an XML info node naming the streams and the sensor
// size), then packets: int32 stream id, int32 byte size, and the (LZ4-frame compressed) size-prefixed
// EventPacket flatbuffer. We write one event stream (id 0) in packets of kEventsPerPacket, LZ4
// compressed, without the optional file data table (readers rebuild it by walking the packets, as
// for any recording that was not closed cleanly). Timestamps are microseconds, the format's unit.
#include <flatbuffers/flatbuffers.h>
#include <fmt/format.h>
#include <lz4frame.h>

#include <cstring>
#include <fstream>
#include <vector>

#include "aedat4_events_generated.h"
#include "aedat4_ioheader_generated.h"
#include "leo/core/atomic_file.h"
#include "leo/core/error.h"
#include "leo/core/time.h"
#include "leo/eventcam/io/event_files.h"

namespace leo::eventcam {
namespace {

constexpr char kMagic[] = "#!AER-DAT4.0\r\n";
constexpr std::size_t kMagicSize = sizeof(kMagic) - 1;
constexpr std::size_t kEventsPerPacket = 16384;

std::string infoNodeXml(const EventFileInfo& info) {
  const std::string p = "/mainloop/Recorder/outInfo/0/";
  return fmt::format(
      "<dv version=\"2.0\"><node name=\"outInfo\" path=\"/mainloop/Recorder/outInfo/\"><node name=\"0\" path=\"{0}\">"
      "<attr key=\"compression\" type=\"string\">LZ4</attr>"
      "<attr key=\"originalModuleName\" type=\"string\">leosim</attr>"
      "<attr key=\"originalOutputName\" type=\"string\">events</attr>"
      "<attr key=\"typeDescription\" type=\"string\">Array of events (polarity ON/OFF).</attr>"
      "<attr key=\"typeIdentifier\" type=\"string\">EVTS</attr>"
      "<node name=\"info\" path=\"{0}info/\"><attr key=\"sizeX\" type=\"int\">{1}</attr>"
      "<attr key=\"sizeY\" type=\"int\">{2}</attr><attr key=\"source\" type=\"string\">leosim DAVIS346</attr></node>"
      "</node></node></dv>",
      p, info.width, info.height);
}

void putInt32(std::ostream& out, std::int32_t v) {
  unsigned char b[4];
  for (int i = 0; i < 4; ++i) b[i] = static_cast<unsigned char>((static_cast<std::uint32_t>(v) >> (8 * i)) & 0xffu);
  out.write(reinterpret_cast<const char*>(b), 4);
}

std::int32_t getInt32(const unsigned char* b) {
  return static_cast<std::int32_t>(static_cast<std::uint32_t>(b[0]) | static_cast<std::uint32_t>(b[1]) << 8 |
                                   static_cast<std::uint32_t>(b[2]) << 16 | static_cast<std::uint32_t>(b[3]) << 24);
}

std::string lz4Compress(const std::uint8_t* data, std::size_t size, const std::string& file) {
  std::string out(LZ4F_compressFrameBound(size, nullptr), '\0');
  const std::size_t n = LZ4F_compressFrame(out.data(), out.size(), data, size, nullptr);
  if (LZ4F_isError(n)) throw InputError(file + ": LZ4 compression failed: " + LZ4F_getErrorName(n));
  out.resize(n);
  return out;
}

std::vector<std::uint8_t> lz4Decompress(const unsigned char* data, std::size_t size, const std::string& where) {
  LZ4F_dctx* ctx = nullptr;
  if (LZ4F_isError(LZ4F_createDecompressionContext(&ctx, LZ4F_VERSION))) throw InputError(where + ": cannot start LZ4 decompression");
  std::vector<std::uint8_t> out;
  std::size_t in_pos = 0, hint = 1;
  std::uint8_t chunk[1 << 16];
  while (in_pos < size && hint != 0) {
    std::size_t dst = sizeof chunk, src = size - in_pos;
    hint = LZ4F_decompress(ctx, chunk, &dst, data + in_pos, &src, nullptr);
    if (LZ4F_isError(hint)) {
      LZ4F_freeDecompressionContext(ctx);
      throw InputError(where + ": corrupt LZ4 data (" + LZ4F_getErrorName(hint) + ")");
    }
    in_pos += src;
    out.insert(out.end(), chunk, chunk + dst);
  }
  LZ4F_freeDecompressionContext(ctx);
  if (hint != 0) throw InputError(where + ": truncated LZ4 frame");
  return out;
}

int xmlIntAttribute(const std::string& xml, const std::string& key, const std::string& file) {
  const auto k = xml.find("key=\"" + key + "\"");
  const auto gt = k == std::string::npos ? k : xml.find('>', k);
  if (gt == std::string::npos) throw InputError(file + ": AEDAT4 info node has no " + key);
  return std::atoi(xml.c_str() + gt + 1);
}

}  // namespace

void writeEventsAedat4(const std::filesystem::path& path, const EventStream& events, const EventFileInfo& info) {
  writeFileAtomically(path, [&](std::ostream& out) {
    out.write(kMagic, kMagicSize);
    flatbuffers::FlatBufferBuilder header;
    const auto xml = header.CreateString(infoNodeXml(info));
    header.Finish(aedat4::CreateIOHeader(header, aedat4::CompressionType::LZ4, -1, xml), aedat4::IOHeaderIdentifier());
    putInt32(out, static_cast<std::int32_t>(header.GetSize()));
    out.write(reinterpret_cast<const char*>(header.GetBufferPointer()), static_cast<std::streamsize>(header.GetSize()));

    std::vector<aedat4::Event> packet;
    for (std::size_t first = 0; first < events.size(); first += kEventsPerPacket) {
      const std::size_t last = std::min(events.size(), first + kEventsPerPacket);
      packet.clear();
      for (std::size_t i = first; i < last; ++i) {
        const Event& e = events[i];
        packet.emplace_back(nsToNearestMicroseconds(e.t_ns), static_cast<std::int16_t>(e.x), static_cast<std::int16_t>(e.y),
                            e.polarity > 0);
      }
      flatbuffers::FlatBufferBuilder body(packet.size() * sizeof(aedat4::Event) + 64);
      body.FinishSizePrefixed(aedat4::CreateEventPacket(body, body.CreateVectorOfStructs(packet)), aedat4::EventPacketIdentifier());
      const std::string compressed = lz4Compress(body.GetBufferPointer(), body.GetSize(), path.string());
      putInt32(out, 0);
      putInt32(out, static_cast<std::int32_t>(compressed.size()));
      out.write(compressed.data(), static_cast<std::streamsize>(compressed.size()));
    }
  });
}

EventStream readEventsAedat4(const std::filesystem::path& path, EventFileInfo* info) {
  const std::string file = path.string();
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(file + ": cannot open AEDAT4 file");
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto* data = reinterpret_cast<const unsigned char*>(bytes.data());
  if (bytes.size() < kMagicSize + 4 || bytes.compare(0, kMagicSize, kMagic) != 0)
    throw InputError(file + ": not an AEDAT4 file (expected the magic '#!AER-DAT4.0')");
  std::size_t pos = kMagicSize;
  const std::int32_t header_size = getInt32(data + pos);
  pos += 4;
  if (header_size <= 0 || pos + static_cast<std::size_t>(header_size) > bytes.size()) throw InputError(file + ": truncated AEDAT4 header");
  // The header starts 18 bytes into the file; flatbuffers reads 4-byte fields in place, so it is
  // copied to an aligned buffer first (UBSan: misaligned loads otherwise).
  const std::vector<std::uint8_t> header_bytes(data + pos, data + pos + header_size);
  flatbuffers::Verifier header_check(header_bytes.data(), header_bytes.size());
  if (!header_check.VerifyBuffer<aedat4::IOHeader>(nullptr)) throw InputError(file + ": corrupt AEDAT4 header");
  const auto* header = flatbuffers::GetRoot<aedat4::IOHeader>(header_bytes.data());
  pos += static_cast<std::size_t>(header_size);
  const auto compression = header->compression();
  if (compression != aedat4::CompressionType::NONE && compression != aedat4::CompressionType::LZ4 &&
      compression != aedat4::CompressionType::LZ4_HIGH)
    throw InputError(fmt::format("{}: AEDAT4 compression {} is not supported (expected none or LZ4)", file,
                                 aedat4::EnumNameCompressionType(compression)));
  const std::string xml = header->info_node() ? header->info_node()->str() : std::string();
  if (xml.find("<attr key=\"typeIdentifier\" type=\"string\">EVTS</attr>") == std::string::npos)
    throw InputError(file + ": AEDAT4 file has no polarity-event (EVTS) stream");
  if (info) {
    info->width = xmlIntAttribute(xml, "sizeX", file);
    info->height = xmlIntAttribute(xml, "sizeY", file);
  }
  const std::size_t end = header->data_table_position() > 0 ? static_cast<std::size_t>(header->data_table_position()) : bytes.size();
  if (end > bytes.size()) throw InputError(file + ": truncated AEDAT4 file (its data table lies past the end)");

  EventStream events;
  for (int packet_no = 0; pos < end; ++packet_no) {
    const std::string where = fmt::format("{}: packet {} at byte {}", file, packet_no, pos);
    if (pos + 8 > end) throw InputError(where + ": truncated packet header");
    const std::int32_t stream = getInt32(data + pos), size = getInt32(data + pos + 4);
    pos += 8;
    if (size < 0 || pos + static_cast<std::size_t>(size) > end) throw InputError(where + ": truncated packet");
    const unsigned char* body = data + pos;
    pos += static_cast<std::size_t>(size);
    // Only the event stream (id 0 in what we write; whatever id the XML gives EVTS elsewhere) is
    // read; other packets are skipped by their identifier.
    std::vector<std::uint8_t> plain = compression == aedat4::CompressionType::NONE
                                          ? std::vector<std::uint8_t>(body, body + size)
                                          : lz4Decompress(body, static_cast<std::size_t>(size), where);
    // A size-prefixed buffer's identifier is its bytes 8-11 (after the size and the root offset).
    if (plain.size() < 12 || !flatbuffers::BufferHasIdentifier(plain.data(), aedat4::EventPacketIdentifier(), true)) {
      if (stream == 0) throw InputError(where + ": corrupt event packet");
      continue;
    }
    flatbuffers::Verifier check(plain.data(), plain.size());
    if (!aedat4::VerifySizePrefixedEventPacketBuffer(check)) throw InputError(where + ": corrupt event packet");
    const auto* elements = aedat4::GetSizePrefixedEventPacket(plain.data())->elements();
    if (!elements) continue;
    for (const aedat4::Event* e : *elements) {
      if (e->x() < 0 || e->y() < 0) throw InputError(fmt::format("{}: event at ({}, {}) has a negative coordinate", where, e->x(), e->y()));
      // DV writes Unix-epoch microseconds (1.7e15 today); nanoseconds of int64 hold up to 9.2e15.
      if (e->timestamp() < 0 || e->timestamp() > kMaxEventMicroseconds)
        throw InputError(fmt::format("{}: event timestamp {} us is outside 0 .. {} s", where, e->timestamp(), kMaxEventSeconds));
      events.push_back({microsecondsToNs(e->timestamp()), static_cast<std::uint16_t>(e->x()), static_cast<std::uint16_t>(e->y()),
                        static_cast<std::int8_t>(e->on() ? 1 : -1), EventLabel::kSignal});
    }
  }
  return events;
}

}  // namespace leo::eventcam
