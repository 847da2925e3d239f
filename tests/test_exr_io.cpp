#include <Imath/half.h>
#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfMatrixAttribute.h>
#include <OpenEXR/ImfOutputFile.h>
#include <OpenEXR/ImfStringAttribute.h>
#include <OpenEXR/ImfTiledOutputFile.h>
#include <gtest/gtest.h>
#include <png.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <iterator>
#include <limits>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "bytes.hpp"
#include "ssao/error.hpp"
#include "ssao/exr_io.hpp"
#include "ssao/png_io.hpp"
#include "temp_dir.hpp"

namespace ssao {
namespace {

namespace fs = std::filesystem;
using testing::readBytes;
using testing::writeBytes;

// --- writing test files ------------------------------------------------------------------

struct TestChannel {
  std::string name;
  std::vector<float> values;
  Imf::PixelType type = Imf::FLOAT;
};

struct TestImage {
  int width = 4;
  int height = 3;
  Imath::V2i origin{0, 0};  // top-left corner of the data window
  std::vector<TestChannel> channels;
  std::function<void(Imf::Header&)> attributes;
  Imf::Compression compression = Imf::ZIP_COMPRESSION;
};

// Values that identify their channel and pixel: channel * 100 + index.
std::vector<float> ramp(int count, float channel) {
  std::vector<float> values(count);
  for (int i = 0; i < count; ++i) values[i] = channel * 100.0f + float(i);
  return values;
}

TestChannel channel(const std::string& name, float id, const TestImage& image) {
  return {name, ramp(image.width * image.height, id)};
}

void writeExr(const std::string& path, const TestImage& image) {
  const Imath::Box2i data(image.origin,
                          image.origin + Imath::V2i(image.width - 1, image.height - 1));
  const Imath::Box2i display(Imath::V2i(0, 0), data.max + Imath::V2i(3, 3));
  Imf::Header header(display, data);
  header.compression() = image.compression;
  if (image.attributes) image.attributes(header);

  std::vector<std::vector<half>> halves;
  halves.reserve(image.channels.size());
  Imf::FrameBuffer frame;
  for (const TestChannel& c : image.channels) {
    header.channels().insert(c.name, Imf::Channel(c.type));
    if (c.type == Imf::HALF) {
      halves.emplace_back(c.values.begin(), c.values.end());
      frame.insert(c.name, Imf::Slice::Make(Imf::HALF, halves.back().data(), data));
    } else {
      frame.insert(c.name, Imf::Slice::Make(Imf::FLOAT, c.values.data(), data));
    }
  }
  Imf::OutputFile out(path.c_str(), header);
  out.setFrameBuffer(frame);
  out.writePixels(image.height);
}

class ExrIo : public ::testing::Test {
 protected:
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  size_t filesInDir() const {
    return size_t(std::distance(fs::directory_iterator(dir_.path()), fs::directory_iterator()));
  }
  std::string readError(const std::string& file, const ChannelRequest& request = {}) const {
    try {
      readGBuffer(file, request);
    } catch (const Error& e) {
      return e.what();
    }
    return "(no error)";
  }
  GBuffer writeAndRead(const TestImage& image, const ChannelRequest& request = {}) const {
    writeExr(path("in.exr"), image);
    return readGBuffer(path("in.exr"), request);
  }

