#include "ssao/exr_io.hpp"

#include <Imath/half.h>
#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfInputFile.h>
#include <OpenEXR/ImfMatrixAttribute.h>
#include <OpenEXR/ImfName.h>
#include <OpenEXR/ImfOutputFile.h>
#include <OpenEXR/ImfPartType.h>
#include <OpenEXR/ImfStdIO.h>
#include <OpenEXR/ImfStringAttribute.h>
#include <OpenEXR/ImfThreading.h>
#include <OpenEXR/ImfTileDescription.h>
#include <OpenEXR/ImfVersion.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <exception>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "io/temporary_file.hpp"
#include "ssao/error.hpp"

namespace ssao {
namespace {

// A copy of `header` without its tile description and chunk count, for writing it as scan lines
// of the output's own compression. Built anew rather than with Header::erase, which in
// OpenEXR 3.1 leaks the attribute it removes.
Imf::Header scanlineCopy(const Imf::Header& header) {
  Imf::Header copy;
  for (auto it = header.begin(); it != header.end(); ++it) {
    const std::string name = it.name();
    if (name != "tiles" && name != "chunkCount") copy.insert(name, it.attribute());
  }
  return copy;
}

// Far beyond any G-buffer; a corrupt header claiming more is refused before allocating.
constexpr int64_t kMaxPixels = int64_t{1} << 28;
// Error messages list at most this many of a file's channels.
constexpr size_t kMaxListedChannels = 12;

using ChannelSet = std::set<std::string>;

std::string describe(const ChannelSet& channels) {
  if (channels.empty()) return "the file has no channels";
  std::string list = "channels: ";
  size_t listed = 0;
  for (const std::string& name : channels) {
    if (listed == kMaxListedChannels) {
      list += ", ... (" + std::to_string(channels.size() - listed) + " more)";
      break;
    }
    list += (listed++ ? ", " : "") + name;
  }
  return list;
}

[[noreturn]] void missing(const std::string& path, const std::string& what,
                          const ChannelSet& channels) {
  throw Error("EXR '" + path + "' has no " + what + " (" + describe(channels) + ")");
}

bool endsWith(const std::string& text, const std::string& suffix) {
  return text.size() >= suffix.size() &&
         text.compare(text.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// Blender names a multilayer file's layers after the view layer, which need not be
// "ViewLayer": accept "<layer><suffix>" when exactly one channel ends with the suffix.
std::optional<std::string> uniqueEndingWith(const ChannelSet& channels, const std::string& suffix) {
  std::optional<std::string> found;
  for (const std::string& name : channels) {
    if (!endsWith(name, suffix)) continue;
    if (found) return std::nullopt;
    found = name;
  }
  return found;
}

std::string findDepth(const std::string& path, const std::string& requested,
                      const ChannelSet& channels) {
  if (!requested.empty()) {
    if (channels.count(requested) == 0)
      missing(path, "depth channel '" + requested + "'", channels);
    return requested;
  }
  for (const char* name : kDepthChannels) {
    if (channels.count(name)) return name;
  }
  if (auto name = uniqueEndingWith(channels, ".Depth.Z")) return *name;
  missing(path, "depth channel (looked for ViewLayer.Depth.Z, Z, depth.Z; name one with --depth)",
          channels);
}

// The three channels PREFIX.X/Y/Z or PREFIX.x/y/z, whichever the file has complete.
std::optional<std::array<std::string, 3>> normalTriple(const std::string& prefix,
                                                       const ChannelSet& channels) {
  for (const char* axes : {"XYZ", "xyz"}) {
    std::array<std::string, 3> names;
    bool complete = true;
    for (int i = 0; i < 3; ++i) {
      names[i] = prefix + "." + axes[i];
      complete = complete && channels.count(names[i]) > 0;
    }
    if (complete) return names;
  }
  return std::nullopt;
}

// Normals are optional, so detection failing is not an error; naming a prefix that the
// file lacks is.
std::optional<std::array<std::string, 3>> findNormals(const std::string& path,
                                                      const std::string& requested,
                                                      const ChannelSet& channels) {
  if (!requested.empty()) {
    if (auto names = normalTriple(requested, channels)) return names;
    missing(path, "normal channels '" + requested + ".X/Y/Z'", channels);
  }
  for (const char* prefix : {"ViewLayer.Normal", "N", "n"}) {
    if (auto names = normalTriple(prefix, channels)) return names;
  }
  for (const char* suffix : {".Normal.X", ".Normal.x"}) {
    if (auto x = uniqueEndingWith(channels, suffix)) {
      if (auto names = normalTriple(x->substr(0, x->size() - 2), channels)) return names;
    }
  }
  return std::nullopt;
}

// Imath matrices act on row vectors (v' = v * M, M[row][col]); glm matrices act on column
// vectors (v' = G * v, G[col][row]). Copying element [i][j] to [i][j] therefore yields the
// transpose, which is the same transform in glm's convention.
template <typename Matrix>
glm::mat4 toGlm(const Matrix& m) {
  glm::mat4 g(1.0f);
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j < 4; ++j) g[i][j] = static_cast<float>(m[i][j]);
  }
  return g;
}

std::optional<glm::mat4> matrixAttribute(const Imf::Header& header, const char* name) {
  if (const auto* f = header.findTypedAttribute<Imf::M44fAttribute>(name)) return toGlm(f->value());
  if (const auto* d = header.findTypedAttribute<Imf::M44dAttribute>(name)) return toGlm(d->value());
  return std::nullopt;
}

ChannelSet channelNames(const Imf::ChannelList& list) {
  ChannelSet names;
  for (auto it = list.begin(); it != list.end(); ++it) names.insert(it.name());
  return names;
}

void sizeFromDataWindow(const std::string& path, const Imath::Box2i& window, GBuffer& gbuffer) {
  const int64_t width = int64_t{window.max.x} - window.min.x + 1;
  const int64_t height = int64_t{window.max.y} - window.min.y + 1;
  if (width <= 0 || height <= 0) throw Error("EXR '" + path + "' has an empty data window");
  if (width * height > kMaxPixels) {
    throw Error("EXR '" + path + "' data window " + std::to_string(width) + "x" +
                std::to_string(height) + " is too large");
  }
  gbuffer.width = static_cast<int>(width);
  gbuffer.height = static_cast<int>(height);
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
  if (width <= 0 || height <= 0 || width * height > kMaxPixels) return;  // said elsewhere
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

// Opening a file allocates from its header (line buffers, chunk offsets, decompression
// buffers), so the first part's header is read and checked on its own first. Not for devices
// and FIFOs, which cannot be read twice; OpenEXR refuses those itself.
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
  GBuffer size;
  sizeFromDataWindow(path, header.dataWindow(), size);
  checkFileSize(path, header);
  checkChunkSize(path, header);
}

// Slice::Make offsets the base pointer so the data window's top-left corner lands on
// element 0, whatever the window's origin.
void addSlice(Imf::FrameBuffer& frame, const std::string& channel, float* first,
              const Imath::Box2i& window, size_t x_stride) {
  frame.insert(channel, Imf::Slice::Make(Imf::FLOAT, first, window, x_stride));
}

void readInto(const std::string& path, const ChannelRequest& request, GBuffer& gbuffer) {
  checkBeforeOpening(path);
  Imf::InputFile file(path.c_str());
  const Imf::Header& header = file.header();
  const Imath::Box2i window = header.dataWindow();
  sizeFromDataWindow(path, window, gbuffer);
  const ChannelSet channels = channelNames(header.channels());
  const size_t pixels = size_t(gbuffer.width) * size_t(gbuffer.height);

  Imf::FrameBuffer frame;
  gbuffer.depth_channel = findDepth(path, request.depth, channels);
  gbuffer.depth.assign(pixels, 0.0f);
  addSlice(frame, gbuffer.depth_channel, gbuffer.depth.data(), window, sizeof(float));

  if (auto normals = findNormals(path, request.normal_prefix, channels)) {
    static_assert(sizeof(glm::vec3) == 3 * sizeof(float), "normals are read in place");
    gbuffer.normals.assign(pixels, glm::vec3(0.0f));
    float* first = &gbuffer.normals[0].x;
    for (int axis = 0; axis < 3; ++axis) {
      addSlice(frame, (*normals)[axis], first + axis, window, sizeof(glm::vec3));
    }
    const std::string& x = (*normals)[0];
    gbuffer.normal_channels = x + "/" + (*normals)[1].back() + "/" + (*normals)[2].back();
  }

  if (!request.terrain_depth.empty()) {
    if (channels.count(request.terrain_depth) == 0) {
      missing(path, "terrain depth channel '" + request.terrain_depth + "'", channels);
    }
    gbuffer.terrain_depth.assign(pixels, 0.0f);
    addSlice(frame, request.terrain_depth, gbuffer.terrain_depth.data(), window, sizeof(float));
  }

  file.setFrameBuffer(frame);
  file.readPixels(window.min.y, window.max.y);

  if (const auto* note = header.findTypedAttribute<Imf::StringAttribute>("Note")) {
    gbuffer.note = note->value();
  }
  gbuffer.world_to_camera = matrixAttribute(header, "worldToCamera");
  gbuffer.world_to_ndc = matrixAttribute(header, "worldToNDC");
}

// OpenEXR's writer on the descriptor of a TemporaryFile, so that it never opens a path itself.
// A failed write is also remembered: OpenEXR writes the offset table from its destructor,
// which swallows the exception.
class DescriptorStream : public Imf::OStream {
 public:
  DescriptorStream(int fd, const std::string& name) : Imf::OStream(name.c_str()), fd_(fd) {}

