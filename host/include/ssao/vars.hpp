#pragma once
#include <string>
#include <vector>

#include "ssao/export.hpp"

SSAO_PUBLIC_BEGIN
namespace ssao {

// r_ssao_method values (the method table, ssao/method.hpp, has one row each).
constexpr int SSM_DEFAULT = 1;
constexpr int SSM_HQ = 2;
constexpr int SSM_GTAO = 3;  // beyond the specification: horizon-based AO (cl/gtao.cl)

// r_ssao_quality: what each level of an options menu sets among the other variables (how and
// when, see ConfigVars).
struct QualityLevel {
  const char* name;
  int r_ssao_method, r_half_scale_ssao, r_optimized_ssao;  // level 0 ("off") skips the effect
};
constexpr QualityLevel kQualityLevels[] = {
    {"off", SSM_DEFAULT, 0, 0},  // AO = 1 everywhere, no kernel runs
    {"low", SSM_DEFAULT, 1, 1},  // half resolution, half the rays in a 4x4 tiled pattern
    {"medium", SSM_DEFAULT, 1, 0}, {"high", SSM_DEFAULT, 0, 0},  // the default
    {"ultra", SSM_HQ, 0, 0},                                     // more rays and the detail path
};
constexpr int kQualityOff = 0;
constexpr int kQualityDefault = 3;  // "high"
constexpr int kQualityLevelCount = sizeof(kQualityLevels) / sizeof(kQualityLevels[0]);

// The config variables of the effect, named as in the specification: the user's values, set by
// hand or by name (setConfigVar). r_ssao_method, r_half_scale_ssao and r_optimized_ssao start
// from the default level's row of kQualityLevels.
//
// r_ssao_quality's row gives those three its values when the level is set, and a later set of
// one of them overrides it:
// - setConfigVar(vars, "r_ssao_quality", ...) applies the row at once, so the order of the
//   sets decides (--set r_ssao_quality=1 --set r_half_scale_ssao=0: low at full resolution);
// - a level assigned by hand (vars.r_ssao_quality = 1) is applied by resolved(vars), which
//   the planner runs on every frame, or by the next setConfigVar: the row then overrides the
//   three fields whatever they hold. To override the row by hand, resolve first:
//   vars = resolved(vars), then assign. Assigning the level whose row the fields already
//   follow (quality_row_applied; the default level at first) changes nothing.
// So a field set by hand renders the same frame as setConfigVar of the same value.
struct ConfigVars {
  // which method, and which SSAOSettings instance
  int r_ssao_method = kQualityLevels[kQualityDefault].r_ssao_method;
  // non-zero: render SSAO into a half-resolution buffer
  int r_half_scale_ssao = kQualityLevels[kQualityDefault].r_half_scale_ssao;
  // non-zero: cheaper ray randomization
  int r_optimized_ssao = kQualityLevels[kQualityDefault].r_optimized_ssao;
  int r_ssao_quality = kQualityDefault;  // quality level of an options menu (kQualityLevels)
  int r_double_depth_ssao = 0;           // non-zero: blurred terrain depth under the other geometry
  // Beyond the specification: the slices x steps of SSM_GTAO, 0..3 = low, medium, high, ultra
  // (kGtaoQualities in ssao/method.hpp).
  int r_gtao_quality = 1;
  // Beyond the specification: the rays per pixel and the steps per ray of the ray-casting
  // methods' base pass, 0 = the method's own (r_optimized_ssao still halves the rays; the
  // detail path and SSM_GTAO keep theirs). For sweeps of speed against accuracy.
  int r_ssao_ray_count = 0;
  int r_ssao_step_count = 0;
  // Beyond the specification: the base pass's near steps per ray (RayMarch::near_step_count),
  // 0 = the method's own (two for SSM_DEFAULT and SSM_HQ, none at half scale), -1 = none.
  int r_ssao_near_step_count = 0;
  // Beyond the specification: non-zero: a ray casting of kFirstLookMinRays rays or more (the
  // base pass, the detail path) first casts one ray a pixel, and casts its own only in the tiles
  // with a ray that look found blocked near them; the others get what open rays give
  // (RayMarch::first_look).
  // 0: every tile is sampled that no bound proves open, and the output is that of the rays alone.
  int r_ssao_first_look = 1;

  // Not a config variable: the level whose row the three fields were last given (by
  // setConfigVar or resolved). resolved() applies r_ssao_quality's row when it differs.
  int quality_row_applied = kQualityDefault;
};

// The variables a frame renders with: `vars` with r_ssao_quality's row applied when the level
// was assigned by hand since its row was last applied (see ConfigVars). Idempotent; the planner
// and the method helpers (ssao/method.hpp) run it. Throws ssao::Error for an r_ssao_quality
// outside kQualityLevels.
ConfigVars resolved(const ConfigVars& vars);

// Sets a variable by name from text. Returns false when `name` is not a config variable;
// throws ssao::Error when the value does not parse or is out of range.
bool setConfigVar(ConfigVars& vars, const std::string& name, const std::string& value);

struct ConfigVarValue {
  std::string name;
  int value;
};
std::vector<ConfigVarValue> configVarValues(const ConfigVars& vars);

// The variables setConfigVar knows, in configVarValues' order, with their ranges (a boolean
// variable is [0, 1]: setConfigVar takes any non-zero value as 1).
struct ConfigVarSpec {
  const char* name;
  int ConfigVars::*member;
  int min, max;
};
const std::vector<ConfigVarSpec>& configVarSpecs();

}  // namespace ssao
SSAO_PUBLIC_END
