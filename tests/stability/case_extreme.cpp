// Extreme settings on contact (320 x 180) and foreground_wall: a radius of 10^-4 and 10^4 of
// the scene's, every blur tap and pass, zero strengths, DepthRange 0.01 and 100. Every output
// must be valid (the validity row) and do what README.md's settings table documents for it.
#include <algorithm>
#include <cmath>

#include "leak.hpp"
#include "pixels.hpp"

namespace ssao::stability {
namespace {

const Frame& contactFrame(Context& context) {
  return sceneFrame(context, "contact", 320, 180, 64);
}

double rmse(const Frame& f, const std::vector<float>& ao) {
  return std::sqrt(meanOver(interiorMask(f), [&](size_t i) {
    const double e = ao[i] - f.render.ao[i];
    return e * e;
  }));
}

// Largest |a - b| over the geometry.
double largestDifference(const Frame& f, const std::vector<float>& a, const std::vector<float>& b) {
  double worst = 0.0;
  for (size_t i = 0; i < a.size(); ++i)
    if (!isSky(f.render.depth[i])) worst = std::max(worst, std::abs(double(a[i]) - b[i]));
  return worst;
}

RunOptions withSettings(std::function<void(SSAOSettings&)> change) {
  RunOptions o;
  o.settings = std::move(change);
  return o;
}

// Mean (1 - AO) over the interior with the Radius scaled by `radius_scale`.
double meanOcclusion(Context& context, const Mode& mode, float radius_scale) {
  const Frame& f = contactFrame(context);
  const std::vector<float> ao =
      context.run(f, mode, withSettings([=](SSAOSettings& s) { s.Radius *= radius_scale; }));
  return meanOver(interiorMask(f), [&](size_t i) { return 1.0 - ao[i]; });
}

// RMSE against the truth with DepthRange set to `depth_range`.
double depthRangeRmse(Context& context, const Mode& mode, float depth_range) {
  const Frame& f = contactFrame(context);
  return rmse(
      f, context.run(f, mode, withSettings([=](SSAOSettings& s) { s.DepthRange = depth_range; })));
}

}  // namespace

// Measured: a radius of 10^-4 or 10^4 of the scene's leaves the ray casting and SSM_GTAO open
// (under 6e-5), SSM_HQ at 0.003 from its detail path (DetailRadius is its own, unscaled);
// DepthRange 0.01 and 100 against 1: RMSE 0.07-0.17 against 0.05-0.07; the widest blur leaks
// nothing past the ledge (0.0014 at half scale); a zero strength is exact.
std::vector<Case> extremeCases() {
  return {
      {SSAO_STABILITY_GROUP, "Radius 10⁻⁴ R (contact): under a pixel", "mean (1 − AO)",
       Bound::AtMost, everyMode(0.001, 0.004, 0.001, 0.001, 0.001, 0.001),
       [](Context& c, const Mode& m) { return meanOcclusion(c, m, 1e-4f); },
       "a radius far under a pixel, or far beyond the screen, finds nothing and leaves the AO "
       "open (the steps that leave the screen count as open); SSM_HQ's detail path keeps its "
       "own DetailRadius"},
      {SSAO_STABILITY_GROUP, "Radius 10⁴ R (contact): the steps leave the screen", "mean (1 − AO)",
       Bound::AtMost, everyMode(0.001, 0.004, 0.001, 0.001, 0.001, 0.001),
       [](Context& c, const Mode& m) { return meanOcclusion(c, m, 1e4f); }},
      {SSAO_STABILITY_GROUP, "DepthRange 1 (contact), for comparison", "RMSE", Bound::AtMost,
       everyMode(0.061, 0.054, 0.067, 0.062, 0.061, 0.08),
       [](Context& c, const Mode& m) { return depthRangeRmse(c, m, 1.0f); }},
      {SSAO_STABILITY_GROUP, "DepthRange 0.01 (contact)", "RMSE", Bound::AtMost,
       everyMode(0.09, 0.08, 0.2, 0.095, 0.09, 0.105),
       [](Context& c, const Mode& m) { return depthRangeRmse(c, m, 0.01f); },
       "DepthRange scales the hemisphere along the camera axis, away from the physical AO the "
       "truth is: 0.01 flattens it into the image plane (SSM_GTAO suffers most), 100 stretches "
       "it along the view (the ray casting suffers most)"},
      {SSAO_STABILITY_GROUP, "DepthRange 100 (contact)", "RMSE", Bound::AtMost,
       everyMode(0.2, 0.19, 0.09, 0.19, 0.2, 0.2),
       [](Context& c, const Mode& m) { return depthRangeRmse(c, m, 100.0f); }},
      {SSAO_STABILITY_GROUP,
       "BlurTapCount 16 × BlurPassCount 8 (ledge, 1–8 px)",
       "leak: mean (truth − AO) on the open background",
       Bound::AtMost,
       {{"SSM_DEFAULT", 0.004},
        {"SSM_HQ", 0.004},
        {"SSM_GTAO", 0.004},
        {"half scale", 0.004},
        {"optimized", 0.004}},
       [](Context& c, const Mode& m) {
         return backgroundLeak(c, m, "stability/ledge", 1, 8, withSettings([](SSAOSettings& s) {
                                 s.BlurTapCount = kMaxBlurTapCount;
                                 s.BlurPassCount = kMaxBlurPassCount;
                               }));
       },
       "every blur tap and pass still stops at the silhouette"},
      {SSAO_STABILITY_GROUP,
       "BlurStrength 0, 8 passes (contact)",
       "largest |AO − AO without blur|",
       Bound::AtMost,
       {{"SSM_DEFAULT", 0.0}, {"SSM_GTAO", 0.0}, {"half scale", 0.0}},
       [](Context& c, const Mode& m) {
         const Frame& f = contactFrame(c);
         const auto zero = c.run(f, m, withSettings([](SSAOSettings& s) {
                                   s.BlurStrength = 0.0f;
                                   s.BlurPassCount = kMaxBlurPassCount;
                                 }));
         const auto none = c.run(f, m, withSettings([](SSAOSettings& s) { s.BlurPassCount = 0; }));
         return largestDifference(f, zero, none);
       },
       "zero strengths are exact: BlurStrength 0 is no blur, DetailStrength 0 no detail path, "
       "Brightness 0 black geometry under an open sky"},
      {SSAO_STABILITY_GROUP,
       "DetailStrength 0 (contact)",
       "largest |AO − AO without the detail path|",
       Bound::AtMost,
       {{"SSM_HQ", 0.0}},
       [](Context& c, const Mode& m) {
         const Frame& f = contactFrame(c);
         const auto zero = c.run(f, m, withSettings([](SSAOSettings& s) { s.DetailStrength = 0; }));
         const auto off =
             c.run(f, m, withSettings([](SSAOSettings& s) { s.DetailPathEnable = 0; }));
         return largestDifference(f, zero, off);
       }},
      {SSAO_STABILITY_GROUP, "Brightness 0 (contact)", "largest AO on the geometry", Bound::AtMost,
       everyMode(0, 0, 0, 0, 0, 0),
       [](Context& c, const Mode& m) {
         const Frame& f = contactFrame(c);
         const auto ao = c.run(f, m, withSettings([](SSAOSettings& s) { s.Brightness = 0; }));
         return largestDifference(f, ao, std::vector<float>(ao.size(), 0.0f));
       }},
  };
}

}  // namespace ssao::stability
