#include "ssao/effect.hpp"

#include <string>

#include "ssao/error.hpp"

namespace ssao {

SSAOEffect::SSAOEffect(int width, int height) : width_(width), height_(height) {
  if (width < 1 || height < 1 || width > kMaxImageSide || height > kMaxImageSide)
    throw Error("image size " + std::to_string(width) + "x" + std::to_string(height) +
                " is outside 1.." + std::to_string(kMaxImageSide) + " per side");
}

void SSAOEffect::checkFrame(const FrameInput& frame, const SSAOSettings& settings,
                            const ConfigVars& vars) const {
  if (frame.width != width_ || frame.height != height_)
    throw Error("frame is " + std::to_string(frame.width) + "x" + std::to_string(frame.height) +
                " but the effect was made for " + std::to_string(width_) + "x" +
                std::to_string(height_));
  if (!frame.depth) throw Error("frame has no depth buffer");
  if (!(frame.sky_depth > 0.0f)) throw Error("sky depth threshold must be > 0");
  validate(settings);
  validate(rayMarchFor(vars));
  // Guard against a registry bypass: only the implemented method may reach the kernels.
  if (vars.r_half_scale_ssao || vars.r_optimized_ssao ||
      vars.r_ssao_quality || vars.r_double_depth_ssao)
    throw Error("this configuration of the config variables is not implemented yet");
}

glm::mat3 normalsToView(const FrameInput& frame) {
  return frame.normal_space == NormalSpace::World ? worldToCameraRotation(frame.camera)
                                                  : glm::mat3(1.0f);
}

}  // namespace ssao
