// Writes the generated part of the seed corpora. DIR/exr_camera: small crops of the given EXRs
// and small EXRs covering each compression, tiled and scan-line files, HALF and FLOAT, data
// windows off the origin, a camera in the Note attribute and in the worldToCamera/worldToNDC
// attributes. DIR/set: one NAME=VALUE per settings field and config variable.
#include <Imath/half.h>
#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfInputFile.h>
#include <OpenEXR/ImfMatrixAttribute.h>
#include <OpenEXR/ImfOutputFile.h>
#include <OpenEXR/ImfStringAttribute.h>
#include <OpenEXR/ImfTiledOutputFile.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <glm/glm.hpp>
#include <limits>
#include <string>
#include <vector>

#include "ssao/settings.hpp"
#include "ssao/vars.hpp"

namespace {

namespace fs = std::filesystem;

struct Seed {
  std::string file;
  Imf::Compression compression = Imf::ZIP_COMPRESSION;
  Imf::PixelType type = Imf::FLOAT;
  std::vector<std::string> channels;
  Imath::Box2i window{{0, 0}, {7, 4}};
  bool tiled = false;
  std::string note;
  bool ortho = false;  // the kind of worldToNDC written with worldToCamera
  bool attributes = false;
};

Imath::M44f toImath(const glm::mat4& g) {
  Imath::M44f m;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) m[i][j] = g[i][j];
  return m;
}

// OpenEXR's camera looks down +Z: this one looks down world -Z from (0, 1, 5).
void addCameraAttributes(Imf::Header& header, bool ortho) {
  glm::mat4 world_to_camera(1.0f);
  world_to_camera[2][2] = -1.0f;
  world_to_camera[3] = glm::vec4(0.0f, -1.0f, 5.0f, 1.0f);
  glm::mat4 camera_to_ndc(0.0f);
  if (ortho) {  // x' = x / width + 0.5, w' = 1
    camera_to_ndc[0][0] = 1.0f / 4.0f;
    camera_to_ndc[1][1] = -1.0f / 2.5f;
    camera_to_ndc[2][2] = 0.01f;
    camera_to_ndc[3] = glm::vec4(0.5f, 0.5f, 0.0f, 1.0f);
  } else {  // x' = 0.5 x / tan + 0.5 z, w' = z
    const float t = std::tan(glm::radians(30.0f));
    camera_to_ndc[0][0] = 0.5f / t;
    camera_to_ndc[1][1] = -0.5f / (t * 5.0f / 8.0f);
    camera_to_ndc[2] = glm::vec4(0.5f, 0.5f, 1.0f, 1.0f);
    camera_to_ndc[3][2] = -0.1f;
  }
  header.insert("worldToCamera", Imf::M44fAttribute(toImath(world_to_camera)));
  header.insert("worldToNDC", Imf::M44fAttribute(toImath(camera_to_ndc * world_to_camera)));
}

void write(const fs::path& dir, const Seed& s) {
  Imf::Header header(s.window, s.window);
  header.compression() = s.compression;
  for (const std::string& name : s.channels) header.channels().insert(name, Imf::Channel(s.type));
  if (!s.note.empty()) header.insert("Note", Imf::StringAttribute(s.note));
  if (s.attributes) addCameraAttributes(header, s.ortho);
  if (s.tiled) header.setTileDescription(Imf::TileDescription(4, 4, Imf::ONE_LEVEL));

  const int width = s.window.max.x - s.window.min.x + 1;
  const int height = s.window.max.y - s.window.min.y + 1;
  // Output files take their channels' own pixel type.
  std::vector<std::vector<float>> values(s.channels.size());
  std::vector<std::vector<half>> halves(s.channels.size());
  Imf::FrameBuffer frame;
  for (size_t c = 0; c < s.channels.size(); ++c) {
    values[c].resize(size_t(width) * height);
    for (size_t i = 0; i < values[c].size(); ++i) values[c][i] = 1.0f + 0.25f * (i % 7) + c;
    if (c == 0) {  // sky, NaN and a negative depth among the depths
      values[c][0] = 1e10f;
      values[c][1] = std::numeric_limits<float>::quiet_NaN();
      values[c][2] = -1.0f;
    }
    halves[c].assign(values[c].begin(), values[c].end());
    void* first = s.type == Imf::HALF ? static_cast<void*>(halves[c].data()) : values[c].data();
    frame.insert(s.channels[c], Imf::Slice::Make(s.type, first, s.window));
  }
  const std::string path = (dir / s.file).string();
  if (s.tiled) {
    Imf::TiledOutputFile out(path.c_str(), header);
    out.setFrameBuffer(frame);
    out.writeTiles(0, out.numXTiles() - 1, 0, out.numYTiles() - 1);
  } else {
    Imf::OutputFile out(path.c_str(), header);
    out.setFrameBuffer(frame);
    out.writePixels(height);
  }
}

