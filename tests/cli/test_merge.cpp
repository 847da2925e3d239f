// End-to-end tests of the `ssao` command line, run as a subprocess in a fresh directory per
// test (CliTest, tests/support/cli_fixture.hpp): `ssao render --merge`, which writes the
// input with the AO added as a layer, every other channel and attribute as it was.
#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfInputFile.h>
#include <OpenEXR/ImfStdIO.h>
#include <OpenEXR/ImfTiledOutputFile.h>
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <map>
#include <random>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "cli_fixture.hpp"
#include "ssao/exr_io.hpp"

namespace ssao {
namespace {

namespace fs = std::filesystem;
using namespace ssao::testing;

// --- merging into the input -----------------------------------------------------------------

// Every channel of an EXR as its stored bytes, read at its own pixel type.
std::map<std::string, std::pair<Imf::PixelType, std::string>> rawChannels(const fs::path& file) {
  Imf::InputFile in(file.c_str());
  const Imath::Box2i window = in.header().dataWindow();
  const size_t pixels = size_t(window.max.x - window.min.x + 1) * (window.max.y - window.min.y + 1);
  std::map<std::string, std::pair<Imf::PixelType, std::string>> channels;
  Imf::FrameBuffer frame;
  for (auto it = in.header().channels().begin(); it != in.header().channels().end(); ++it) {
    const size_t size = it.channel().type == Imf::HALF ? 2 : 4;
    auto& [type, bytes] = channels[it.name()];
    type = it.channel().type;
    bytes.assign(pixels * size, '\0');
    frame.insert(it.name(), Imf::Slice::Make(type, bytes.data(), window, size));
  }
  in.setFrameBuffer(frame);
  in.readPixels(window.min.y, window.max.y);
  return channels;
}

// Every header attribute as its type and its value as stored.
std::map<std::string, std::string> attributes(const fs::path& file) {
  Imf::InputFile in(file.c_str());
  std::map<std::string, std::string> out;
  for (auto it = in.header().begin(); it != in.header().end(); ++it) {
    Imf::StdOSStream value;
    it.attribute().writeValueTo(value, 2);
    out[it.name()] = std::string(it.attribute().typeName()) + ":" + value.str();
  }
  return out;
}

class CliMerge : public CliTest {
 protected:
  // Renders `fixture` with --merge plus `extra`, checks every input channel and attribute came
  // through unchanged, and returns the merged file's channels.
  std::map<std::string, std::pair<Imf::PixelType, std::string>> mergeAndCompare(
      const fs::path& fixture, const std::vector<std::string>& extra,
      const std::set<std::string>& changed_attributes = {}) {
    const fs::path in = copyIn(fixture, fixture.filename().string());
    fs::copy_file(fs::path(fixture).replace_extension(".json"),
                  fs::path(in).replace_extension(".json"), fs::copy_options::overwrite_existing);
    std::vector<std::string> args = {"render", in.string(), "-o", p("merged.exr"), "--merge"};
    args.insert(args.end(), extra.begin(), extra.end());
    const RunResult r = ssao(args);
    expectSuccess(r);
    EXPECT_EQ(readBytes(in), readBytes(fixture)) << "the input was modified";
    const auto before = rawChannels(in), after = rawChannels(path("merged.exr"));
    EXPECT_EQ(after.size(), before.size() + 1);
    for (const auto& [name, channel] : before) {
      if (!after.count(name)) {
        ADD_FAILURE() << name << " is missing from the merged file";
        continue;
      }
      EXPECT_EQ(after.at(name).first, channel.first) << name << "'s pixel type changed";
      EXPECT_TRUE(after.at(name).second == channel.second) << name << "'s bytes changed";
    }
    const auto attributes_before = attributes(in),
               attributes_after = attributes(path("merged.exr"));
    for (const auto& [name, value] : attributes_before) {
      if (name == "channels" || changed_attributes.count(name)) continue;
      if (!attributes_after.count(name)) {
        ADD_FAILURE() << "attribute " << name << " is missing";
        continue;
      }
      EXPECT_EQ(attributes_after.at(name), value) << "attribute " << name << " changed";
    }
    return after;
  }
};

TEST_F(CliMerge, BlenderFixturesRoundTripWithTheAoAsAViewLayerPass) {
  for (const char* name : {"sphere_on_floor", "crease_box", "pillars_wall"}) {
    SCOPED_TRACE(name);
    const fs::path fixture = kDataDir / "blender" / (std::string(name) + ".exr");
    const auto merged = mergeAndCompare(fixture, {});
    ASSERT_TRUE(merged.count("ViewLayer.SSAO.Y")) << "no ViewLayer.SSAO.Y";
    EXPECT_EQ(merged.at("ViewLayer.SSAO.Y").first, Imf::FLOAT);
    // The AO is the one a plain render writes, to the bit.
    expectSuccess(ssao({"render", p(std::string(name) + ".exr"), "-o", p("plain.exr")}));
    const std::vector<float> plain = readAo(path("plain.exr")).depth;
    ASSERT_EQ(merged.at("ViewLayer.SSAO.Y").second.size(), plain.size() * sizeof(float));
    EXPECT_EQ(std::memcmp(merged.at("ViewLayer.SSAO.Y").second.data(), plain.data(),
                          plain.size() * sizeof(float)),
              0);
  }
}

TEST_F(CliMerge, LayerNameHalfAndCompression) {
  const auto merged = mergeAndCompare(
      kBlenderExr, {"--layer", "Occlusion", "--half", "--compression", "piz"}, {"compression"});
  ASSERT_TRUE(merged.count("ViewLayer.Occlusion.Y"));
  EXPECT_EQ(merged.at("ViewLayer.Occlusion.Y").first, Imf::HALF);
  Imf::InputFile out(path("merged.exr").c_str());
  EXPECT_EQ(out.header().compression(), Imf::PIZ_COMPRESSION);
  // HALF holds the FLOAT render's AO to within half's precision.
  expectSuccess(ssao({"render", p("sphere_on_floor.exr"), "-o", p("plain.exr")}));
  const std::vector<float> plain = readAo(path("plain.exr")).depth;
  ChannelRequest request;
  request.depth = "ViewLayer.Occlusion.Y";
  const std::vector<float> half = readGBuffer(p("merged.exr"), request).depth;
  ASSERT_EQ(half.size(), plain.size());
  for (size_t i = 0; i < half.size(); ++i) ASSERT_NEAR(half[i], plain[i], 1e-3f) << i;
}

TEST_F(CliMerge, ExistingLayerIsAnErrorNotReplaced) {
  copyIn(kBlenderExr, "in.exr");
  copyIn(kBlenderJson, "in.json");
  // Cycles' own AO pass is ViewLayer.AO.R/G/B.
  const RunResult r = ssao({"render", p("in.exr"), "-o", p("out.exr"), "--merge", "--layer", "AO"});
  expectError(r, 1, "'ViewLayer.AO'");
  EXPECT_TRUE(Contains(r.err, "--layer")) << r;
  // A second merge into a merged file collides with the first one's layer.
  expectSuccess(ssao({"render", p("in.exr"), "-o", p("once.exr"), "--merge"}));
  copyIn(kBlenderJson, "once.json");
  expectError(ssao({"render", p("once.exr"), "-o", p("out.exr"), "--merge"}), 1,
              "'ViewLayer.SSAO'");
}

TEST_F(CliMerge, SingleLayerFilesGetAnSsaoLayer) {
  copyIn(kDepthOnlyExr, "d.exr");
  expectSuccess(ssao({"render", p("d.exr"), "-o", p("out.exr"), "--merge", "--fov-x", "60"}));
  const auto merged = rawChannels(path("out.exr"));
  EXPECT_TRUE(merged.count("SSAO.Y"));
  EXPECT_EQ(merged.size(), rawChannels(kDepthOnlyExr).size() + 1);
}

// A tiled file whose data window does not start at 0, with HALF, FLOAT and UINT channels: each
// comes through bit for bit, the window stays, and the file is written as scan lines.
TEST_F(CliMerge, TiledOffsetWindowAndEveryPixelType) {
  const Imath::Box2i window({10, 5}, {73, 52});  // 64x48
  Imf::Header header(Imath::Box2i({0, 0}, {99, 59}), window);
  header.channels().insert("Z", Imf::Channel(Imf::FLOAT));
  header.channels().insert("C.R", Imf::Channel(Imf::HALF));
  header.channels().insert("id", Imf::Channel(Imf::UINT));
  header.setTileDescription(Imf::TileDescription(16, 16, Imf::ONE_LEVEL));
  header.compression() = Imf::PIZ_COMPRESSION;
  header.setChunkCount(12);  // 4 x 3 tiles, as exrmaketiled writes it
  const size_t pixels = 64 * 48;
  std::vector<float> z(pixels);
  std::vector<half> c(pixels);
  std::vector<unsigned> id(pixels);
  std::mt19937 random(7);
  for (size_t i = 0; i < pixels; ++i) {
    z[i] = 2.0f + float(random() % 1000) / 100.0f;
    c[i] = half(float(random() % 4096) / 37.0f);
    id[i] = static_cast<unsigned>(random());
  }
  Imf::FrameBuffer frame;
  frame.insert("Z", Imf::Slice::Make(Imf::FLOAT, z.data(), window, sizeof(float)));
  frame.insert("C.R", Imf::Slice::Make(Imf::HALF, c.data(), window, sizeof(half)));
  frame.insert("id", Imf::Slice::Make(Imf::UINT, id.data(), window, sizeof(unsigned)));
  {
    Imf::TiledOutputFile out(p("tiled.exr").c_str(), header);
    out.setFrameBuffer(frame);
    out.writeTiles(0, out.numXTiles() - 1, 0, out.numYTiles() - 1);
  }
  const RunResult r =
      ssao({"render", p("tiled.exr"), "-o", p("out.exr"), "--merge", "--fov-x", "60"});
  expectSuccess(r);
  const auto before = rawChannels(path("tiled.exr")), after = rawChannels(path("out.exr"));
  ASSERT_EQ(after.size(), 4u);
  for (const auto& [name, channel] : before) {
    ASSERT_TRUE(after.count(name)) << name;
    EXPECT_EQ(after.at(name).first, channel.first) << name;
    EXPECT_TRUE(after.at(name).second == channel.second) << name << "'s bytes changed";
  }
  EXPECT_TRUE(after.count("SSAO.Y"));
  Imf::InputFile out(p("out.exr").c_str());
  EXPECT_EQ(out.header().dataWindow(), window);
  EXPECT_EQ(out.header().displayWindow(), header.displayWindow());
  EXPECT_EQ(out.header().compression(), Imf::PIZ_COMPRESSION);
  EXPECT_FALSE(out.header().hasTileDescription());
  // Not the input's chunk count (a stale one makes the file invalid to OpenEXR's core library).
  EXPECT_FALSE(out.header().hasChunkCount());
  // The AO sits where the plain render's does.
  expectSuccess(ssao({"render", p("tiled.exr"), "-o", p("plain.exr"), "--fov-x", "60"}));
  ChannelRequest request;
  request.depth = "SSAO.Y";
  EXPECT_EQ(readGBuffer(p("out.exr"), request).depth, readAo(path("plain.exr")).depth);
}

TEST_F(CliMerge, SequencesMergeEveryFrame) {
  for (const char* f : {"m.0001.exr", "m.0002.exr"}) {
    copyIn(kBlenderExr, f);
    copyIn(kBlenderJson, std::string(f).substr(0, 6) + ".json");
  }
  expectSuccess(ssao({"render", p("m.####.exr"), "-o", p("out.####.exr"), "--frames", "1-2",
                      "--merge", "--half"}));
  for (const char* f : {"out.0001.exr", "out.0002.exr"}) {
    const auto merged = rawChannels(path(f));
    ASSERT_TRUE(merged.count("ViewLayer.SSAO.Y")) << f;
    EXPECT_EQ(merged.at("ViewLayer.SSAO.Y").first, Imf::HALF);
    EXPECT_TRUE(merged.at("ViewLayer.Depth.Z").second ==
                rawChannels(kBlenderExr).at("ViewLayer.Depth.Z").second);
  }
}

}  // namespace
}  // namespace ssao
