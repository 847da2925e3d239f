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
    events_.push_back(std::visit([this](const auto& op) { return launch(op); }, pass.op));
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
  cl::Event launch(const NormalsOp& op) {
    return kernels_.normals(op.params, buffer(op.depth), optional(op.normals_in), buffer(op.out));
  }
  cl::Event launch(const RaycastOp& op) {
    return kernels_.raycast(op.params, buffer(op.depth), buffer(op.normals), buffer(op.ao));
  }
  cl::Event launch(const GtaoOp& op) {
    return kernels_.gtao(op.params, buffer(op.depth), buffer(op.normals), buffer(op.ao));
  }
  cl::Event launch(const DetailOp& op) {
    return kernels_.detail(op.params, buffer(op.depth), buffer(op.normals), buffer(op.ao));
  }
  cl::Event launch(const BlurOp& op) {
    return kernels_.blur(op.params, buffer(op.ao_in), buffer(op.depth), buffer(op.ao_out));
  }
  cl::Event launch(const DownsampleOp& op) {
    return kernels_.downsample(op.params, buffer(op.depth), optional(op.normals_in),
                               buffer(op.half_depth), buffer(op.half_normals));
  }
  cl::Event launch(const UpsampleOp& op) {
    return kernels_.upsample(op.params, buffer(op.half_ao), buffer(op.half_depth), buffer(op.depth),
                             buffer(op.ao));
  }
  cl::Event launch(const TerrainDownsampleOp& op) {
    return kernels_.terrainDownsample(op.params, buffer(op.terrain), buffer(op.half_terrain));
  }
  cl::Event launch(const TerrainBlurOp& op) {
    return kernels_.terrainBlur(op.params, buffer(op.in), buffer(op.out));
  }
  cl::Event launch(const TerrainAoDownOp& op) {
    return kernels_.terrainAoDown(op.params, buffer(op.depth), buffer(op.terrain), buffer(op.ao),
                                  buffer(op.half_geometry), buffer(op.half_ao));
  }
  cl::Event launch(const TerrainAoBlurOp& op) {
    return kernels_.terrainAoBlur(op.params, buffer(op.geometry), buffer(op.ao_in),
                                  buffer(op.ao_base), buffer(op.out));
  }
  cl::Event launch(const TerrainAoUpOp& op) {
    return kernels_.terrainAoUp(op.params, buffer(op.depth), buffer(op.terrain),
                                buffer(op.half_change), buffer(op.ao_in), buffer(op.ao_out));
  }
  cl::Event launch(const CombineTerrainOp& op) {
    return kernels_.combineTerrain(op.params, buffer(op.depth), buffer(op.terrain),
                                   buffer(op.terrain_smooth), buffer(op.combined),
                                   optional(op.normals));
  }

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
