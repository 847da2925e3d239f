// The frame's passes on the scalar C++ reference: one host array per image. Timings are host
// wall-clock milliseconds.
#include "frame/backend.hpp"

#include <chrono>
#include <vector>

#include "reference/kernels.hpp"
#include "ssao/error.hpp"

namespace ssao {
namespace {

// The reference function of each pass; it takes the pass's arguments (passArguments), its images
// as host arrays.
template <typename Op>
constexpr auto kCompute = nullptr;
template <>
constexpr auto kCompute<NormalsOp> = &reference::normals;
template <>
constexpr auto kCompute<SurfaceTilesOp> = &reference::surfaceTiles;
template <>
constexpr auto kCompute<OccluderWidthOp> = &reference::occluderWidths;
template <>
constexpr auto kCompute<RayDepthOp> = &reference::rayDepth;
template <>
constexpr auto kCompute<PlaneColumnsOp> = &reference::planeColumns;
template <>
constexpr auto kCompute<BlockPlanesOp> = &reference::blockPlanes;
template <>
constexpr auto kCompute<OpenBlocksOp> = &reference::openBlocks;
template <>
constexpr auto kCompute<RayTilesOp> = &reference::rayTiles;
template <>
constexpr auto kCompute<RaycastOp> = &reference::raycast;
template <>
constexpr auto kCompute<GtaoOp> = &reference::gtao;
template <>
constexpr auto kCompute<DetailOp> = &reference::detail;
template <>
constexpr auto kCompute<ShadedTilesOp> = &reference::shadedTiles;
template <>
constexpr auto kCompute<BlurTilesOp> = &reference::blurTiles;
template <>
constexpr auto kCompute<BlurOp> = &reference::blur;
template <>
constexpr auto kCompute<DownsampleOp> = &reference::downsample;
template <>
constexpr auto kCompute<UpsampleOp> = &reference::upsample;
template <>
constexpr auto kCompute<LinearizeDepthOp> = &reference::linearizeDepth;
template <>
constexpr auto kCompute<TerrainDownsampleOp> = &reference::terrainDownsample;
template <>
constexpr auto kCompute<TerrainBlurOp> = &reference::terrainBlur;
template <>
constexpr auto kCompute<CombineTerrainOp> = &reference::combineTerrain;
template <>
constexpr auto kCompute<TerrainAoDownOp> = &reference::terrainAoDown;
template <>
constexpr auto kCompute<TerrainAoBlurOp> = &reference::terrainAoBlur;
template <>
constexpr auto kCompute<TerrainAoUpOp> = &reference::terrainAoUp;

class ReferenceBackend final : public Backend {
 public:
  void begin(const FramePlan& plan) override {
    sizes_ = imageSizes(plan);
    ms_.clear();
  }

  void upload(Image image, const float* values) override {
    floats(image).assign(values, values + pixels(image));
  }

  void uploadNormals(Image image, const glm::vec3* normals) override {
    vectors(image).assign(normals, normals + pixels(image));
  }

  void run(const Pass& pass) override {
    const auto start = std::chrono::steady_clock::now();
    std::visit(
        [this](const auto& op) {
          using Op = std::decay_t<decltype(op)>;
          std::apply([&](const auto&... arg) { kCompute<Op>(bind(arg)...); }, passArguments(op));
        },
        pass.op);
    const std::chrono::duration<double, std::milli> ms = std::chrono::steady_clock::now() - start;
    ms_.push_back(ms.count());
  }

  std::vector<float> download(Image image) override { return floats(image); }
  std::vector<double> milliseconds() override { return ms_; }
  std::string name() const override { return "reference (scalar C++)"; }
  bool deviceTiming() const override { return false; }

 private:
  // An image as a reference function's argument: floats (planar where it has channels, as on
  // OpenCL devices), or vectors for a 3-channel image; for an optional image null when it is
  // Image::None.
  struct Required {
    ReferenceBackend* backend;
    Image image;
    operator float*() const { return backend->f(image); }
    operator glm::vec3*() const { return backend->v(image); }
  };
  struct Optional {
    ReferenceBackend* backend;
    Image image;
    operator glm::vec3*() const { return image == Image::None ? nullptr : backend->v(image); }
    operator float*() const { return image == Image::None ? nullptr : backend->f(image); }
  };
  Required bind(const ImageUse& use) { return {this, use.image}; }
  Optional bind(const OptionalImageUse& use) { return {this, use.image}; }
  template <typename T>  // the pass's parameters and tables, as they are
  static const T& bind(const T& argument) {
    return argument;
  }

  size_t pixels(Image image) const { return sizes_.of(image); }
  // The image's storage at its current size (new images start as 0, or as zero vectors).
  std::vector<float>& floats(Image image) {
    std::vector<float>& data = floats_[static_cast<size_t>(image)];
    const int channels = imageShape(image).channels;
    data.resize(pixels(image) * (channels == 3 ? 1 : channels));
    return data;
  }
  std::vector<glm::vec3>& vectors(Image image) {
    std::vector<glm::vec3>& data = vectors_[static_cast<size_t>(image)];
    data.resize(pixels(image));
    return data;
  }
  float* f(Image image) {
    if (imageShape(image).channels == 3) checkChannels(image, 1);
    return floats(image).data();
  }
  glm::vec3* v(Image image) {
    checkChannels(image, 3);
    return vectors(image).data();
  }
  // A descriptor that binds an image of the wrong kind is a bug of the plan.
  static void checkChannels(Image image, int channels) {
    if (imageShape(image).channels != channels)
      throw Error("internal error: image " + std::to_string(static_cast<int>(image)) +
                  " bound as " + std::to_string(channels) + " channels");
  }

  ImageSizes sizes_;
  std::vector<float> floats_[static_cast<size_t>(Image::Count)];
  std::vector<glm::vec3> vectors_[static_cast<size_t>(Image::Count)];
  std::vector<double> ms_;
};

}  // namespace

std::unique_ptr<Backend> makeReferenceBackend() {
  return std::make_unique<ReferenceBackend>();
}

}  // namespace ssao