  void write(const char c[], int n) override {
    for (int done = 0; done < n;) {
      const ssize_t put = ::write(fd_, c + done, static_cast<size_t>(n - done));
      if (put < 0 && errno == EINTR) continue;
      if (put < 0) fail();
      done += static_cast<int>(put);
      position_ += static_cast<uint64_t>(put);
    }
  }
  uint64_t tellp() override { return position_; }
  void seekp(uint64_t position) override {
    if (::lseek(fd_, static_cast<off_t>(position), SEEK_SET) < 0) fail();
    position_ = position;
  }
  const std::string& failure() const { return failure_; }

 private:
  [[noreturn]] void fail() {
    failure_ = std::strerror(errno);
    throw Error(failure_);
  }
  int fd_;
  uint64_t position_ = 0;
  std::string failure_;
};

void writeFile(Imf::OStream& stream, const ExrChannels& image, const std::string& note) {
  Imf::Header header(image.width, image.height);
  header.compression() = Imf::ZIP_COMPRESSION;
  for (const std::string& name : image.names)
    header.channels().insert(name, Imf::Channel(Imf::FLOAT));
  if (!note.empty()) header.insert("Note", Imf::StringAttribute(note));

  Imf::FrameBuffer frame;
  for (size_t c = 0; c < image.names.size(); ++c) {
    // OpenEXR's Slice takes a non-const pointer for both directions; an output file only reads.
    char* base = reinterpret_cast<char*>(const_cast<float*>(image.values[c].data()));
    frame.insert(image.names[c],
                 Imf::Slice(Imf::FLOAT, base, sizeof(float), sizeof(float) * image.width));
  }
  Imf::OutputFile out(stream, header);
  out.setFrameBuffer(frame);
  out.writePixels(image.height);
}

// Runs write(stream) into a TemporaryFile and renames it to `path`; on any failure nothing is
// left behind and the message names `path`.
template <typename F>
void writeViaTemporary(const std::string& path, F&& write) {
  try {
    TemporaryFile file(path);
    DescriptorStream stream(file.fd(), path);
    write(stream);
    if (!stream.failure().empty()) throw Error(stream.failure());
    file.commit();
  } catch (const std::exception& e) {
    throw Error("cannot write EXR '" + path + "': " + oneLine(e.what()));
  }
}

const std::pair<const char*, Imf::Compression> kCompressions[] = {
    {"none", Imf::NO_COMPRESSION},   {"rle", Imf::RLE_COMPRESSION},
    {"zips", Imf::ZIPS_COMPRESSION}, {"zip", Imf::ZIP_COMPRESSION},
    {"piz", Imf::PIZ_COMPRESSION},   {"pxr24", Imf::PXR24_COMPRESSION},
    {"b44", Imf::B44_COMPRESSION},   {"b44a", Imf::B44A_COMPRESSION},
    {"dwaa", Imf::DWAA_COMPRESSION}, {"dwab", Imf::DWAB_COMPRESSION}};

// The view-layer prefix of a Blender multilayer file ("ViewLayer." when its one depth pass is
// ViewLayer.Depth.Z), else "".
std::string layerPrefix(const ChannelSet& channels) {
  const std::string pass = "Depth.Z";
  const auto depth = uniqueEndingWith(channels, "." + pass);
  return depth ? depth->substr(0, depth->size() - pass.size()) : std::string();
}

// A merge copies one part of flat pixels without subsampling; anything else is refused.
void checkMergeable(const std::string& path, const Imf::InputFile& file) {
  const std::string prefix = "cannot merge into EXR '" + path + "': ";
  if (Imf::isMultiPart(file.version()))
    throw Error(prefix + "it has several parts (only single-part files are merged)");
  if (Imf::isNonImage(file.version())) throw Error(prefix + "it holds deep data");
  const Imf::ChannelList& channels = file.header().channels();
  for (auto it = channels.begin(); it != channels.end(); ++it)
    if (it.channel().xSampling != 1 || it.channel().ySampling != 1)
      throw Error(prefix + "channel '" + std::string(it.name()) + "' is subsampled");
}

std::string aoChannelFor(const std::string& path, const Imf::Header& header,
                         const MergeOptions& options) {
  const ChannelSet channels = channelNames(header.channels());
  const std::string layer = layerPrefix(channels) + options.layer;
  for (const std::string& name : channels)
    if (name == layer || name.compare(0, layer.size() + 1, layer + ".") == 0)
      throw Error("EXR '" + path + "' has a layer '" + layer + "' already (channel '" + name +
                  "'): choose another name with --layer");
  // OpenEXR cuts longer names short, which could make them collide.
  if (layer.size() + 2 > size_t(Imf::Name::MAX_LENGTH))
    throw Error("EXR '" + path + "': the AO channel '" + layer + ".Y' would be longer than " +
                std::to_string(Imf::Name::MAX_LENGTH) +
                " bytes, OpenEXR's limit: choose a shorter --layer");
  return layer + ".Y";
}

size_t pixelBytes(Imf::PixelType type) {
  return type == Imf::HALF ? 2 : 4;
}

void writeMerged(const std::string& input, Imf::InputFile& file, const std::string& output,
                 const std::vector<float>& ao, const MergeOptions& options) {
  Imf::Header header = file.header();
  const Imath::Box2i window = header.dataWindow();
  GBuffer size;
  sizeFromDataWindow(input, window, size);
  const size_t pixels = size_t(size.width) * size_t(size.height);
  if (ao.size() != pixels)
    throw Error("cannot merge into EXR '" + input + "': " + std::to_string(ao.size()) +
                " AO values for a " + std::to_string(size.width) + "x" +
                std::to_string(size.height) + " data window");
  const std::string ao_channel = aoChannelFor(input, header, options);

  // Every channel read at its own pixel type, so that it is written back bit for bit.
  Imf::FrameBuffer frame;
  std::vector<std::vector<char>> storage;  // moving a vector keeps its data where it is
  for (auto it = header.channels().begin(); it != header.channels().end(); ++it) {
    const Imf::PixelType type = it.channel().type;
    storage.emplace_back(pixels * pixelBytes(type));
    frame.insert(it.name(),
                 Imf::Slice::Make(type, storage.back().data(), window, pixelBytes(type)));
  }
  file.setFrameBuffer(frame);
  file.readPixels(window.min.y, window.max.y);

  for (const auto& [name, compression] : kCompressions)
    if (options.compression == name) header.compression() = compression;
  // The input's tiling and chunk count describe its own chunks, not the output's.
  header = scanlineCopy(header);
  if (header.hasType()) header.setType(Imf::SCANLINEIMAGE);
  // OpenEXR writes a channel only from a slice of its own type. Its Slice takes a non-const
  // pointer for both directions; an output file only reads.
  std::vector<half> ao_half;
  if (options.half) {
    ao_half.assign(ao.begin(), ao.end());
    header.channels().insert(ao_channel, Imf::Channel(Imf::HALF));
    frame.insert(ao_channel, Imf::Slice::Make(Imf::HALF, ao_half.data(), window, sizeof(half)));
  } else {
    header.channels().insert(ao_channel, Imf::Channel(Imf::FLOAT));
    frame.insert(ao_channel, Imf::Slice::Make(Imf::FLOAT, const_cast<float*>(ao.data()), window,
                                              sizeof(float)));
  }
  writeViaTemporary(output, [&](Imf::OStream& stream) {
    Imf::OutputFile out(stream, header);
    out.setFrameBuffer(frame);
    out.writePixels(size.height);
  });
}

template <typename F>
auto withReadErrors(const std::string& path, F&& read) {
  try {
    return read();
  } catch (const Error&) {
    throw;
  } catch (const std::exception& e) {
    throw Error("cannot read EXR '" + path + "': " + oneLine(e.what()));
  }
}

}  // namespace

GBuffer readGBuffer(const std::string& path, const ChannelRequest& request) {
  return withReadErrors(path, [&] {
    GBuffer gbuffer;
    readInto(path, request, gbuffer);
    return gbuffer;
  });
}

const std::vector<float>& ExrChannels::operator[](const std::string& name) const {
  for (size_t i = 0; i < names.size(); ++i)
    if (names[i] == name) return values[i];
  throw Error("no channel '" + name + "' was read");
}

std::vector<std::string> exrChannelNames(const std::string& path) {
  return withReadErrors(path, [&] {
    checkBeforeOpening(path);
    Imf::InputFile file(path.c_str());
    const ChannelSet set = channelNames(file.header().channels());
    return std::vector<std::string>(set.begin(), set.end());
  });
}

ExrChannels readExrChannels(const std::string& path, const std::vector<std::string>& names) {
  return withReadErrors(path, [&] {
    checkBeforeOpening(path);
    Imf::InputFile file(path.c_str());
    const Imath::Box2i window = file.header().dataWindow();
    GBuffer size;
    sizeFromDataWindow(path, window, size);
    const ChannelSet channels = channelNames(file.header().channels());
    ExrChannels image;
    image.width = size.width;
    image.height = size.height;
    image.names = names;
    image.values.assign(names.size(), std::vector<float>(size_t(size.width) * size.height));
    Imf::FrameBuffer frame;
    for (size_t c = 0; c < names.size(); ++c) {
      if (channels.count(names[c]) == 0) missing(path, "channel '" + names[c] + "'", channels);
      addSlice(frame, names[c], image.values[c].data(), window, sizeof(float));
    }
    file.setFrameBuffer(frame);
    file.readPixels(window.min.y, window.max.y);
    return image;
  });
}

void writeExr(const std::string& path, const ExrChannels& image, const std::string& note) {
  const std::string prefix = "cannot write EXR '" + path + "': ";
  if (image.width <= 0 || image.height <= 0) throw Error(prefix + "image size must be positive");
  if (image.names.empty() || image.names.size() != image.values.size())
    throw Error(prefix + "needs one value array per channel name");
  for (size_t c = 0; c < image.names.size(); ++c) {
    if (image.names[c].empty()) throw Error(prefix + "channel name is empty");
    if (image.values[c].size() != size_t(image.width) * size_t(image.height)) {
      throw Error(prefix + std::to_string(image.values[c].size()) + " values for a " +
                  std::to_string(image.width) + "x" + std::to_string(image.height) + " image");
    }
  }
  writeViaTemporary(path, [&](Imf::OStream& stream) { writeFile(stream, image, note); });
}

void writeSingleChannelExr(const std::string& path, int width, int height,
                           const std::vector<float>& values, const std::string& channel,
                           const std::string& note) {
  ExrChannels image;
  image.width = width;
  image.height = height;
  image.names = {channel};
  image.values = {values};
  writeExr(path, image, note);
}

std::string exrCompressionNames() {
  std::string names;
  for (const auto& entry : kCompressions)
    names += (names.empty() ? "" : ", ") + std::string(entry.first);
  return names;
}

bool isExrCompressionName(const std::string& name) {
  for (const auto& entry : kCompressions)
    if (name == entry.first) return true;
  return false;
}

std::string mergedAoChannel(const std::string& input, const MergeOptions& options) {
  return withReadErrors(input, [&] {
    checkBeforeOpening(input);
    Imf::InputFile file(input.c_str());
    checkMergeable(input, file);
    return aoChannelFor(input, file.header(), options);
  });
}

void writeMergedExr(const std::string& input, const std::string& output,
                    const std::vector<float>& ao, const MergeOptions& options) {
  if (!options.compression.empty() && !isExrCompressionName(options.compression))
    throw Error("unknown EXR compression '" + options.compression + "' (one of " +
                exrCompressionNames() + ")");
  withReadErrors(input, [&] {
    checkBeforeOpening(input);
    Imf::InputFile file(input.c_str());
    checkMergeable(input, file);
    writeMerged(input, file, output, ao, options);
    return 0;
  });
}

ImageSize exrImageSize(const std::string& path) {
  return withReadErrors(path, [&] {
    checkBeforeOpening(path);
    Imf::InputFile file(path.c_str());
    GBuffer size;
    sizeFromDataWindow(path, file.header().dataWindow(), size);
    return ImageSize{size.width, size.height};
  });
}

bool isCompleteExr(const std::string& path, ImageSize expected) {
  try {
    checkBeforeOpening(path);
    Imf::InputFile file(path.c_str());
    const Imath::Box2i window = file.header().dataWindow();
    GBuffer size;
    sizeFromDataWindow(path, window, size);
    if (size.width != expected.width || size.height != expected.height || !file.isComplete())
      return false;
    // The last chunk is the last one written: read its first channel's bottom row.
    const Imf::ChannelList& channels = file.header().channels();
    if (channels.begin() == channels.end()) return false;
    std::vector<float> row(size_t(size.width));
    Imf::FrameBuffer frame;
    const Imath::Box2i bottom(Imath::V2i(window.min.x, window.max.y), window.max);
    addSlice(frame, channels.begin().name(), row.data(), bottom, sizeof(float));
    file.setFrameBuffer(frame);
    file.readPixels(window.max.y, window.max.y);
    return true;
  } catch (const std::exception&) {
    return false;
  }
}

void setExrThreadCount(int threads) {
  Imf::setGlobalThreadCount(std::max(0, threads));
}

}  // namespace ssao
