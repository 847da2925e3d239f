#include <string>

#include "suite.hpp"

namespace ssao::stability {

std::vector<Case> allCases() {
  std::vector<Case> all;
  for (auto&& group :
       {discontinuityCases(), thinOccluderCases(), grazingCases(), screenEdgeCases(),
        farFieldCases(), temporalCases(), noiseCases(), resolutionCases(), extremeCases()})
    all.insert(all.end(), group.begin(), group.end());
  return all;
}

std::vector<Limit> everyMode(double ssm_default, double ssm_hq, double ssm_gtao, double half_scale,
                             double optimized, double no_blur) {
  return {{"SSM_DEFAULT", ssm_default}, {"SSM_HQ", ssm_hq},       {"SSM_GTAO", ssm_gtao},
          {"half scale", half_scale},   {"optimized", optimized}, {"no blur", no_blur}};
}

void buildEveryMode(Context& context) {
  const Frame& f = sceneFrame(context, "stability/bumpy_terrain", 64, 36, 1);
  for (const Mode& m : modes()) context.run(f, m);
}

Case validityCase(const std::string& group) {
  std::vector<Limit> limits;
  for (const Mode& m : modes()) limits.push_back({m.name, 0.0});
  return {group,
          "every frame above",
          "pixels non-finite, outside [0, 1], or sky not exactly 1",
          Bound::AtMost,
          limits,
          [](Context& c, const Mode& m) { return static_cast<double>(c.invalidPixels(m.name)); }};
}

}  // namespace ssao::stability