  testing::TempDir dir_;
};

void expectNormalsFrom(const GBuffer& g, float x_id, float y_id, float z_id) {
  ASSERT_EQ(g.normals.size(), size_t(g.width) * size_t(g.height));
  for (size_t i = 0; i < g.normals.size(); ++i) {
    EXPECT_EQ(g.normals[i].x, x_id * 100.0f + float(i));
    EXPECT_EQ(g.normals[i].y, y_id * 100.0f + float(i));
    EXPECT_EQ(g.normals[i].z, z_id * 100.0f + float(i));
  }
}

// --- reading -----------------------------------------------------------------------------

TEST_F(ExrIo, SingleChannelRoundTrip) {
  const float inf = std::numeric_limits<float>::infinity();
  const std::vector<float> values = {0.5f, 1.0f, 1e10f, inf, 65504.0f, 3.25f};
  writeSingleChannelExr(path("ao.exr"), 3, 2, values, "Z", "made by a test");
  const GBuffer g = readGBuffer(path("ao.exr"), {});
  EXPECT_EQ(g.width, 3);
  EXPECT_EQ(g.height, 2);
  EXPECT_EQ(g.depth, values);
  EXPECT_EQ(g.depth_channel, "Z");
  EXPECT_EQ(g.note, "made by a test");
  EXPECT_TRUE(g.normals.empty());
  EXPECT_TRUE(g.terrain_depth.empty());
  EXPECT_FALSE(g.world_to_camera.has_value());
  EXPECT_FALSE(g.world_to_ndc.has_value());
}

TEST_F(ExrIo, DefaultChannelIsY) {
  writeSingleChannelExr(path("ao.exr"), 2, 1, {0.25f, 0.75f});
  ChannelRequest request;
  request.depth = "Y";
  EXPECT_EQ(readGBuffer(path("ao.exr"), request).depth, (std::vector<float>{0.25f, 0.75f}));
  EXPECT_NE(readError(path("ao.exr")).find("Y"), std::string::npos);
}

TEST_F(ExrIo, BlenderMultilayer) {
  TestImage image;
  image.channels = {
      channel("ViewLayer.Combined.R", 1, image), channel("ViewLayer.Depth.Z", 2, image),
      channel("ViewLayer.Normal.X", 3, image),   channel("ViewLayer.Normal.Y", 4, image),
      channel("ViewLayer.Normal.Z", 5, image),   channel("Z", 6, image)};
  const GBuffer g = writeAndRead(image);
  EXPECT_EQ(g.depth_channel, "ViewLayer.Depth.Z");
  EXPECT_EQ(g.depth, ramp(12, 2));
  EXPECT_EQ(g.normal_channels, "ViewLayer.Normal.X/Y/Z");
  expectNormalsFrom(g, 3, 4, 5);
}

TEST_F(ExrIo, MultilayerWithAnotherViewLayerName) {
  TestImage image;
  image.channels = {channel("Shot.Depth.Z", 2, image), channel("Shot.Normal.X", 3, image),
                    channel("Shot.Normal.Y", 4, image), channel("Shot.Normal.Z", 5, image)};
  const GBuffer g = writeAndRead(image);
  EXPECT_EQ(g.depth_channel, "Shot.Depth.Z");
  EXPECT_EQ(g.normal_channels, "Shot.Normal.X/Y/Z");
  expectNormalsFrom(g, 3, 4, 5);
}

TEST_F(ExrIo, TwoUnnamedViewLayersAreAmbiguous) {
  TestImage image;
  image.channels = {channel("A.Depth.Z", 1, image), channel("B.Depth.Z", 2, image)};
  writeExr(path("in.exr"), image);
  const std::string message = readError(path("in.exr"));
  EXPECT_NE(message.find("A.Depth.Z, B.Depth.Z"), std::string::npos) << message;
}

TEST_F(ExrIo, SingleLayerZAndN) {
  TestImage image;
  image.channels = {channel("N.X", 3, image), channel("N.Y", 4, image), channel("N.Z", 5, image),
                    channel("Z", 2, image), channel("depth.Z", 6, image)};
  const GBuffer g = writeAndRead(image);
  EXPECT_EQ(g.depth_channel, "Z");
  EXPECT_EQ(g.normal_channels, "N.X/Y/Z");
  expectNormalsFrom(g, 3, 4, 5);
}

TEST_F(ExrIo, LowerCaseNormals) {
  TestImage image;
  image.channels = {channel("n.x", 3, image), channel("n.y", 4, image), channel("n.z", 5, image),
                    channel("Z", 2, image)};
  const GBuffer g = writeAndRead(image);
  EXPECT_EQ(g.normal_channels, "n.x/y/z");
  expectNormalsFrom(g, 3, 4, 5);
}

TEST_F(ExrIo, UpperPrefixLowerSuffixNormals) {
  TestImage image;
  image.channels = {channel("N.x", 3, image), channel("N.y", 4, image), channel("N.z", 5, image),
                    channel("Z", 2, image)};
  EXPECT_EQ(writeAndRead(image).normal_channels, "N.x/y/z");
}

TEST_F(ExrIo, IncompleteNormalsAreIgnored) {
  TestImage image;
  image.channels = {channel("N.X", 3, image), channel("N.Y", 4, image), channel("Z", 2, image)};
  const GBuffer g = writeAndRead(image);
  EXPECT_TRUE(g.normals.empty());
  EXPECT_EQ(g.normal_channels, "");
}

TEST_F(ExrIo, NukeDepth) {
  TestImage image;
  image.channels = {channel("rgba.R", 1, image), channel("depth.Z", 2, image)};
  const GBuffer g = writeAndRead(image);
  EXPECT_EQ(g.depth_channel, "depth.Z");
  EXPECT_EQ(g.depth, ramp(12, 2));
  EXPECT_TRUE(g.normals.empty());
}

TEST_F(ExrIo, NamedChannels) {
  TestImage image;
  image.channels = {channel("Z", 1, image),    channel("P.X", 3, image),
                    channel("P.Y", 4, image),  channel("P.Z", 5, image),
                    channel("dist", 2, image), channel("terrain", 6, image)};
  ChannelRequest request;
  request.depth = "dist";
  request.normal_prefix = "P";
  request.terrain_depth = "terrain";
  const GBuffer g = writeAndRead(image, request);
  EXPECT_EQ(g.depth_channel, "dist");
  EXPECT_EQ(g.depth, ramp(12, 2));
  EXPECT_EQ(g.normal_channels, "P.X/Y/Z");
  expectNormalsFrom(g, 3, 4, 5);
  EXPECT_EQ(g.terrain_depth, ramp(12, 6));
}

TEST_F(ExrIo, NamedChannelsThatAreAbsent) {
  TestImage image;
  image.channels = {channel("Z", 1, image), channel("N.X", 3, image)};
  writeExr(path("in.exr"), image);
  for (const auto& request : {ChannelRequest{"depth", "", ""}, ChannelRequest{"", "N", ""},
                              ChannelRequest{"", "", "terrain"}}) {
    const std::string message = readError(path("in.exr"), request);
    SCOPED_TRACE(message);
    EXPECT_NE(message.find("channels: N.X, Z"), std::string::npos);
    EXPECT_EQ(message.find('\n'), std::string::npos);
  }
  EXPECT_NE(readError(path("in.exr"), {"", "", "terrain"}).find("'terrain'"), std::string::npos);
}

TEST_F(ExrIo, MissingDepthListsChannels) {
  TestImage image;
  image.channels = {channel("R", 1, image), channel("G", 2, image), channel("B", 3, image)};
  writeExr(path("in.exr"), image);
  const std::string message = readError(path("in.exr"));
  EXPECT_NE(message.find("depth"), std::string::npos) << message;
  EXPECT_NE(message.find("channels: B, G, R"), std::string::npos) << message;
}

TEST_F(ExrIo, LongChannelListIsShortened) {
  TestImage image;
  for (int i = 0; i < 30; ++i)
    image.channels.push_back(channel("c" + std::to_string(100 + i), 1, image));
  writeExr(path("in.exr"), image);
  const std::string message = readError(path("in.exr"));
  EXPECT_NE(message.find("(18 more)"), std::string::npos) << message;
  EXPECT_EQ(message.find("c129"), std::string::npos) << message;
}

TEST_F(ExrIo, HalfChannelsAreReadAsFloat) {
  TestImage image;
  image.width = 2;
  image.height = 2;
  image.channels = {{"Z", {0.5f, 2.0f, 1024.0f, 65504.0f}, Imf::HALF},
                    {"N.X", {1.0f, 0.0f, -1.0f, 0.25f}, Imf::HALF},
                    {"N.Y", {0.0f, 1.0f, 0.0f, 0.5f}, Imf::HALF},
                    {"N.Z", {0.0f, 0.0f, 0.0f, -0.75f}, Imf::FLOAT}};
  const GBuffer g = writeAndRead(image);
  EXPECT_EQ(g.depth, image.channels[0].values);
  EXPECT_EQ(g.normals[3], glm::vec3(0.25f, 0.5f, -0.75f));
  EXPECT_EQ(g.normals[2], glm::vec3(-1.0f, 0.0f, 0.0f));
}

TEST_F(ExrIo, DataWindowNotAtOrigin) {
  TestImage image;
  image.width = 6;
  image.height = 4;
  image.origin = {5, 7};
  image.compression = Imf::NO_COMPRESSION;
  image.channels = {channel("Z", 2, image), channel("N.X", 3, image), channel("N.Y", 4, image),
                    channel("N.Z", 5, image)};
  const GBuffer g = writeAndRead(image);
  EXPECT_EQ(g.width, 6);
  EXPECT_EQ(g.height, 4);
  EXPECT_EQ(g.depth, ramp(24, 2));  // row 0 = the data window's top row
  expectNormalsFrom(g, 3, 4, 5);
}

TEST_F(ExrIo, NoteAndCameraAttributes) {
  // Imath acts on row vectors: a translation sits in the last row.
  Imath::M44f world_to_camera;
  world_to_camera.setEulerAngles(Imath::V3f(0.3f, -0.2f, 0.1f));
  world_to_camera[3][0] = 4.0f;
  world_to_camera[3][1] = -5.0f;
  world_to_camera[3][2] = 6.0f;
  Imath::M44f world_to_ndc;
  world_to_ndc[2][3] = 2.0f;  // a matrix whose glm transpose is easy to spot
  TestImage image;
  image.channels = {channel("Z", 2, image)};
  image.attributes = [&](Imf::Header& header) {
    header.insert("Note", Imf::StringAttribute(R"({"fov_x_deg": 40})"));
    header.insert("worldToCamera", Imf::M44fAttribute(world_to_camera));
    header.insert("worldToNDC", Imf::M44fAttribute(world_to_ndc));
  };
  const GBuffer g = writeAndRead(image);
  EXPECT_EQ(g.note, R"({"fov_x_deg": 40})");
  ASSERT_TRUE(g.world_to_camera.has_value());
  ASSERT_TRUE(g.world_to_ndc.has_value());

  // glm applied to a column vector must give what Imath gives for the row vector.
  const Imath::V3f p(0.7f, -1.1f, 2.5f);
  Imath::V3f expected;
  world_to_camera.multVecMatrix(p, expected);
  const glm::vec4 got = *g.world_to_camera * glm::vec4(p.x, p.y, p.z, 1.0f);
  EXPECT_NEAR(got.x, expected.x, 1e-5f);
  EXPECT_NEAR(got.y, expected.y, 1e-5f);
  EXPECT_NEAR(got.z, expected.z, 1e-5f);
  EXPECT_FLOAT_EQ(got.w, 1.0f);
  const glm::vec4 w = *g.world_to_ndc * glm::vec4(0.0f, 0.0f, 1.0f, 0.0f);
  EXPECT_FLOAT_EQ(w.w, 2.0f);  // Imath row 2, column 3 -> glm row 3 of column 2
}

// --- unreadable files --------------------------------------------------------------------

void expectReadFails(const std::string& file) {
  const std::string message = [&] {
    try {
      readGBuffer(file, {});
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("(no error)");
  }();
  EXPECT_EQ(message.rfind("cannot read EXR '" + file + "': ", 0), 0u) << message;
  EXPECT_EQ(message.find('\n'), std::string::npos) << message;
}

TEST_F(ExrIo, MissingFile) {
  expectReadFails(path("absent.exr"));
}

TEST_F(ExrIo, EmptyFile) {
  writeBytes(path("empty.exr"), {});
  expectReadFails(path("empty.exr"));
}

TEST_F(ExrIo, RandomBytes) {
  std::mt19937 rng(7);
  std::string bytes(4096, '\0');
  for (char& b : bytes) b = char(rng());
  writeBytes(path("noise.exr"), bytes);
  expectReadFails(path("noise.exr"));
  // A valid magic number followed by noise.
  bytes[0] = 0x76, bytes[1] = 0x2f, bytes[2] = 0x31, bytes[3] = 0x01;
  bytes[4] = 2, bytes[5] = bytes[6] = bytes[7] = 0;
  writeBytes(path("noise.exr"), bytes);
  expectReadFails(path("noise.exr"));
}

// Headers found by fuzz/ from which OpenEXR's C++ reader would allocate 1.6 to 2.1 GB, in files
// of 2 KB: refused from the header alone.
TEST_F(ExrIo, CorruptHeaderIsRefusedBeforeAllocatingItsAttributes) {
  const std::pair<const char*, const char*> cases[] = {
      // The channel list runs past its attribute's size: what follows it reads as a new one.
      {"exr_chlist_overruns_size.exr", "claims 1634231040 bytes, but the file has 1653"},
      // A mangled name runs "lineOrder" into "neOrder", of a type the reader does not know.
      {"exr_bad_channel_type.exr", "'neOrder' claims 1879048192 bytes, but the file has 1792"},
      // Required attributes twice, the second list ending in a garbled attribute.
      {"exr_duplicate_attributes.exr", "claims 1852140610 bytes, but the file has 2141"},
      // A data window 16449542 pixels wide, 1 high, in PIZ's chunks of 32 lines: 2.1 GB of
      // decompression buffer in a 616-byte file.
      {"exr_huge_chunk.exr", "its chunks of 16449542x32 pixels, 4 bytes each, are too large"},
      // Not an EXR (one byte of the magic number is off), a 1.1 GB attribute after it: the
      // header is not read on its own then, OpenEXR refuses the magic number.
      {"exr_bad_magic.exr", ""},
  };
  for (const auto& [name, reason] : cases) {
    const std::string file = std::string(SSAO_TEST_DATA_DIR) + "/fuzz/" + name;
    expectReadFails(file);
    try {
      readGBuffer(file, {});
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(reason), std::string::npos) << e.what();
    }
  }
}

TEST_F(ExrIo, TruncatedFiles) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> uniform(0.0f, 100.0f);
  TestImage image;
  image.width = 64;
  image.height = 64;
  for (const char* name : {"Z", "N.X", "N.Y", "N.Z"}) {
    std::vector<float> values(64 * 64);
    for (float& v : values) v = uniform(rng);
    image.channels.push_back({name, values});
  }
  for (Imf::Compression compression : {Imf::NO_COMPRESSION, Imf::ZIP_COMPRESSION}) {
    image.compression = compression;
    writeExr(path("whole.exr"), image);
    const std::string bytes = readBytes(path("whole.exr"));
    for (size_t keep : {size_t(20), size_t(300), bytes.size() / 2, bytes.size() - 1}) {
      SCOPED_TRACE(std::to_string(compression) + " keep " + std::to_string(keep));
      writeBytes(path("cut.exr"), bytes.substr(0, keep));
      expectReadFails(path("cut.exr"));
    }
  }
}

// Rewrites the dataWindow attribute of an EXR in place (name, type "box2i", size 16, then
// xMin, yMin, xMax, yMax as little-endian int32): box_values is {xMin, yMin, xMax, yMax}.
void patchDataWindowBox(const std::string& file, const int32_t (&box_values)[4]) {
  std::string bytes = readBytes(file);
  const std::string tag("dataWindow\0box2i\0", 17);
  const auto at = std::search(bytes.begin(), bytes.end(), tag.begin(), tag.end());
  ASSERT_NE(at, bytes.end()) << file << " has no dataWindow attribute";
  const size_t box = size_t(at - bytes.begin()) + tag.size() + 4;
  for (int i = 0; i < 4; ++i)
    for (int b = 0; b < 4; ++b)
      bytes[box + 4 * i + b] = char((uint32_t(box_values[i]) >> (8 * b)) & 0xff);
  writeBytes(file, bytes);
}

void patchDataWindow(const std::string& file, int32_t width, int32_t height) {
  patchDataWindowBox(file, {0, 0, width - 1, height - 1});
}

// A data window from INT32_MIN to INT32_MAX on both axes: 2^32 on each side, whose pixel count
// overflows 64 bits. It is one line naming the file (the sanitizer suite would see an overflow).
TEST_F(ExrIo, DataWindowOfTheWholeIntRangeIsRefused) {
  TestImage image;
  image.width = 4;
  image.height = 4;
  image.channels = {{"Z", std::vector<float>(16, 1.0f)}};
  writeExr(path("whole_range.exr"), image);
  const int32_t lo = std::numeric_limits<int32_t>::min(), hi = std::numeric_limits<int32_t>::max();
  patchDataWindowBox(path("whole_range.exr"), {lo, lo, hi, hi});
  try {
    readGBuffer(path("whole_range.exr"), {});
    ADD_FAILURE() << "read a 2^32 x 2^32 data window";
  } catch (const Error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("whole_range.exr"), std::string::npos) << what;
    EXPECT_NE(what.find("4294967296x4294967296"), std::string::npos) << what;
    EXPECT_EQ(what.find('\n'), std::string::npos) << what;
  }
}

