// Reading: the G-buffer, named channels, the image size.
#include <OpenEXR/ImfInputFile.h>
#include <OpenEXR/ImfMatrixAttribute.h>
#include <OpenEXR/ImfStringAttribute.h>
#include <OpenEXR/ImfThreading.h>

#include <algorithm>
#include <optional>
#include <string>
#include <vector>

#include "io/exr_internal.hpp"

namespace ssao {
namespace exr {
namespace {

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

void readInto(const std::string& path, const ChannelRequest& request, GBuffer& gbuffer) {
  checkBeforeOpening(path);
  Imf::InputFile file(path.c_str());
  const Imf::Header& header = file.header();
  const Imath::Box2i window = header.dataWindow();
  const ImageSize size = dataWindowSize(path, window);
  gbuffer.width = size.width;
  gbuffer.height = size.height;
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

}  // namespace

// Slice::Make offsets the base pointer so the data window's top-left corner lands on
// element 0, whatever the window's origin.
void addSlice(Imf::FrameBuffer& frame, const std::string& channel, float* first,
              const Imath::Box2i& window, size_t x_stride) {
  frame.insert(channel, Imf::Slice::Make(Imf::FLOAT, first, window, x_stride));
}

}  // namespace exr

using namespace exr;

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

ExrChannels readExrChannels(const std::string& path, const std::vector<std::string>& names) {
  return withReadErrors(path, [&] {
    checkBeforeOpening(path);
    Imf::InputFile file(path.c_str());
    const Imath::Box2i window = file.header().dataWindow();
    const ImageSize size = dataWindowSize(path, window);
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

ImageSize exrImageSize(const std::string& path) {
  return withReadErrors(path, [&] {
    checkBeforeOpening(path);
    Imf::InputFile file(path.c_str());
    const ImageSize size = dataWindowSize(path, file.header().dataWindow());
    return ImageSize{size.width, size.height};
  });
}

void setExrThreadCount(int threads) {
  Imf::setGlobalThreadCount(std::max(0, threads));
}

}  // namespace ssao
