#include <chrono>

#include "ssao/effect.hpp"
#include "ssao/reference.hpp"

namespace ssao {
namespace {

// The effect computed by the scalar C++ reference, with the same chain of passes as the
// OpenCL effect. Timings are host wall-clock milliseconds.
class ReferenceEffect final : public SSAOEffect {
 public:
  ReferenceEffect(int width, int height)
      : SSAOEffect(width, height),
        depth_(static_cast<size_t>(width) * height),
        normals_(depth_.size()),
        ao_(depth_.size()),
        scratch_(depth_.size()) {}

  void RenderSSAOEffect(const FrameInput& frame, const SSAOSettings& settings,
                        const ConfigVars& vars) override {
    checkFrame(frame, settings, vars);
    timings_.clear();
    depth_.assign(frame.depth, frame.depth + depth_.size());
    screen_ = screenArgs(frame.camera, width_, height_, frame.sky_depth);
    const NormalArgs normal_args{frame.normals != nullptr, normalsToView(frame)};
    const RayMarch march = rayMarchFor(vars);
    timed("normals", [&] {
      reference::normals(screen_, normal_args, depth_.data(), frame.normals, normals_.data());
    });
    timed("raycast", [&] {
      reference::raycast(screen_, raycastArgs(settings, march, frame.seed), depth_.data(),
                         normals_.data(), ao_.data());
    });
    if (usesDetailPath(vars, settings)) detailPass(frame, settings);
  }

  void detailPass(const FrameInput& frame, const SSAOSettings& settings) {  // see cl/raycast.cl
    timed("detail", [&] {
      reference::detail(screen_, detailArgs(settings, detailRayMarch(), frame.seed),
                        depth_.data(), normals_.data(), ao_.data());
    });
  }

  void BlurSSAO(const SSAOSettings& settings) override {
    validate(settings);
    const BlurArgs args = blurArgs(settings);
    for (int pass = 0; pass < settings.BlurPassCount; ++pass) {
      timed("blur_h", [&] {
        reference::blurPass(screen_, args, 1, 0, ao_.data(), depth_.data(), scratch_.data());
      });
      timed("blur_v", [&] {
        reference::blurPass(screen_, args, 0, 1, scratch_.data(), depth_.data(), ao_.data());
      });
    }
  }

  std::vector<float> ao() override { return ao_; }
  std::vector<KernelTiming> timings() override { return timings_; }
  std::string deviceName() const override { return "reference (scalar C++)"; }

 private:
  template <typename F>
  void timed(const char* name, F&& work) {
    const auto start = std::chrono::steady_clock::now();
    work();
    const std::chrono::duration<double, std::milli> ms = std::chrono::steady_clock::now() - start;
    timings_.push_back({name, ms.count()});
  }

  std::vector<float> depth_;
  std::vector<glm::vec3> normals_;
  std::vector<float> ao_, scratch_;
  ScreenArgs screen_;
  std::vector<KernelTiming> timings_;
};

}  // namespace

std::unique_ptr<SSAOEffect> makeReferenceEffect(int width, int height) {
  return std::make_unique<ReferenceEffect>(width, height);
}

}  // namespace ssao
