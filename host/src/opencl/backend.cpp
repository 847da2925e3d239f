// The frame's passes on an OpenCL device: one buffer per image, allocated on first use at its
// shape's size and reused across frames.
#include "frame/backend.hpp"

#include <CL/opencl.hpp>
#include <type_traits>

#include "opencl/kernels.hpp"
#include "ssao/device.hpp"
#include "ssao/error.hpp"

namespace ssao {
namespace {

// The launcher of each pass; its buffers come in the order of the pass's descriptor.
template <typename Op>
constexpr auto kLauncher = nullptr;
template <>
constexpr auto kLauncher<NormalsOp> = &Kernels::normals;
template <>
constexpr auto kLauncher<RaycastOp> = &Kernels::raycast;
template <>
constexpr auto kLauncher<GtaoOp> = &Kernels::gtao;
template <>
constexpr auto kLauncher<DetailOp> = &Kernels::detail;
template <>
constexpr auto kLauncher<BlurOp> = &Kernels::blur;
template <>
constexpr auto kLauncher<DownsampleOp> = &Kernels::downsample;
template <>
constexpr auto kLauncher<UpsampleOp> = &Kernels::upsample;
template <>
constexpr auto kLauncher<TerrainDownsampleOp> = &Kernels::terrainDownsample;
template <>
constexpr auto kLauncher<TerrainBlurOp> = &Kernels::terrainBlur;
template <>
constexpr auto kLauncher<CombineTerrainOp> = &Kernels::combineTerrain;
template <>
constexpr auto kLauncher<TerrainAoDownOp> = &Kernels::terrainAoDown;
template <>
constexpr auto kLauncher<TerrainAoBlurOp> = &Kernels::terrainAoBlur;
template <>
constexpr auto kLauncher<TerrainAoUpOp> = &Kernels::terrainAoUp;

class OpenCLBackend final : public Backend {
 public:
  explicit OpenCLBackend(Device& device) : device_(device), kernels_(device) {}

  void begin(const FramePlan& plan) override {
    full_pixels_ = static_cast<size_t>(plan.full.width) * plan.full.height;
    half_pixels_ = static_cast<size_t>(plan.half.width) * plan.half.height;
    events_.clear();
  }

  void upload(Image image, const float* values) override {
    device_.queue().enqueueWriteBuffer(buffer(image), CL_TRUE, 0, bytes(image), values);
  }

  void uploadNormals(Image image, const glm::vec3* normals) override {
    const std::vector<float> planar = planarNormals(normals, pixels(image));
    device_.queue().enqueueWriteBuffer(buffer(image), CL_TRUE, 0, bytes(image), planar.data());
  }

  void run(const Pass& pass) override {
    events_.push_back(std::visit(
        [this](const auto& op) {
          using Op = std::decay_t<decltype(op)>;
          return std::apply(
              [&](const auto&... use) {
                return (kernels_.*kLauncher<Op>)(op.params, bind(use)...);
              },
              PassInfo<Op>::images(op));
        },
        pass.op));
  }

  std::vector<float> download(Image image) override {
    std::vector<float> out(pixels(image) * imageShape(image).channels);
    device_.queue().enqueueReadBuffer(buffer(image), CL_TRUE, 0, bytes(image), out.data());
    return out;
  }

  std::vector<double> milliseconds() override {
    device_.queue().finish();
    std::vector<double> ms;
    for (const cl::Event& e : events_) ms.push_back(eventMilliseconds(e));
    return ms;
  }

  std::string name() const override {
    return device_.info().platform + " / " + device_.info().name;
  }
  bool deviceTiming() const override { return true; }

 private:
  // An image as a launcher's argument: its buffer, or for an optional image a pointer to it
  // (null for Image::None).
  struct Required {
    OpenCLBackend* backend;
    Image image;
    operator cl::Buffer&() const { return backend->buffer(image); }
  };
  struct Optional {
    OpenCLBackend* backend;
    Image image;
    operator cl::Buffer*() const { return backend->optional(image); }
  };
  Required bind(const ImageUse& use) { return {this, use.image}; }
  Optional bind(const OptionalImageUse& use) { return {this, use.image}; }

  size_t pixels(Image image) const { return imageShape(image).half ? half_pixels_ : full_pixels_; }
  size_t bytes(Image image) const {
    return pixels(image) * imageShape(image).channels * sizeof(float);
  }
  cl::Buffer& buffer(Image image) {
    Slot& slot = slots_[static_cast<size_t>(image)];
    if (!slot.buffer() || slot.bytes != bytes(image)) {
      slot.bytes = bytes(image);
      slot.buffer = cl::Buffer(device_.context(), CL_MEM_READ_WRITE, slot.bytes);
    }
    return slot.buffer;
  }
  cl::Buffer* optional(Image image) { return image == Image::None ? nullptr : &buffer(image); }

  struct Slot {
    cl::Buffer buffer;
    size_t bytes = 0;
  };
  Device& device_;
  Kernels kernels_;
  size_t full_pixels_ = 0, half_pixels_ = 0;
  Slot slots_[static_cast<size_t>(Image::Count)];
  std::vector<cl::Event> events_;
};

}  // namespace

std::unique_ptr<Backend> makeOpenCLBackend(Device& device) {
  try {
    return std::make_unique<OpenCLBackend>(device);
  } catch (const cl::Error& e) {
    throw Error(std::string("OpenCL error in ") + e.what() + " (" + std::to_string(e.err()) + ")");
  }
}

}  // namespace ssao
