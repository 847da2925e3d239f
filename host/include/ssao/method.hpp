#pragma once
#include <glm/glm.hpp>
#include <vector>

#include "ssao/settings.hpp"
#include "ssao/vars.hpp"

namespace ssao {

// How the ray-casting pass samples, per method. Not part of SSAOSettings: the specification
// ties ray counts to r_ssao_method ("casts more rays") rather than to a settings field.
struct RayMarch {
  int ray_count;          // directions per pixel (compile-time constant in the kernel)
  int step_count;         // depth-buffer tests per ray, evenly spaced over the radius
  float thickness_scale;  // occluder thickness, in radii: a step behind the visible surface
                          // by more than this is not evidence of an occluder (halo control)
  float normal_bias;      // ray origin offset along the normal, in radii (self-occlusion)
  float depth_epsilon;    // relative depth tolerance of the occlusion tests (behind the
                          // visible surface; visible point above the tangent plane)
  bool tiled = false;     // r_optimized_ssao: rotation and jitter from a 4x4 tile
};

constexpr int kMaxRayCount = 64;
constexpr int kMaxStepCount = 32;

RayMarch rayMarchFor(const ConfigVars& vars);
// The detail path's sampling (SSM_HQ with DetailPathEnable); r_optimized_ssao applies too.
RayMarch detailRayMarch(const ConfigVars& vars);
// Whether the frame runs the detail path: SSM_HQ and DetailPathEnable.
bool usesDetailPath(const ConfigVars& vars, const SSAOSettings& settings);

// Throws ssao::Error when a count or scale is outside its documented range.
void validate(const RayMarch& march);

// `count` unit directions in tangent space (z along the normal), cosine-distributed and
// stratified: a Fibonacci spiral on the unit disk lifted onto the hemisphere (Malley's method),
// so equal weights give the cosine-weighted integral. w = 0.
std::vector<glm::vec4> cosineDirections(int count);

// AO for b = 0..ray_count blocked rays: clamp(brightness * (1 - b / ray_count)^contrast, 0, 1).
// The visibility takes only these values, so the tone curve is applied exactly by lookup.
std::vector<float> toneTable(int ray_count, float brightness, float contrast);

// Spatial weights of the depth-aware blur, index 0..taps: exp(-i^2 / (2 sigma^2)) with
// sigma = taps / 2 pixels.
std::vector<float> blurSpatialWeights(int taps);

// The settings instance a method starts from.
const SSAOSettings& settingsFor(const ConfigVars& vars);

}  // namespace ssao
