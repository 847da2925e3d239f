#include "ssao/effect.hpp"

#include <string>

#include "ssao/error.hpp"

namespace ssao {

SSAOEffect::SSAOEffect(int width, int height) : width_(width), height_(height) {
  if (width < 1 || height < 1 || width > kMaxImageSide || height > kMaxImageSide)
    throw Error("image size " + std::to_string(width) + "x" + std::to_string(height) +
                " is outside 1.." + std::to_string(kMaxImageSide) + " per side");
}

FramePlan SSAOEffect::planFrame(const FrameInput& frame, const SSAOSettings& settings,
                                const ConfigVars& vars) const {
  if (frame.width != width_ || frame.height != height_)
    throw Error("frame is " + std::to_string(frame.width) + "x" + std::to_string(frame.height) +
                " but the effect was made for " + std::to_string(width_) + "x" +
                std::to_string(height_));
  if (!frame.depth) throw Error("frame has no depth buffer");
  if (!(frame.sky_depth > 0.0f)) throw Error("sky depth threshold must be > 0");
  validate(settings);
  if (vars.r_double_depth_ssao && !frame.terrain_depth)
    throw Error("r_double_depth_ssao needs a terrain depth buffer (--terrain-depth CH)");

  FramePlan plan;
  plan.off = vars.r_ssao_quality == kQualityOff;
  plan.double_depth = vars.r_double_depth_ssao != 0;
  plan.half = vars.r_half_scale_ssao != 0;
  plan.full = screenArgs(frame.camera, width_, height_, frame.sky_depth);
  plan.work = plan.half ? halfScreen(plan.full) : plan.full;
  plan.normals = {frame.normals != nullptr, normalsToView(frame)};
  const RayMarch march = rayMarchFor(vars);
  validate(march);
  plan.raycast = raycastArgs(settings, march, frame.seed);
  plan.detail = usesDetailPath(vars, settings);
  if (plan.detail) plan.detail_args = detailArgs(settings, detailRayMarch(vars), frame.seed);
  return plan;
}

glm::mat3 normalsToView(const FrameInput& frame) {
  return frame.normal_space == NormalSpace::World ? worldToCameraRotation(frame.camera)
                                                  : glm::mat3(1.0f);
}

}  // namespace ssao
