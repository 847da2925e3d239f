#include "ssao/vars.hpp"

#include "config/parse_number.hpp"
#include "ssao/error.hpp"
#include "ssao/method.hpp"

namespace ssao {
namespace {

struct VarSpec {
  const char* name;
  int ConfigVars::*member;
  int min, max;
};

// r_ssao_method's range is the method table's.
const std::vector<VarSpec>& varSpecs() {
  static const std::vector<VarSpec> specs = {
      {"r_ssao_method", &ConfigVars::r_ssao_method, methods().front().id, methods().back().id},
      {"r_half_scale_ssao", &ConfigVars::r_half_scale_ssao, 0, 1},
      {"r_optimized_ssao", &ConfigVars::r_optimized_ssao, 0, 1},
      {"r_ssao_quality", &ConfigVars::r_ssao_quality, 0, kQualityLevelCount - 1},
      {"r_double_depth_ssao", &ConfigVars::r_double_depth_ssao, 0, 1},
      {"r_gtao_quality", &ConfigVars::r_gtao_quality, 0, kGtaoQualityCount - 1},
      {"r_ssao_ray_count", &ConfigVars::r_ssao_ray_count, 0, kMaxRayCount},
      {"r_ssao_step_count", &ConfigVars::r_ssao_step_count, 0, kMaxStepCount},
  };
  return specs;
}

}  // namespace

bool setConfigVar(ConfigVars& vars, const std::string& name, const std::string& value) {
  for (const VarSpec& v : varSpecs()) {
    if (name != v.name) continue;
    long parsed = parseInteger(value, name);
    // Booleans in the engine's style: any non-zero value enables.
    if (v.min == 0 && v.max == 1 && parsed != 0) parsed = 1;
    if (parsed < v.min || parsed > v.max)
      throw Error(name + " = " + value + " is outside [" + std::to_string(v.min) + ", " +
                  std::to_string(v.max) + "]");
    vars.*v.member = static_cast<int>(parsed);
    if (v.member == &ConfigVars::r_ssao_quality) {
      const QualityLevel& level = kQualityLevels[parsed];
      vars.r_ssao_method = level.r_ssao_method;
      vars.r_half_scale_ssao = level.r_half_scale_ssao;
      vars.r_optimized_ssao = level.r_optimized_ssao;
    }
    return true;
  }
  return false;
}

std::vector<ConfigVarValue> configVarValues(const ConfigVars& vars) {
  std::vector<ConfigVarValue> out;
  for (const VarSpec& v : varSpecs()) out.push_back({v.name, vars.*v.member});
  return out;
}

}  // namespace ssao
