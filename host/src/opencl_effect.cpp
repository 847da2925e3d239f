#include <CL/opencl.hpp>

#include "ssao/effect.hpp"
#include "ssao/error.hpp"
#include "ssao/kernels.hpp"

namespace ssao {
namespace {

// The effect on an OpenCL device: buffers for one resolution, allocated once (the half-scale
// and double-depth ones on first use), reused across frames.
class OpenCLEffect final : public SSAOEffect {
 public:
  OpenCLEffect(Device& device, int width, int height)
      : SSAOEffect(width, height), device_(device), kernels_(device) {
    depth_in_ = buffer(pixels());
    full_ = {depth_in_, buffer(3 * pixels()), buffer(3 * pixels()), buffer(pixels()),
             buffer(pixels())};
  }

  void RenderSSAOEffect(const FrameInput& frame, const SSAOSettings& settings,
                        const ConfigVars& vars) override {
    plan_ = planFrame(frame, settings, vars);
    events_.clear();
    upsampled_ = true;
    cl::CommandQueue& q = device_.queue();
    if (plan_.off) {
      q.enqueueFillBuffer(full_.ao, 1.0f, 0, pixels() * sizeof(float));
      return;
    }
    q.enqueueWriteBuffer(depth_in_, CL_FALSE, 0, pixels() * sizeof(float), frame.depth);
    if (frame.normals) {
      staging_ = planarNormals(frame.normals, pixels());
      q.enqueueWriteBuffer(full_.normals_in, CL_FALSE, 0, staging_.size() * sizeof(float),
                           staging_.data());
    }
    cl::Buffer* normals_in = frame.normals ? &full_.normals_in : nullptr;

    full_.depth = depth_in_;
    if (plan_.double_depth) combineTerrain(frame.terrain_depth, normals_in);
    work_ = &full_;
    if (plan_.half) {
      allocateHalf();
      record("downsample", kernels_.downsample(plan_.full, full_.depth, normals_in, half_.depth,
                                               half_.normals_in));
      work_ = &half_;
      upsampled_ = false;
    }
    const cl::Buffer* work_normals_in = normals_in ? &work_->normals_in : nullptr;
    record("normals", kernels_.normals(plan_.work, plan_.normals, work_->depth, work_normals_in,
                                       work_->normals));
    record("raycast",
           kernels_.raycast(plan_.work, plan_.raycast, work_->depth, work_->normals, work_->ao));
    if (plan_.detail)
      record("detail", kernels_.detail(plan_.work, plan_.detail_args, work_->depth, work_->normals,
                                       work_->ao));
    q.finish();  // the host copies (normals, terrain) must outlive the non-blocking uploads
  }

  void BlurSSAO(const SSAOSettings& settings) override {
    validate(settings);
    if (plan_.off) return;
    const BlurArgs args = blurArgs(settings);
    for (int pass = 0; pass < settings.BlurPassCount; ++pass) {
      record("blur_h",
             kernels_.blurPass(plan_.work, args, 1, 0, work_->ao, work_->depth, work_->scratch));
      record("blur_v",
             kernels_.blurPass(plan_.work, args, 0, 1, work_->scratch, work_->depth, work_->ao));
    }
    upsample();
  }

  std::vector<float> ao() override {
    upsample();  // a frame that skipped BlurSSAO still comes back at full resolution
    std::vector<float> out(pixels());
    device_.queue().enqueueReadBuffer(full_.ao, CL_TRUE, 0, out.size() * sizeof(float), out.data());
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
  // The buffers of one resolution: depth, input normals, view normals, AO, blur scratch.
  struct Level {
    cl::Buffer depth, normals_in, normals, ao, scratch;
  };

  size_t pixels() const { return static_cast<size_t>(width_) * height_; }
  cl::Buffer buffer(size_t floats) {
    return cl::Buffer(device_.context(), CL_MEM_READ_WRITE, floats * sizeof(float));
  }

  void allocateHalf() {
    if (half_.depth()) return;
    const size_t m = static_cast<size_t>(plan_.work.width) * plan_.work.height;
    half_ = {buffer(m), buffer(3 * m), buffer(3 * m), buffer(m), buffer(m)};
  }

  // Terrain depth -> blurred over the AO radius (cl/terrain.cl) -> laid under the scene's
  // depth; terrain pixels lose their input normals.
  void combineTerrain(const float* terrain, cl::Buffer* normals_in) {
    if (!terrain_()) {
      terrain_ = buffer(pixels());
      terrain_smooth_ = buffer(pixels());
      terrain_scratch_ = buffer(pixels());
      combined_ = buffer(pixels());
    }
    device_.queue().enqueueWriteBuffer(terrain_, CL_FALSE, 0, pixels() * sizeof(float), terrain);
    const float radius = plan_.raycast.radius;
    const cl::Buffer* source = &terrain_;
    for (int pass = 0; pass < kTerrainBlurPasses; ++pass) {
      record("terrain_blur_h",
             kernels_.terrainBlurPass(plan_.full, radius, 1, 0, *source, terrain_scratch_));
      record("terrain_blur_v",
             kernels_.terrainBlurPass(plan_.full, radius, 0, 1, terrain_scratch_, terrain_smooth_));
      source = &terrain_smooth_;
    }
    record("terrain_combine", kernels_.combineTerrain(plan_.full, depth_in_, terrain_,
                                                      terrain_smooth_, combined_, normals_in));
    full_.depth = combined_;
  }

  void upsample() {
    if (upsampled_) return;
    record("upsample", kernels_.upsample(plan_.full, half_.ao, half_.depth, full_.depth, full_.ao));
    upsampled_ = true;
  }

  void record(const char* name, cl::Event event) { events_.emplace_back(name, event); }

  Device& device_;
  Kernels kernels_;
  cl::Buffer depth_in_;  // the frame's depth; full_.depth is it or the double-depth combine
  cl::Buffer terrain_, terrain_smooth_, terrain_scratch_, combined_;
  Level full_, half_;
  Level* work_ = &full_;
  FramePlan plan_;
  bool upsampled_ = true;
  std::vector<float> staging_;  // planar input normals, alive until the upload has run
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
