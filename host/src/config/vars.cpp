#include "ssao/vars.hpp"

#include "config/parse_number.hpp"
#include "ssao/error.hpp"
#include "ssao/method.hpp"

namespace ssao {
namespace {

// Gives the three variables of r_ssao_quality the row of `level` (in range).
void applyQualityRow(ConfigVars& vars, int level) {
  const QualityLevel& row = kQualityLevels[level];
  vars.r_ssao_method = row.r_ssao_method;
  vars.r_half_scale_ssao = row.r_half_scale_ssao;
  vars.r_optimized_ssao = row.r_optimized_ssao;
  vars.quality_row_applied = level;
}

}  // namespace

// r_ssao_method's range is the method table's.
const std::vector<ConfigVarSpec>& configVarSpecs() {
  static const std::vector<ConfigVarSpec> specs = {
      {"r_ssao_method", &ConfigVars::r_ssao_method, methods().front().id, methods().back().id},
      {"r_half_scale_ssao", &ConfigVars::r_half_scale_ssao, 0, 1},
      {"r_optimized_ssao", &ConfigVars::r_optimized_ssao, 0, 1},
      {"r_ssao_quality", &ConfigVars::r_ssao_quality, 0, kQualityLevelCount - 1},
      {"r_double_depth_ssao", &ConfigVars::r_double_depth_ssao, 0, 1},
      {"r_gtao_quality", &ConfigVars::r_gtao_quality, 0, kGtaoQualityCount - 1},
      {"r_ssao_ray_count", &ConfigVars::r_ssao_ray_count, 0, kMaxRayCount},
      {"r_ssao_step_count", &ConfigVars::r_ssao_step_count, 0, kMaxStepCount},
      {"r_ssao_near_step_count", &ConfigVars::r_ssao_near_step_count, -1, kMaxNearStepCount},
      {"r_ssao_first_look", &ConfigVars::r_ssao_first_look, 0, 1},
  };
  return specs;
}

ConfigVars resolved(const ConfigVars& vars) {
  const int level = vars.r_ssao_quality;
  if (level < 0 || level >= kQualityLevelCount)
    throw Error("r_ssao_quality = " + std::to_string(level) + " is outside [0, " +
                std::to_string(kQualityLevelCount - 1) + "]");
  ConfigVars out = vars;
  if (level != vars.quality_row_applied) applyQualityRow(out, level);
  return out;
}

bool setConfigVar(ConfigVars& vars, const std::string& name, const std::string& value) {
  for (const ConfigVarSpec& v : configVarSpecs()) {
    if (name != v.name) continue;
    long parsed = parseInteger(value, name);
    // Booleans in the engine's style: any non-zero value enables.
    if (v.min == 0 && v.max == 1 && parsed != 0) parsed = 1;
    if (parsed < v.min || parsed > v.max)
      throw Error(name + " = " + value + " is outside [" + std::to_string(v.min) + ", " +
                  std::to_string(v.max) + "]");
    // A level assigned by hand comes first: its row, then this variable.
    const int level = vars.r_ssao_quality;
    if (level != vars.quality_row_applied && level >= 0 && level < kQualityLevelCount)
      applyQualityRow(vars, level);
    vars.*v.member = static_cast<int>(parsed);
    if (v.member == &ConfigVars::r_ssao_quality) applyQualityRow(vars, static_cast<int>(parsed));
    return true;
  }
  return false;
}

std::vector<ConfigVarValue> configVarValues(const ConfigVars& vars) {
  std::vector<ConfigVarValue> out;
  for (const ConfigVarSpec& v : configVarSpecs()) out.push_back({v.name, vars.*v.member});
  return out;
}

}  // namespace ssao
