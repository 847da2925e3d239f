#pragma once
#include <string>
#include <vector>

namespace ssao {

// r_ssao_method values.
constexpr int SSM_DEFAULT = 1;
constexpr int SSM_HQ = 2;

// The config variables of the effect, named as in the specification.
struct ConfigVars {
  int r_ssao_method = SSM_DEFAULT;  // which method, and which SSAOSettings instance
  int r_half_scale_ssao = 0;        // non-zero: render SSAO into a half-resolution buffer
  int r_optimized_ssao = 0;         // non-zero: cheaper ray randomization
  int r_ssao_quality = 0;           // quality level chosen in an options menu
  int r_double_depth_ssao = 0;      // non-zero: blurred terrain depth under the other geometry
};

// Sets a variable by name from text. Returns false when `name` is not a config variable;
// throws ssao::Error when the value does not parse, is out of range, or selects behaviour
// this build does not implement ("not implemented yet": never silently ignored).
bool setConfigVar(ConfigVars& vars, const std::string& name, const std::string& value);

struct ConfigVarValue {
  std::string name;
  int value;
};
std::vector<ConfigVarValue> configVarValues(const ConfigVars& vars);

}  // namespace ssao