// A 16x8 crop from the middle of `source` with its header (channels, compression, attributes):
// the committed fixtures' layout at a size that fuzzes quickly.
void crop(const fs::path& dir, const std::string& source) {
  Imf::InputFile in(source.c_str());
  const Imath::Box2i data = in.header().dataWindow();
  const Imath::V2i centre = (data.min + data.max) / 2;
  const Imath::Box2i rows{{data.min.x, centre.y - 4}, {data.max.x, centre.y + 3}};
  const Imath::Box2i window{{centre.x - 8, rows.min.y}, {centre.x + 7, rows.max.y}};
  const size_t row_pixels = size_t(data.max.x - data.min.x + 1), row_count = 8;
  const Imf::ChannelList& channels = in.header().channels();
  // Four bytes a pixel hold either pixel type; whole rows, as readPixels fills them.
  std::vector<std::vector<uint32_t>> values;
  Imf::FrameBuffer frame;
  for (auto it = channels.begin(); it != channels.end(); ++it) {
    values.emplace_back(row_pixels * row_count);
    frame.insert(it.name(), Imf::Slice::Make(it.channel().type, values.back().data(), rows,
                                             sizeof(uint32_t), row_pixels * sizeof(uint32_t)));
  }
  in.setFrameBuffer(frame);
  in.readPixels(rows.min.y, rows.max.y);

  Imf::Header header = in.header();
  header.dataWindow() = window;
  header.displayWindow() = window;
  const std::string path = (dir / ("crop_" + fs::path(source).filename().string())).string();
  Imf::OutputFile out(path.c_str(), header);
  out.setFrameBuffer(frame);
  out.writePixels(row_count);
}

void writeText(const fs::path& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s DIR [EXR...]\n", argv[0]);
    return 2;
  }
  const fs::path exr = fs::path(argv[1]) / "exr_camera", set = fs::path(argv[1]) / "set";
  fs::create_directories(exr);
  fs::create_directories(set);

  const std::string camera =
      R"({"fov_x_deg": 60, "cam_to_world": [[1,0,0,0],[0,1,0,1],[0,0,1,5],[0,0,0,1]]})";
  const std::string ortho = R"({"projection": "orthographic", "ortho_width": 4, "cam_to_world": )"
                            R"([[1,0,0,0],[0,1,0,1],[0,0,1,5],[0,0,0,1]], "near": 0.1, "far": 50})";
  const std::vector<std::string> gbuffer = {"Z", "N.X", "N.Y", "N.Z", "terrain.Z"};
  const std::vector<std::string> blender = {"ViewLayer.Depth.Z", "ViewLayer.Normal.X",
                                            "ViewLayer.Normal.Y", "ViewLayer.Normal.Z"};
  const Imath::Box2i offset{{-2, 3}, {4, 6}};
  write(
      exr,
      {"note_zip.exr", Imf::ZIP_COMPRESSION, Imf::FLOAT, gbuffer, {{0, 0}, {7, 4}}, false, camera});
  write(exr, {"attributes_rle_half.exr", Imf::RLE_COMPRESSION, Imf::HALF, blender, offset, false,
              "", false, true});
  write(exr, {"ortho_attributes_piz.exr",
              Imf::PIZ_COMPRESSION,
              Imf::FLOAT,
              {"depth.Z"},
              {{0, 0}, {5, 5}},
              false,
              "",
              true,
              true});
  write(exr, {"tiled_note.exr",
              Imf::NO_COMPRESSION,
              Imf::FLOAT,
              {"Z", "n.x", "n.y", "n.z"},
              {{1, 1}, {9, 7}},
              true,
              ortho});
  write(exr, {"pxr24.exr",
              Imf::PXR24_COMPRESSION,
              Imf::FLOAT,
              {"Z"},
              {{0, 0}, {4, 2}},
              false,
              "not a camera"});
  write(exr, {"b44.exr", Imf::B44_COMPRESSION, Imf::HALF, {"Z"}, {{0, 0}, {4, 4}}, false, camera});
  write(exr,
        {"dwaa.exr", Imf::DWAA_COMPRESSION, Imf::HALF, {"Z"}, {{0, 0}, {4, 2}}, false, camera});
  write(exr,
        {"zips.exr", Imf::ZIPS_COMPRESSION, Imf::FLOAT, {"Z"}, {{0, 0}, {2, 1}}, false, camera});

  for (int i = 2; i < argc; ++i) crop(exr, argv[i]);

  int n = 0;
  for (const auto& field : ssao::settingsFields(ssao::kDefaultSSAOSettings))
    writeText(set / std::to_string(n++), field.name + "=" + std::to_string(field.value));
  for (const auto& var : ssao::configVarValues(ssao::ConfigVars{}))
    writeText(set / std::to_string(n++), var.name + "=" + std::to_string(var.value));
  for (const char* text : {"Radius=1", "r_ssao_method=3", "r_ssao_quality=4", "Radius=1e-3",
                           "BlurTapCount=16", "DetailPathEnable=1"})
    writeText(set / std::to_string(n++), text);
  return 0;
}