// A small file whose header declares a huge image is refused from its size, before the pixels
// are allocated: as many rows as make the offset table fill about 2/3 of the file, so that
// OpenEXR opens it, and as many columns as make 2^28 pixels (1 GiB for the one channel).
TEST_F(ExrIo, HugeDataWindowInASmallFileIsRefusedBeforeAllocating) {
  const std::pair<Imf::Compression, int> cases[] = {
      {Imf::NO_COMPRESSION, 1}, {Imf::ZIP_COMPRESSION, 16}, {Imf::PIZ_COMPRESSION, 32}};
  for (const auto& [compression, lines_per_chunk] : cases) {
    SCOPED_TRACE(compression);
    TestImage image;
    image.width = 64;
    image.height = 64;
    image.compression = compression;
    std::mt19937 rng(5);
    std::vector<float> noise(64 * 64);
    for (float& v : noise) v = float(rng() % 1000);
    image.channels = {{"Z", noise}};
    writeExr(path("small.exr"), image);
    const auto file_size = int32_t(fs::file_size(path("small.exr")));
    const int32_t height = file_size / 12 * lines_per_chunk;
    const int32_t width = std::min(1 << 16, (1 << 28) / height);
    patchDataWindow(path("small.exr"), width, height);
    const auto start = std::chrono::steady_clock::now();
    expectReadFails(path("small.exr"));
    EXPECT_THROW(readExrChannels(path("small.exr"), {"Z"}), Error);
    try {
      readGBuffer(path("small.exr"), {});
    } catch (const Error& e) {
      const std::string size = std::to_string(width) + "x" + std::to_string(height);
      EXPECT_NE(std::string(e.what()).find(size + " data window ("), std::string::npos) << e.what();
    }
    EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(2));
  }
  // Tiled: the tile count bounds the size the same way.
  {
    Imf::Header header(4, 4);
    header.channels().insert("Z", Imf::Channel(Imf::FLOAT));
    header.setTileDescription(Imf::TileDescription(2, 2, Imf::ONE_LEVEL));
    std::vector<float> z(16, 1.0f);
    Imf::FrameBuffer frame;
    frame.insert("Z", Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(z.data()), sizeof(float),
                                 4 * sizeof(float)));
    {
      Imf::TiledOutputFile out(path("tiled.exr").c_str(), header);
      out.setFrameBuffer(frame);
      out.writeTiles(0, out.numXTiles() - 1, 0, out.numYTiles() - 1);
    }
    ASSERT_EQ(readGBuffer(path("tiled.exr"), {}).depth, z);
    patchDataWindow(path("tiled.exr"), 8192, 8192);
    const auto start = std::chrono::steady_clock::now();
    expectReadFails(path("tiled.exr"));
    EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(2));
  }
}

