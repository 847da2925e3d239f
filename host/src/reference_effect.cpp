#include <chrono>

#include "ssao/effect.hpp"
#include "ssao/reference.hpp"

namespace ssao {
namespace {

// The effect computed by the scalar C++ reference, with the same chain of passes as the
// OpenCL effect (opencl_effect.cpp). Timings are host wall-clock milliseconds.
class ReferenceEffect final : public SSAOEffect {
 public:
  ReferenceEffect(int width, int height)
      : SSAOEffect(width, height), depth_(pixels()), ao_(pixels()) {}

  void RenderSSAOEffect(const FrameInput& frame, const SSAOSettings& settings,
                        const ConfigVars& vars) override {
    plan_ = planFrame(frame, settings, vars);
    timings_.clear();
    upsampled_ = true;
    if (plan_.off) {
      ao_.assign(pixels(), 1.0f);
      return;
    }
    depth_.assign(frame.depth, frame.depth + pixels());
    normals_in_.clear();
    if (frame.normals) normals_in_.assign(frame.normals, frame.normals + pixels());
    glm::vec3* normals_in = frame.normals ? normals_in_.data() : nullptr;
    if (plan_.double_depth) combineTerrain(frame.terrain_depth, normals_in);

    // The SSAO passes work on the full-resolution buffers, or on half-resolution copies.
    work_size_ = static_cast<size_t>(plan_.work.width) * plan_.work.height;
    work_depth_ = depth_.data();
    const glm::vec3* work_normals_in = normals_in;
    work_ao_ = ao_.data();
    if (plan_.half) {
      half_depth_.assign(work_size_, 0.0f);
      half_normals_in_.assign(normals_in ? work_size_ : 0, glm::vec3(0.0f));
      half_ao_.assign(work_size_, 1.0f);
      timed("downsample", [&] {
        reference::downsample(plan_.full, depth_.data(), normals_in, half_depth_.data(),
                              half_normals_in_.data());
      });
      work_depth_ = half_depth_.data();
      if (normals_in) work_normals_in = half_normals_in_.data();
      work_ao_ = half_ao_.data();
      upsampled_ = false;
    }
    work_normals_.assign(work_size_, glm::vec3(0.0f));
    timed("normals", [&] {
      reference::normals(plan_.work, plan_.normals, work_depth_, work_normals_in,
                         work_normals_.data());
    });
    timed("raycast", [&] {
      reference::raycast(plan_.work, plan_.raycast, work_depth_, work_normals_.data(), work_ao_);
    });
    if (plan_.detail) {
      timed("detail", [&] {
        reference::detail(plan_.work, plan_.detail_args, work_depth_, work_normals_.data(),
                          work_ao_);
      });
    }
  }

  void BlurSSAO(const SSAOSettings& settings) override {
    validate(settings);
    if (plan_.off) return;
    const BlurArgs args = blurArgs(settings);
    std::vector<float> scratch(work_size_);
    for (int pass = 0; pass < settings.BlurPassCount; ++pass) {
      timed("blur_h", [&] {
        reference::blurPass(plan_.work, args, 1, 0, work_ao_, work_depth_, scratch.data());
      });
      timed("blur_v", [&] {
        reference::blurPass(plan_.work, args, 0, 1, scratch.data(), work_depth_, work_ao_);
      });
    }
    upsample();
  }

  std::vector<float> ao() override {
    upsample();
    return ao_;
  }
  std::vector<KernelTiming> timings() override { return timings_; }
  std::string deviceName() const override { return "reference (scalar C++)"; }

 private:
  size_t pixels() const { return static_cast<size_t>(width_) * height_; }

  void combineTerrain(const float* terrain, glm::vec3* normals_in) {
    const std::vector<float> raw(terrain, terrain + pixels());
    std::vector<float> smooth = raw, scratch(pixels());
    const float radius = plan_.raycast.radius;
    for (int pass = 0; pass < kTerrainBlurPasses; ++pass) {
      timed("terrain_blur_h", [&] {
        reference::terrainBlurPass(plan_.full, radius, 1, 0, smooth.data(), scratch.data());
      });
      timed("terrain_blur_v", [&] {
        reference::terrainBlurPass(plan_.full, radius, 0, 1, scratch.data(), smooth.data());
      });
    }
    const std::vector<float> scene = depth_;
    timed("terrain_combine", [&] {
      reference::combineTerrain(plan_.full, scene.data(), raw.data(), smooth.data(), depth_.data(),
                                normals_in);
    });
  }

  void upsample() {
    if (upsampled_) return;
    timed("upsample", [&] {
      reference::upsample(plan_.full, work_ao_, work_depth_, depth_.data(), ao_.data());
    });
    upsampled_ = true;
  }

  template <typename F>
  void timed(const char* name, F&& work) {
    const auto start = std::chrono::steady_clock::now();
    work();
    const std::chrono::duration<double, std::milli> ms = std::chrono::steady_clock::now() - start;
    timings_.push_back({name, ms.count()});
  }

  FramePlan plan_;
  bool upsampled_ = true;
  std::vector<float> depth_;  // full resolution, after the double-depth combine
  std::vector<glm::vec3> normals_in_;
  std::vector<float> half_depth_, half_ao_;  // r_half_scale_ssao
  std::vector<glm::vec3> half_normals_in_;
  // At the resolution the SSAO passes run at: the full-resolution buffers or the half ones.
  size_t work_size_ = 0;
  const float* work_depth_ = nullptr;
  float* work_ao_ = nullptr;
  std::vector<glm::vec3> work_normals_;
  std::vector<float> ao_;  // full resolution
  std::vector<KernelTiming> timings_;
};

}  // namespace

std::unique_ptr<SSAOEffect> makeReferenceEffect(int width, int height) {
  return std::make_unique<ReferenceEffect>(width, height);
}

}  // namespace ssao
