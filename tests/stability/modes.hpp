#pragma once
// The columns of the stability table: each method of the method table with its own settings
// instance's blur, then the modes of the default method (half scale, optimized randomization,
// no blur, double depth).
#include <string>
#include <vector>

#include "ssao/method.hpp"
#include "ssao/settings.hpp"
#include "ssao/vars.hpp"

namespace ssao::stability {

struct Mode {
  std::string name;  // the column, e.g. "SSM_HQ", "half scale"
  ConfigVars vars;
  bool blur = true;      // the instance's BlurPassCount and BlurTapCount, else no blur
  bool terrain = false;  // r_double_depth_ssao: needs the frame's terrain depth
};

const std::vector<Mode>& modes();
const Mode& modeNamed(const std::string& name);

// Neutral settings (ssao::neutralSSAOSettings: physical AO within `radius`) with the blur of the
// mode's settings instance, or none.
SSAOSettings modeSettings(const Mode& mode, float radius);

}  // namespace ssao::stability
