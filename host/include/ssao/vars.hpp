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

// The config variables of the effect, named as in the specification.
struct ConfigVars {
  int r_ssao_method = SSM_DEFAULT;  // which method, and which SSAOSettings instance
  int r_half_scale_ssao = 0;        // non-zero: render SSAO into a half-resolution buffer
  int r_optimized_ssao = 0;         // non-zero: cheaper ray randomization
  int r_ssao_quality = 3;           // quality level of an options menu (kQualityLevels)
  int r_double_depth_ssao = 0;      // non-zero: blurred terrain depth under the other geometry
  // Beyond the specification: the slices x steps of SSM_GTAO, 0..3 = low, medium, high, ultra
  // (kGtaoQualities in ssao/method.hpp).
  int r_gtao_quality = 1;
  // Beyond the specification: the rays per pixel and the steps per ray of the ray-casting
  // methods' base pass, 0 = the method's own (r_optimized_ssao still halves the rays; the
  // detail path and SSM_GTAO keep theirs). For sweeps of speed against accuracy.
  int r_ssao_ray_count = 0;
  int r_ssao_step_count = 0;
};

// r_ssao_quality: what each level of an options menu sets among the other variables. Setting
// r_ssao_quality applies its row; a variable set after it overrides the row's value.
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
constexpr int kQualityLevelCount = sizeof(kQualityLevels) / sizeof(kQualityLevels[0]);

// Sets a variable by name from text. Returns false when `name` is not a config variable;
// throws ssao::Error when the value does not parse or is out of range.
bool setConfigVar(ConfigVars& vars, const std::string& name, const std::string& value);

struct ConfigVarValue {
  std::string name;
  int value;
};
std::vector<ConfigVarValue> configVarValues(const ConfigVars& vars);

}  // namespace ssao
SSAO_PUBLIC_END
