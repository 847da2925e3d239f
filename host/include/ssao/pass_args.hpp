#pragma once
#include <glm/glm.hpp>

#include "ssao/camera.hpp"
#include "ssao/method.hpp"
#include "ssao/settings.hpp"

namespace ssao {

// Arguments of the per-pixel passes, shared by the OpenCL kernels and the C++ reference so the
// two are driven by exactly the same numbers.

// Sky/background: any depth that is not finite, <= 0, or >= this threshold (Cycles writes
// 1e10 for the background, EEVEE 65504: pass a lower threshold for the latter).
constexpr float kDefaultSkyDepth = 1e9f;

struct ScreenArgs {
  int width = 0;
  int height = 0;
  glm::vec2 scale{1.0f};  // see screenScale()
  bool ortho = false;
  float sky_depth = kDefaultSkyDepth;
};

ScreenArgs screenArgs(const Camera& camera, int width, int height, float sky_depth);

// The half-resolution screen of r_half_scale_ssao: ceil(w/2) x ceil(h/2), same camera. Each
// half-resolution pixel stands for its 2x2 block (see cl/resample.cl).
ScreenArgs halfScreen(const ScreenArgs& full);

// Upsample: half-resolution samples within this relative depth of the pixel's are blended.
constexpr float kUpsampleDepthTolerance = 0.05f;

// Double depth: the terrain blur (cl/terrain.cl) spans the AO radius in world units with
// kTerrainBlurTaps taps each side, kTerrainBlurPasses times (h then v); a pair of taps whose
// mean inverse depth is more than 1 / kTerrainBlurSensitivity off the centre's is left out. An
// object must be in front of the terrain by kTerrainEpsilon (relative) to keep its own depth.
constexpr int kTerrainBlurTaps = 8;
constexpr int kTerrainBlurPasses = 1;
constexpr float kTerrainBlurSensitivity = 2.0f;
constexpr float kTerrainEpsilon = 1e-3f;

struct NormalArgs {
  bool has_input = false;   // use the renderer's normals where they are usable
  glm::mat3 to_view{1.0f};  // rotation of the input normals into view space
};

struct RaycastArgs {
  float radius, depth_range, expand_start, expand_coef, brightness, contrast;
  RayMarch march;
  unsigned int seed;
};

RaycastArgs raycastArgs(const SSAOSettings& settings, const RayMarch& march, unsigned int seed);

// The detail path of SSM_HQ: a ray casting with the Detail* settings, mixed in by
// DetailStrength and faded with depth by DetailFadeOut (see cl/raycast.cl).
struct DetailArgs {
  RaycastArgs rays;  // brightness/contrast unused: the detail factor multiplies the toned AO
  float strength, fade_out;
};

DetailArgs detailArgs(const SSAOSettings& settings, const RayMarch& march, unsigned int seed);

struct BlurArgs {
  int taps;
  float strength, depth_sensitivity;
};

BlurArgs blurArgs(const SSAOSettings& settings);

}  // namespace ssao
