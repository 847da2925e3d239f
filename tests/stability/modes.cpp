#include "modes.hpp"

#include <stdexcept>

namespace ssao::stability {

const std::vector<Mode>& modes() {
  static const std::vector<Mode> all = [] {
    std::vector<Mode> m;
    for (const Method& method : methods()) {
      Mode mode;
      mode.name = method.spec_name;
      mode.vars.r_ssao_method = method.id;
      m.push_back(mode);
    }
    Mode half;
    half.name = "half scale";
    half.vars.r_half_scale_ssao = 1;
    Mode optimized;
    optimized.name = "optimized";
    optimized.vars.r_optimized_ssao = 1;
    Mode unblurred;
    unblurred.name = "no blur";
    unblurred.blur = false;
    Mode double_depth;
    double_depth.name = "double depth";
    double_depth.vars.r_double_depth_ssao = 1;
    double_depth.terrain = true;
    m.insert(m.end(), {half, optimized, unblurred, double_depth});
    return m;
  }();
  return all;
}

const Mode& modeNamed(const std::string& name) {
  for (const Mode& m : modes())
    if (m.name == name) return m;
  throw std::logic_error("no mode named " + name);
}

SSAOSettings modeSettings(const Mode& mode, float radius) {
  const SSAOSettings& instance = settingsFor(mode.vars);
  const SSAOSettings s = neutralSSAOSettings(radius, instance);
  return mode.blur ? withBlurOf(s, instance) : s;
}

}  // namespace ssao::stability
