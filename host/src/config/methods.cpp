#include <algorithm>
#include <string>

#include "ssao/error.hpp"
#include "ssao/method.hpp"

namespace ssao {
namespace {

// Occluder thickness 0.35 R: the best total RMSE against Cycles over the three Blender
// fixtures among 0.25 .. 0.5 R (tests/test_blender_fixtures.cpp). Thicker registers solid
// occluders better (sphere on floor), thinner casts less halo behind thin ones (pillars).
// The origin bias and the depth epsilon keep flat and grazing surfaces free of self-occlusion.
constexpr RayMarch march(int ray_count, int step_count, float thin_width_scale = 0.0f,
                         int near_step_count = 0, float near_reach = 0.1f) {
  return {ray_count, step_count,       0.35f,           0.02f,     1e-3f,
          false,     thin_width_scale, near_step_count, near_reach};
}
// SSM_HQ's thin-occluder test (cl/widths.cl, cl/raycast.cl): a step blocks a ray only within
// twice the visible object's width behind it. Over data/ (ssao_accuracy, mean RMSE) HQ's legs
// 0.0815 -> 0.0390, all 0.0553 -> 0.0540, the solid scenes unchanged; scale 1 gave less. It
// costs a pass and a gather a ray, which SSM_DEFAULT keeps (docs/ACCURACY.md, fine detail).
constexpr float kThinWidthScale = 2.0f;
// The near steps (cl/raycast.cl), three a ray: within 0.1 R for SSM_DEFAULT, 0.06 R for SSM_HQ,
// none at half scale. Over data/ (ssao_accuracy, mean RMSE, fine scenes / all) Default 0.1272 ->
// 0.1024 / 0.0608 -> 0.0557 for 72 reads a pixel instead of 48 (two a ray: 0.1065 / 0.0566), HQ
// 0.0988 -> 0.0907 / 0.0540 -> 0.0524 (two within 0.07 R: 0.0918 / 0.0527, and HQ lost the panel to
// Default's three), no scene more than 3 % worse than before them (Default's fine_legs 1.7 %).
// HQ within 0.1 R and half scale with one a ray broke the stability suite's thresholds
// (near_plane, stairs) or lost a terrain 9 %: docs/ACCURACY.md, near steps, with the other
// counts, reaches and ways measured.
constexpr int kNearSteps = 3;
constexpr float kHQNearReach = 0.06f;
constexpr RayMarch kNone = {0, 0, 0.0f, 0.0f, 0.0f};
constexpr HorizonSearch kNoHorizon = {0, 0, 0.0f, 0.0f, 0.0f};

// The method table: one row per r_ssao_method value.
std::vector<Method> methodTable() {
  return {
      {SSM_DEFAULT, "default", "SSM_DEFAULT", "8 rays x 6 steps + 3 near steps",
       &kDefaultSSAOSettings, Algorithm::RayCast, march(8, 6, 0.0f, kNearSteps), kNone, kNoHorizon},
      {SSM_HQ, "hq", "SSM_HQ",
       "16 rays x 8 steps + 3 near steps + the detail path (8 rays x 4 steps), thin occluders by "
       "their width",
       &kHQSSAOSettings, Algorithm::RayCast,
       march(16, 8, kThinWidthScale, kNearSteps, kHQNearReach), march(8, 4, kThinWidthScale),
       kNoHorizon},
      // Beyond the specification (cl/gtao.cl). Against ground truth (ssao_accuracy, Medium,
      // mean RMSE over data/): a near-hard cutoff at the radius (falloff over its outer 2 %)
      // beat 0.1, 0.2 and 0.5, like the binary visibility within R it estimates; the
      // thin-occluder decay 0.25 beat 0, 0.5 and 1 (0.0788 against 0.0804 without it).
      {SSM_GTAO,
       "gtao",
       "SSM_GTAO",
       "horizon-based (GTAO), slices x steps by r_gtao_quality",
       &kDefaultSSAOSettings,
       Algorithm::Horizon,
       kNone,
       kNone,
       {0, 0, 0.02f, 0.25f, 1e-3f}},
  };
}

// r_optimized_ssao: half the rays per pixel; the 4x4 tile of rotations makes up for it after
// the blur.
RayMarch optimized(RayMarch m) {
  m.ray_count = std::max(1, m.ray_count / 2);
  m.tiled = true;
  return m;
}

// r_ssao_ray_count, r_ssao_step_count, r_ssao_near_step_count: a value of 0 keeps the method's
// count; any other in [min, max] replaces it.
int countOverride(int value, int method_count, int min, int max, const char* name) {
  if (value < min || value > max)
    throw Error(std::string(name) + " = " + std::to_string(value) + " is outside [" +
                std::to_string(min) + ", " + std::to_string(max) + "]");
  return value != 0 ? value : method_count;
}

}  // namespace

const std::vector<Method>& methods() {
  static const std::vector<Method> table = methodTable();
  return table;
}

const Method& methodFor(int id) {
  for (const Method& m : methods())
    if (m.id == id) return m;
  throw Error("r_ssao_method = " + std::to_string(id) + " is not a method (" + presetNames() + ")");
}

const Method* methodNamed(const std::string& name) {
  for (const Method& m : methods())
    if (name == m.name) return &m;
  return nullptr;
}

std::string presetNames() {
  std::string names;
  for (const Method& m : methods()) names += (names.empty() ? "" : "|") + std::string(m.name);
  return names;
}

const SSAOSettings& settingsFor(const ConfigVars& vars) {
  return *methodFor(resolved(vars).r_ssao_method).settings;
}

RayMarch rayMarchFor(const ConfigVars& user_vars) {
  const ConfigVars vars = resolved(user_vars);
  const Method& method = methodFor(vars.r_ssao_method);
  RayMarch m = method.rays;
  if (method.algorithm == Algorithm::RayCast) {
    m.ray_count =
        countOverride(vars.r_ssao_ray_count, m.ray_count, 0, kMaxRayCount, "r_ssao_ray_count");
    m.step_count =
        countOverride(vars.r_ssao_step_count, m.step_count, 0, kMaxStepCount, "r_ssao_step_count");
    // At half scale the method's own near steps are none (kNearSteps); -1 is none.
    const int own_near = vars.r_half_scale_ssao ? 0 : m.near_step_count;
    m.near_step_count = std::max(0, countOverride(vars.r_ssao_near_step_count, own_near, -1,
                                                  kMaxNearStepCount, "r_ssao_near_step_count"));
  }
  if (vars.r_optimized_ssao && method.algorithm == Algorithm::RayCast) m = optimized(m);
  m.first_look = method.algorithm == Algorithm::RayCast && vars.r_ssao_first_look != 0 &&
                 m.ray_count >= kFirstLookMinRays;
  return m;
}

RayMarch detailRayMarchFor(const ConfigVars& user_vars) {
  const ConfigVars vars = resolved(user_vars);
  RayMarch m = methodFor(vars.r_ssao_method).detail;
  if (vars.r_optimized_ssao && m.ray_count > 0) m = optimized(m);
  m.first_look = vars.r_ssao_first_look != 0 && m.ray_count >= kFirstLookMinRays;
  return m;
}

bool usesDetailPath(const ConfigVars& vars, const SSAOSettings& settings) {
  return methodFor(resolved(vars).r_ssao_method).detail.ray_count > 0 &&
         settings.DetailPathEnable != 0;
}

HorizonSearch horizonSearchFor(const ConfigVars& user_vars) {
  const ConfigVars vars = resolved(user_vars);
  HorizonSearch h = methodFor(vars.r_ssao_method).horizon;
  const int q = vars.r_gtao_quality;
  if (q < 0 || q >= kGtaoQualityCount)
    throw Error("r_gtao_quality = " + std::to_string(q) + " is outside [0, " +
                std::to_string(kGtaoQualityCount - 1) + "]");
  h.slice_count = kGtaoQualities[q].slice_count;
  h.step_count = kGtaoQualities[q].step_count;
  return h;
}

void validate(const HorizonSearch& h) {
  auto fail = [](const std::string& what) { throw Error("horizon search: " + what); };
  if (h.slice_count < 1 || h.slice_count > kMaxSliceCount)
    fail("slice_count must be in [1, " + std::to_string(kMaxSliceCount) + "]");
  if (h.step_count < 1 || h.step_count > kMaxStepCount)
    fail("step_count must be in [1, " + std::to_string(kMaxStepCount) + "]");
  if (!(h.falloff > 0.0f && h.falloff <= 1.0f)) fail("falloff must be in (0, 1]");
  if (!(h.thin_occluder >= 0.0f && h.thin_occluder <= 1.0f))
    fail("thin_occluder must be in [0, 1]");
  if (!(h.depth_epsilon >= 0.0f && h.depth_epsilon < 1.0f)) fail("depth_epsilon must be in [0, 1)");
}

void validate(const RayMarch& m) {
  auto fail = [](const std::string& what) { throw Error("ray march: " + what); };
  if (m.ray_count < 1 || m.ray_count > kMaxRayCount)
    fail("ray_count must be in [1, " + std::to_string(kMaxRayCount) + "]");
  if (m.step_count < 1 || m.step_count > kMaxStepCount)
    fail("step_count must be in [1, " + std::to_string(kMaxStepCount) + "]");
  if (!(m.thickness_scale > 0.0f && m.thickness_scale <= 1e6f))
    fail("thickness_scale must be in (0, 1e6]");
  if (!(m.normal_bias >= 0.0f && m.normal_bias < 1.0f)) fail("normal_bias must be in [0, 1)");
  if (!(m.depth_epsilon >= 0.0f && m.depth_epsilon < 1.0f)) fail("depth_epsilon must be in [0, 1)");
  if (!(m.thin_width_scale >= 0.0f && m.thin_width_scale <= 1e6f))
    fail("thin_width_scale must be in [0, 1e6]");
  if (m.near_step_count < 0 || m.near_step_count > kMaxNearStepCount)
    fail("near_step_count must be in [0, " + std::to_string(kMaxNearStepCount) + "]");
  if (!(m.near_reach > 0.0f && m.near_reach <= 1.0f)) fail("near_reach must be in (0, 1]");
}

EffectConfig configure(const std::string& preset,
                       const std::vector<std::pair<std::string, std::string>>& sets) {
  EffectConfig c;
  std::vector<std::pair<std::string, std::string>> field_sets;
  for (const auto& set : sets)
    if (!setConfigVar(c.vars, set.first, set.second)) field_sets.push_back(set);
  const Method* chosen =
      preset.empty() ? &methodFor(resolved(c.vars).r_ssao_method) : methodNamed(preset);
  if (!chosen) throw Error("preset must be one of " + presetNames() + ", not '" + preset + "'");
  c.preset = chosen->name;
  c.settings = *chosen->settings;
  for (const auto& [name, value] : field_sets)
    if (!setSettingsField(c.settings, name, value))
      throw Error("unknown name '" + name + "' (not an SSAOSettings field nor a config variable)");
  return c;
}

}  // namespace ssao
