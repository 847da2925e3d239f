#pragma once
#include <string>
#include <utility>
#include <vector>

#include "ssao/export.hpp"
#include "ssao/settings.hpp"
#include "ssao/vars.hpp"

SSAO_PUBLIC_BEGIN
namespace ssao {

// How a ray-casting pass samples. Not part of SSAOSettings: the specification ties ray counts
// to r_ssao_method ("casts more rays") rather than to a settings field.
struct RayMarch {
  int ray_count;          // directions per pixel
  int step_count;         // depth-buffer tests per ray, evenly spaced over the radius
  float thickness_scale;  // occluder thickness, in radii: a step behind the visible surface
                          // by more than this is not evidence of an occluder (halo control)
  float normal_bias;      // ray origin offset along the normal, in radii (self-occlusion)
  float depth_epsilon;    // relative depth tolerance of the occlusion tests (behind the
                          // visible surface; visible point above the tangent plane)
  bool tiled = false;     // r_optimized_ssao: rotation and jitter from a 4x4 tile
  // > 0: a ray is blocked only if its blocking step least far behind the visible surface lies
  // less than this times the width of the object seen there behind it (0: off)
  float thin_width_scale = 0.0f;
  // Per ray, this many more steps evenly within near_reach radii, with the occluder thickness
  // scaled by near_reach too (cl/raycast.cl): they find gaps much narrower than the radius.
  int near_step_count = 0;
  float near_reach = 0.1f;
  // A first look (r_ssao_first_look): one ray a pixel first, and the full ray count only in
  // the tiles with a ray it found blocked within a tile of them (frame/plan.cpp).
  bool first_look = false;
};

// The first look pays where it saves more rays than its own one costs: from this many rays.
constexpr int kFirstLookMinRays = 6;

constexpr int kMaxNearStepCount = 4;

constexpr int kMaxRayCount = 64;
constexpr int kMaxStepCount = 32;

// How the horizon search of SSM_GTAO samples (cl/gtao.cl).
struct HorizonSearch {
  int slice_count;      // slices through the view vector per pixel
  int step_count;       // steps on each side of a slice
  float falloff;        // the horizon fades out over this outer fraction of the radius
  float thin_occluder;  // 0..1: how fast the horizon sinks back towards later, lower samples
  float depth_epsilon;  // relative: samples must lie this far above the tangent plane
};

// r_gtao_quality: slices x steps per side, as XeGTAO's presets.
struct GtaoQuality {
  const char* name;
  int slice_count, step_count;
};
constexpr GtaoQuality kGtaoQualities[] = {
    {"low", 1, 2}, {"medium", 2, 2}, {"high", 3, 3}, {"ultra", 9, 3}};
constexpr int kGtaoQualityCount = sizeof(kGtaoQualities) / sizeof(kGtaoQualities[0]);
constexpr int kMaxSliceCount = 16;

// What a method's AO pass is.
enum class Algorithm {
  RayCast,  // cl/raycast.cl: rays counted blocked or open (the specification's methods)
  Horizon,  // cl/gtao.cl: horizon angles integrated analytically
};

// One rendering method, one value of r_ssao_method: everything that differs between methods.
// The table (host/src/config/methods.cpp) is the single source of the variable's range, the
// presets of the CLI and the bench, the report's sampling block and the mode tests' list.
struct Method {
  int id;                        // the r_ssao_method value
  const char* name;              // its preset name (--preset)
  const char* spec_name;         // e.g. SSM_DEFAULT
  const char* summary;           // one line for usage texts and reports
  const SSAOSettings* settings;  // the SSAOSettings instance it starts from
  Algorithm algorithm;
  RayMarch rays;          // RayCast: the base ray casting
  RayMarch detail;        // RayCast: the detail path (with DetailPathEnable); ray_count 0: none
  HorizonSearch horizon;  // Horizon: its slices and steps come from r_gtao_quality
};

// Every method, by increasing id (ids are consecutive).
const std::vector<Method>& methods();
// The method of an r_ssao_method value; throws ssao::Error outside the table.
const Method& methodFor(int id);
// The method whose preset name is `name`, or null.
const Method* methodNamed(const std::string& name);
// "default|hq|...": the preset names, for usage texts and errors.
std::string presetNames();

// The helpers below read resolved(vars) (ssao/vars.hpp): a quality level assigned by hand counts.

// The settings instance of the frame's method (r_ssao_method).
const SSAOSettings& settingsFor(const ConfigVars& vars);

// The sampling the frame's variables select: the method's rays, with the counts of
// r_ssao_ray_count and r_ssao_step_count where they are non-zero (ray-casting methods only) and
// r_optimized_ssao's halving and tiling applied; the detail path's likewise, without the count
// overrides (ray_count 0 when it has none). Throws ssao::Error for an override out of range.
RayMarch rayMarchFor(const ConfigVars& vars);
RayMarch detailRayMarchFor(const ConfigVars& vars);
// Whether the frame runs the detail path: the method has one and DetailPathEnable is set.
bool usesDetailPath(const ConfigVars& vars, const SSAOSettings& settings);
// The horizon search the variables select (SSM_GTAO): the method's, at r_gtao_quality.
HorizonSearch horizonSearchFor(const ConfigVars& vars);

// Throw ssao::Error when a count or scale is outside its documented range.
void validate(const RayMarch& march);
void validate(const HorizonSearch& search);

// Settings and variables from a command line's choices, the same for every tool: the config
// variables of `sets` first (in order), then the preset (empty: the instance of r_ssao_method),
// then the SSAOSettings fields of `sets` in order. Throws ssao::Error naming a bad name or value.
struct EffectConfig {
  SSAOSettings settings;
  ConfigVars vars;
  std::string preset;  // the preset used
};
EffectConfig configure(const std::string& preset,
                       const std::vector<std::pair<std::string, std::string>>& sets);

}  // namespace ssao
SSAO_PUBLIC_END
