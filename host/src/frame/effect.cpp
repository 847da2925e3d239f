// The effect: plans each frame (frame/plan.cpp) and walks the plan on a backend.
#include "ssao/effect.hpp"

#include <string>
#include <utility>

#include "frame/backend.hpp"
#include "ssao/error.hpp"

namespace ssao {
namespace {

class PlannedEffect final : public SSAOEffect {
 public:
  PlannedEffect(std::unique_ptr<Backend> backend, int width, int height)
      : backend_(std::move(backend)), width_(width), height_(height) {}

  void RenderSSAOEffect(const FrameInput& frame, const SSAOSettings& settings,
                        const ConfigVars& vars) override {
    start(planFrame(frame, settings, vars, width_, height_));
    if (plan_.off) return;
    backend_->upload(plan_.depth_input, frame.depth);
    if (plan_.upload_normals) backend_->uploadNormals(Image::NormalsIn, frame.normals);
    if (plan_.upload_terrain) backend_->upload(Image::Terrain, frame.terrain_depth);
    run(plan_.render);
  }

  cl_event renderBuffers(const FrameInput& frame, const DeviceBuffers& buffers,
                         const SSAOSettings& settings, const ConfigVars& vars,
                         const std::vector<cl_event>& wait) override {
    DeviceBuffersIO* io = backend_->deviceBuffers();
    if (!io) throw Error("device buffers need an OpenCL effect, not " + backend_->name());
    const FrameInputs inputs{buffers.depth != nullptr, buffers.normals != nullptr, false};
    start(planFrame(frame, inputs, settings, vars, width_, height_));
    io->waitFor(wait);
    if (plan_.off) return io->exportTo(Image::None, buffers.ao, "ao");
    io->adopt(plan_.depth_input, buffers.depth, "depth");
    if (plan_.upload_normals) io->importNormals(Image::NormalsIn, buffers.normals, "normals");
    run(plan_.render);
    run(planBlur(plan_, settings, settings.BlurPassCount));
    finished_ = true;
    return io->exportTo(plan_.output, buffers.ao, "ao");
  }

  void BlurSSAO(const SSAOSettings& settings) override {
    validate(settings);
    requireRendered();
    run(planBlur(plan_, settings, settings.BlurPassCount));
    finished_ = true;
  }

  std::vector<float> ao() override {
    requireRendered();
    if (plan_.off) return std::vector<float>(static_cast<size_t>(width_) * height_, 1.0f);
    if (!finished_) {  // a frame that skipped BlurSSAO: the upsample alone
      run(planBlur(plan_, SSAOSettings{}, 0));
      finished_ = true;
    }
    return backend_->download(plan_.output);
  }

  std::vector<KernelTiming> timings() override {
    const std::vector<double> ms = backend_->milliseconds();
    std::vector<KernelTiming> out;
    for (size_t i = 0; i < names_.size() && i < ms.size(); ++i) out.push_back({names_[i], ms[i]});
    return out;
  }

  std::string deviceName() const override { return backend_->name(); }
  bool deviceTiming() const override { return backend_->deviceTiming(); }
  int width() const override { return width_; }
  int height() const override { return height_; }

 private:
  // A new frame on the backend, from its plan.
  void start(FramePlan plan) {
    plan_ = std::move(plan);
    rendered_ = true;
    finished_ = false;
    names_.clear();
    backend_->begin(plan_);
  }
  void run(const std::vector<Pass>& passes) {
    for (const Pass& pass : passes) {
      backend_->run(pass);
      names_.push_back(pass.name);
    }
  }
  void requireRendered() const {
    if (!rendered_) throw Error("RenderSSAOEffect must run before BlurSSAO and ao()");
  }

  std::unique_ptr<Backend> backend_;
  int width_, height_;
  FramePlan plan_;
  bool rendered_ = false, finished_ = false;
  std::vector<std::string> names_;
};

void checkSize(int width, int height) {
  if (width < 1 || height < 1 || width > kMaxImageSide || height > kMaxImageSide)
    throw Error("image size " + std::to_string(width) + "x" + std::to_string(height) +
                " is outside 1.." + std::to_string(kMaxImageSide) + " per side");
}

}  // namespace

std::unique_ptr<SSAOEffect> makeOpenCLEffect(Device& device, int width, int height) {
  checkSize(width, height);
  return std::make_unique<PlannedEffect>(makeOpenCLBackend(device), width, height);
}

std::unique_ptr<SSAOEffect> makeReferenceEffect(int width, int height) {
  checkSize(width, height);
  return std::make_unique<PlannedEffect>(makeReferenceBackend(), width, height);
}

}  // namespace ssao
