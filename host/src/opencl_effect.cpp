#include <CL/opencl.hpp>

#include "ssao/effect.hpp"
#include "ssao/error.hpp"
#include "ssao/kernels.hpp"

namespace ssao {
namespace {

// The effect on an OpenCL device: buffers for one resolution, allocated once.
class OpenCLEffect final : public SSAOEffect {
 public:
  OpenCLEffect(Device& device, int width, int height)
      : SSAOEffect(width, height), device_(device), kernels_(device) {
    const size_t n = static_cast<size_t>(width) * height;
    const cl::Context& ctx = device.context();
    depth_ = cl::Buffer(ctx, CL_MEM_READ_ONLY, n * sizeof(float));
    normals_in_ = cl::Buffer(ctx, CL_MEM_READ_ONLY, 3 * n * sizeof(float));
    normals_ = cl::Buffer(ctx, CL_MEM_READ_WRITE, 3 * n * sizeof(float));
    ao_ = cl::Buffer(ctx, CL_MEM_READ_WRITE, n * sizeof(float));
    scratch_ = cl::Buffer(ctx, CL_MEM_READ_WRITE, n * sizeof(float));
  }

  void RenderSSAOEffect(const FrameInput& frame, const SSAOSettings& settings,
                        const ConfigVars& vars) override {
    checkFrame(frame, settings, vars);
    events_.clear();
    const size_t n = static_cast<size_t>(width_) * height_;
    cl::CommandQueue& q = device_.queue();
    q.enqueueWriteBuffer(depth_, CL_FALSE, 0, n * sizeof(float), frame.depth);
    NormalArgs normal_args;
    if (frame.normals) {
      staging_ = planarNormals(frame.normals, n);
      q.enqueueWriteBuffer(normals_in_, CL_FALSE, 0, staging_.size() * sizeof(float),
                           staging_.data());
      normal_args = {true, normalsToView(frame)};
    }
    screen_ = screenArgs(frame.camera, width_, height_, frame.sky_depth);
    const RayMarch march = rayMarchFor(vars);

    record("normals", kernels_.normals(screen_, normal_args, depth_,
                                       frame.normals ? &normals_in_ : nullptr, normals_));
    record("raycast", kernels_.raycast(screen_, raycastArgs(settings, march, frame.seed), depth_,
                                       normals_, ao_));
    if (usesDetailPath(vars, settings))
      record("detail", kernels_.detail(screen_, detailArgs(settings, detailRayMarch(), frame.seed),
                                       depth_, normals_, ao_));
    // The host copy of the normals must outlive the non-blocking upload.
    q.finish();
  }

  void BlurSSAO(const SSAOSettings& settings) override {
    validate(settings);
    const BlurArgs args = blurArgs(settings);
    for (int pass = 0; pass < settings.BlurPassCount; ++pass) {
      record("blur_h", kernels_.blurPass(screen_, args, 1, 0, ao_, depth_, scratch_));
      record("blur_v", kernels_.blurPass(screen_, args, 0, 1, scratch_, depth_, ao_));
    }
  }

  std::vector<float> ao() override {
    std::vector<float> out(static_cast<size_t>(width_) * height_);
    device_.queue().enqueueReadBuffer(ao_, CL_TRUE, 0, out.size() * sizeof(float), out.data());
    return out;
  }

  std::vector<KernelTiming> timings() override {
    device_.queue().finish();
    std::vector<KernelTiming> out;
    for (auto& [name, event] : events_) out.push_back({name, eventMilliseconds(event)});
    return out;
  }

  std::string deviceName() const override {
    return device_.info().platform + " / " + device_.info().name;
  }

 private:
  void record(const char* name, cl::Event event) { events_.emplace_back(name, event); }

  Device& device_;
  Kernels kernels_;
  cl::Buffer depth_, normals_in_, normals_, ao_, scratch_;
  std::vector<float> staging_;  // planar input normals, alive until the upload has run
  ScreenArgs screen_;
  std::vector<std::pair<std::string, cl::Event>> events_;
};

}  // namespace

std::unique_ptr<SSAOEffect> makeOpenCLEffect(Device& device, int width, int height) {
  try {
    return std::make_unique<OpenCLEffect>(device, width, height);
  } catch (const cl::Error& e) {
    throw Error(std::string("OpenCL error in ") + e.what() + " (" + std::to_string(e.err()) + ")");
  }
}

}  // namespace ssao