// --- writing -----------------------------------------------------------------------------

TEST_F(ExrIo, WriteRefusesSizeMismatchAndLeavesNoFile) {
  EXPECT_THROW(writeSingleChannelExr(path("out.exr"), 3, 2, {1.0f, 2.0f}), Error);
  EXPECT_THROW(writeSingleChannelExr(path("out.exr"), 0, 0, {}), Error);
  EXPECT_THROW(writeGrayPng(path("out.png"), 3, 2, {1.0f}), Error);
  EXPECT_EQ(filesInDir(), 0u);
}

TEST_F(ExrIo, FailedWriteKeepsTheOldFile) {
  writeSingleChannelExr(path("out.exr"), 1, 1, {0.5f}, "Z");
  EXPECT_THROW(writeSingleChannelExr(path("out.exr"), 2, 1, {0.25f}, "Z"), Error);
  EXPECT_EQ(readGBuffer(path("out.exr"), {}).depth, std::vector<float>{0.5f});
  writeSingleChannelExr(path("out.exr"), 2, 1, {0.25f, 0.75f}, "Z");
  EXPECT_EQ(readGBuffer(path("out.exr"), {}).depth, (std::vector<float>{0.25f, 0.75f}));
  EXPECT_EQ(filesInDir(), 1u);
}

