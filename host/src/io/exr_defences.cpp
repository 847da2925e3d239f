// Defences against hostile or corrupt files: their headers checked against their size before
// OpenEXR allocates what they claim.
#include <OpenEXR/ImfCompression.h>
#include <OpenEXR/ImfStdIO.h>
#include <OpenEXR/ImfTileDescription.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <system_error>

#include "io/exr_internal.hpp"

namespace ssao::exr {
namespace {

// Far beyond any G-buffer; a corrupt header claiming more is refused before allocating.
constexpr int64_t kMaxPixels = int64_t{1} << 28;

// width * height > kMaxPixels for positive sizes, without the product: each side of a data
// window may be 2^32 - 1, and the product of two such overflows.
bool tooManyPixels(int64_t width, int64_t height) {
  return width > kMaxPixels / height;
}

// Scan lines per chunk of a compression (OpenEXR's numLinesInBuffer); unknown ones count as
// the largest, which keeps the bound below conservative.
int64_t linesPerChunk(Imf::Compression compression) {
  switch (compression) {
    case Imf::NO_COMPRESSION:
    case Imf::RLE_COMPRESSION:
    case Imf::ZIPS_COMPRESSION:
      return 1;
    case Imf::ZIP_COMPRESSION:
    case Imf::PXR24_COMPRESSION:
      return 16;
    case Imf::PIZ_COMPRESSION:
    case Imf::B44_COMPRESSION:
    case Imf::B44A_COMPRESSION:
    case Imf::DWAA_COMPRESSION:
      return 32;
    default:
      return 256;  // DWAB
  }
}

// At most this many uncompressed bytes per stored byte: none for the uncompressed, 4x the
// format's limit for run-length (about 64:1) and deflate (1032:1), 0 (no bound) for the
// wavelet and lossy ones.
int64_t maxCompressionRatio(Imf::Compression compression) {
  switch (compression) {
    case Imf::NO_COMPRESSION:
      return 1;
    case Imf::RLE_COMPRESSION:
      return 256;
    case Imf::ZIPS_COMPRESSION:
    case Imf::ZIP_COMPRESSION:
    case Imf::PXR24_COMPRESSION:
      return 4096;
    default:
      return 0;
  }
}

// Uncompressed bytes of one full-resolution row, all channels.
int64_t bytesPerRow(const Imf::ChannelList& channels, int64_t width) {
  int64_t bytes = 0;
  for (auto it = channels.begin(); it != channels.end(); ++it) {
    const Imf::Channel& c = it.channel();
    const int64_t size = c.type == Imf::HALF ? 2 : 4;
    const int64_t x_sampling = std::max(1, c.xSampling), y_sampling = std::max(1, c.ySampling);
    bytes += size * (width / x_sampling) / y_sampling;
  }
  return bytes;
}

// A header claiming a data window far larger than the file can hold is refused before the
// pixels are allocated. A lower bound of the file's size, whatever the compression: every
// chunk has an 8-byte entry in the offset table and a chunk header (scan lines: y and size, 8
// bytes; tiles: 4 coordinates and size, 20 bytes), and scan-line chunks of the formats with a
// bounded compression ratio hold at least their pixels' bytes divided by it.
void checkFileSize(const std::string& path, const Imf::Header& header) {
  const Imath::Box2i window = header.dataWindow();
  const int64_t width = int64_t{window.max.x} - window.min.x + 1;
  const int64_t height = int64_t{window.max.y} - window.min.y + 1;
  if (width <= 0 || height <= 0 || tooManyPixels(width, height)) return;  // said elsewhere
  int64_t chunks = 0, needed = 0;
  if (header.hasTileDescription()) {
    const Imf::TileDescription& tiles = header.tileDescription();
    const int64_t tile_x = std::max<int64_t>(1, tiles.xSize);
    const int64_t tile_y = std::max<int64_t>(1, tiles.ySize);
    chunks = ((width + tile_x - 1) / tile_x) * ((height + tile_y - 1) / tile_y);  // level 0
    needed = chunks * (8 + 20);
  } else {
    const int64_t lines = linesPerChunk(header.compression());
    chunks = (height + lines - 1) / lines;
    needed = chunks * (8 + 8);
    if (const int64_t ratio = maxCompressionRatio(header.compression()))
      needed += bytesPerRow(header.channels(), width) * height / ratio;
  }
  std::error_code ec;
  const uintmax_t file_size = std::filesystem::file_size(path, ec);
  if (ec) return;  // not a regular file: OpenEXR reports what it finds
  if (file_size < static_cast<uintmax_t>(needed)) {
    throw Error("cannot read EXR '" + path + "': its " + std::to_string(width) + "x" +
                std::to_string(height) + " data window (" + std::to_string(chunks) +
                " chunks) needs at least " + std::to_string(needed) + " bytes, but the file has " +
                std::to_string(file_size) + ": truncated, or a corrupt header");
  }
}

// Bytes OpenEXR's C++ reader takes for a value of a fixed-size type, whatever size the file
// gives it; 0 for the others.
int64_t fixedValueSize(const std::string& type) {
  static const std::map<std::string, int64_t> sizes = {
      {"box2f", 16},      {"box2i", 16},    {"chromaticities", 32},
      {"compression", 1}, {"double", 8},    {"deepImageState", 1},
      {"envmap", 1},      {"float", 4},     {"int", 4},
      {"keycode", 28},    {"lineOrder", 1}, {"m33d", 72},
      {"m33f", 36},       {"m44d", 128},    {"m44f", 64},
      {"rational", 8},    {"tiledesc", 9},  {"timecode", 8},
      {"v2d", 16},        {"v2f", 8},       {"v2i", 8},
      {"v3d", 24},        {"v3f", 12},      {"v3i", 12}};
  const auto it = sizes.find(type);
  return it == sizes.end() ? 0 : it->second;
}

// OpenEXR 3.1's C++ reader allocates a header attribute at the size the file gives it (a
// string, a preview image, an unknown type's bytes) before reading it, so a corrupt header in
// a small file can ask for gigabytes. The headers are walked first the way that reader walks
// them (channel lists and fixed-size values by their content, the rest by their size) and a
// value that would run past the end of the file is refused. Anything else malformed is left
// to OpenEXR, which reports it.
void checkAttributeSizes(const std::string& path) {
  std::error_code ec;
  const uintmax_t file_size = std::filesystem::file_size(path, ec);
  std::ifstream in(path, std::ios::binary);
  if (ec || !in) return;
  unsigned char start[8];
  if (!in.read(reinterpret_cast<char*>(start), sizeof(start))) return;
  if (std::memcmp(start, "\x76\x2f\x31\x01", 4) != 0) return;
  const bool multipart = (start[5] & 0x10) != 0;  // version flag 0x1000: one header per part

  // A null-terminated name of at most 255 characters; false where the reader would fail.
  const auto readName = [&](std::string& name) {
    name.clear();
    for (char c; in.get(c);) {
      if (c == '\0') return true;
      if (name.size() == 255) return false;
      name += c;
    }
    return false;
  };
  const auto readUint32 = [&](uint32_t& value) {
    unsigned char b[4];
    if (!in.read(reinterpret_cast<char*>(b), 4)) return false;
    value = uint32_t{b[0]} | uint32_t{b[1]} << 8 | uint32_t{b[2]} << 16 | uint32_t{b[3]} << 24;
    return true;
  };
  const auto checkFits = [&](const std::string& name, uint64_t bytes) {
    const auto at = static_cast<uintmax_t>(in.tellg());
    if (bytes <= file_size - std::min(at, file_size)) return;
    throw Error("cannot read EXR '" + path + "': its header attribute '" + name + "' claims " +
                std::to_string(bytes) + " bytes, but the file has " + std::to_string(file_size) +
                ": truncated, or a corrupt header");
  };

  // Each header is a list of attributes (name, type, size, value) ended by an empty name; a
  // multi-part file ends its list of headers with one more.
  std::string name, type, channel;
  while (readName(name) && !name.empty()) {
    do {
      uint32_t size = 0;
      if (!readName(type) || !readUint32(size) || size > INT32_MAX) return;
      if (type == "chlist") {  // channels up to an empty name, 16 bytes each after it
        while (readName(channel) && !channel.empty()) in.seekg(16, std::ios::cur);
      } else if (const int64_t fixed = fixedValueSize(type)) {
        in.seekg(fixed, std::ios::cur);
      } else if (type == "preview") {  // width, height, then 4 bytes a pixel
        uint32_t width = 0, height = 0;
        if (!readUint32(width) || !readUint32(height)) return;
        checkFits(name, uint64_t{4} * width * height);
        in.seekg(std::streamoff{4} * width * height, std::ios::cur);
      } else {
        checkFits(name, size);
        in.seekg(size, std::ios::cur);
      }
    } while (in && readName(name) && !name.empty());
    if (!multipart) return;
  }
}

// OpenEXR buffers a whole chunk (a tile, or a compression's scan lines) uncompressed when it
// opens a file, at the size its header gives. 16384 pixels wide, 32 FLOAT channels and DWAB's
// 256 lines make 512 MiB; a header claiming more is refused as corrupt.
constexpr double kMaxChunkBytes = double(int64_t{1} << 29);

void checkChunkSize(const std::string& path, const Imf::Header& header) {
  const Imath::Box2i window = header.dataWindow();
  double pixel_bytes = 0.0;  // every channel, as if none were subsampled: an upper bound
  for (auto it = header.channels().begin(); it != header.channels().end(); ++it)
    pixel_bytes += it.channel().type == Imf::HALF ? 2.0 : 4.0;
  double columns = double(int64_t{window.max.x} - window.min.x + 1);
  double rows = double(linesPerChunk(header.compression()));
  if (header.hasTileDescription()) {
    columns = header.tileDescription().xSize;
    rows = header.tileDescription().ySize;
  }
  const double bytes = pixel_bytes * columns * rows;
  if (bytes > kMaxChunkBytes) {
    throw Error("cannot read EXR '" + path + "': its chunks of " +
                std::to_string(int64_t(columns)) + "x" + std::to_string(int64_t(rows)) +
                " pixels, " + std::to_string(int64_t(pixel_bytes)) +
                " bytes each, are too large: a corrupt header");
  }
}

}  // namespace

ImageSize dataWindowSize(const std::string& path, const Imath::Box2i& window) {
  const int64_t width = int64_t{window.max.x} - window.min.x + 1;
  const int64_t height = int64_t{window.max.y} - window.min.y + 1;
  if (width <= 0 || height <= 0) throw Error("EXR '" + path + "' has an empty data window");
  if (tooManyPixels(width, height)) {
    throw Error("EXR '" + path + "' data window " + std::to_string(width) + "x" +
                std::to_string(height) + " is too large");
  }
  return {static_cast<int>(width), static_cast<int>(height)};
}

void checkBeforeOpening(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) return;
  checkAttributeSizes(path);
  Imf::StdIFStream stream(path.c_str());
  char start[8];
  stream.read(start, sizeof(start));
  if (std::memcmp(start, "\x76\x2f\x31\x01", 4) != 0) return;  // not an EXR: OpenEXR says so
  int version = 0;
  for (int i = 7; i >= 4; --i) version = version << 8 | static_cast<unsigned char>(start[i]);
  Imf::Header header;
  header.readFrom(stream, version);
  dataWindowSize(path, header.dataWindow());
  checkFileSize(path, header);
  checkChunkSize(path, header);
}

}  // namespace ssao::exr
