#include "ssao/method.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "ssao/error.hpp"

namespace ssao {

RayMarch rayMarchFor(const ConfigVars& vars) {
  // Occluder thickness 0.35 R: the best total RMSE against Cycles over the three Blender
  // fixtures among 0.25 .. 0.5 R (tests/test_blender_fixtures.cpp). Thicker registers solid
  // occluders better (sphere on floor), thinner casts less halo behind thin ones (pillars).
  RayMarch m = vars.r_ssao_method == SSM_HQ ? RayMarch{16, 8, 0.35f, 0.02f, 1e-3f}
                                            : RayMarch{8, 6, 0.35f, 0.02f, 1e-3f};
  if (vars.r_optimized_ssao) {
    // Half the rays per pixel; the 4x4 tile of rotations makes up for it after the blur.
    m.ray_count = std::max(1, m.ray_count / 2);
    m.tiled = true;
  }
  return m;
}

RayMarch detailRayMarch(const ConfigVars& vars) {
  RayMarch m{8, 4, 0.35f, 0.02f, 1e-3f};
  if (vars.r_optimized_ssao) {
    m.ray_count /= 2;
    m.tiled = true;
  }
  return m;
}

bool usesDetailPath(const ConfigVars& vars, const SSAOSettings& settings) {
  return vars.r_ssao_method == SSM_HQ && settings.DetailPathEnable != 0;
}

void validate(const RayMarch& m) {
  auto fail = [](const std::string& what) { throw Error("ray march: " + what); };
  if (m.ray_count < 1 || m.ray_count > kMaxRayCount)
    fail("ray_count must be in [1, " + std::to_string(kMaxRayCount) + "]");
  if (m.step_count < 1 || m.step_count > kMaxStepCount)
    fail("step_count must be in [1, " + std::to_string(kMaxStepCount) + "]");
  if (!(m.thickness_scale > 0.0f && m.thickness_scale <= 1e6f)) fail("thickness_scale must be > 0");
  if (!(m.normal_bias >= 0.0f && m.normal_bias < 1.0f)) fail("normal_bias must be in [0, 1)");
  if (!(m.depth_epsilon >= 0.0f && m.depth_epsilon < 1.0f)) fail("depth_epsilon must be in [0, 1)");
}

std::vector<glm::vec4> cosineDirections(int count) {
  const double golden_angle = M_PI * (3.0 - std::sqrt(5.0));
  std::vector<glm::vec4> dirs;
  dirs.reserve(count);
  for (int i = 0; i < count; ++i) {
    const double r2 = (i + 0.5) / count;  // equal-area rings on the disk
    const double r = std::sqrt(r2);
    const double phi = i * golden_angle;
    dirs.emplace_back(static_cast<float>(r * std::cos(phi)), static_cast<float>(r * std::sin(phi)),
                      static_cast<float>(std::sqrt(1.0 - r2)), 0.0f);
  }
  return dirs;
}

std::vector<float> toneTable(int ray_count, float brightness, float contrast) {
  std::vector<float> table;
  for (int b = 0; b <= ray_count; ++b) {
    const double visibility = 1.0 - static_cast<double>(b) / ray_count;
    const double v = brightness * std::pow(visibility, static_cast<double>(contrast));
    table.push_back(static_cast<float>(std::clamp(v, 0.0, 1.0)));
  }
  return table;
}

std::vector<float> blurSpatialWeights(int taps) {
  const double sigma = 0.5 * taps;
  std::vector<float> w;
  for (int i = 0; i <= taps; ++i)
    w.push_back(static_cast<float>(std::exp(-i * i / (2 * sigma * sigma))));
  return w;
}

const SSAOSettings& settingsFor(const ConfigVars& vars) {
  return vars.r_ssao_method == SSM_HQ ? kHQSSAOSettings : kDefaultSSAOSettings;
}

}  // namespace ssao