TEST_F(ExrIo, WriteIntoMissingDirectoryFails) {
  const std::string target = path("no/such/dir/out.exr");
  try {
    writeSingleChannelExr(target, 1, 1, {0.5f});
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()).rfind("cannot write EXR '" + target + "': ", 0), 0u)
        << e.what();
    EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << e.what();
  }
  EXPECT_THROW(writeGrayPng(path("no/such/dir/out.png"), 1, 1, {0.5f}), Error);
  EXPECT_EQ(filesInDir(), 0u);
}

TEST_F(ExrIo, GrayPng) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  const std::vector<float> values = {0.0f, 0.5f, 1.0f, 2.0f, -1.0f, nan, inf, 0.2f};
  writeGrayPng(path("ao.png"), 4, 2, values);
  EXPECT_EQ(filesInDir(), 1u);

  const std::string bytes = readBytes(path("ao.png"));
  ASSERT_GE(bytes.size(), 8u);
  EXPECT_EQ(png_sig_cmp(reinterpret_cast<png_const_bytep>(bytes.data()), 0, 8), 0);

  png_image png{};
  png.version = PNG_IMAGE_VERSION;
  ASSERT_TRUE(png_image_begin_read_from_memory(&png, bytes.data(), bytes.size()));
  EXPECT_EQ(png.width, 4u);
  EXPECT_EQ(png.height, 2u);
  EXPECT_EQ(png.format, png_uint_32(PNG_FORMAT_GRAY));
  std::vector<uint8_t> pixels(PNG_IMAGE_SIZE(png));
  ASSERT_TRUE(png_image_finish_read(&png, nullptr, pixels.data(), 0, nullptr));
  EXPECT_EQ(pixels, (std::vector<uint8_t>{0, 128, 255, 255, 0, 0, 0, 51}));
}

}  // namespace
}  // namespace ssao
