// Sky, near plane and far field. far_field reaches 10^3 units, stability/far_field_1e5 10^5
// (both end in sky): false occlusion on the open floor per octave of depth, the worst octave
// (banding that grows with distance shows as the far octaves getting worse), and at 10^5 with
// normals reconstructed from the float depth. near_plane: a sphere 0.15 from the camera. That
// the sky stays exactly 1 and every value finite is the suite's validity row.
#include <algorithm>
#include <cmath>
#include <map>

#include "pixels.hpp"

namespace ssao::stability {
namespace {

constexpr size_t kMinOctavePixels = 40;

// Mean (truth - AO) on the open surfaces (truth > 0.98, away from object edges) per octave
// [2^k, 2^(k+1)) of depth from `min_depth` on; the worst octave with at least kMinOctavePixels
// pixels. Not compareAO's interior: beyond ~40 units every floor pixel has a relative depth
// jump to the next row above its silhouette threshold.
double worstOctave(Context& context, const Mode& mode, const std::string& scene, float min_depth,
                   bool reconstruct_normals) {
  const Frame& f = sceneFrame(context, scene, 320, 180, 64);
  RunOptions options;
  options.reconstruct_normals = reconstruct_normals;
  const std::vector<float> ao = context.run(f, mode, options);
  const Mask open = where(awayFromEdges(f), [&](size_t i) {
    return f.render.ao[i] > 0.98f && f.render.depth[i] >= min_depth;
  });
  std::map<int, std::pair<double, size_t>> octaves;
  for (size_t i = 0; i < open.size(); ++i)
    if (open[i]) {
      auto& o = octaves[static_cast<int>(std::floor(std::log2(f.render.depth[i])))];
      o.first += f.render.ao[i] - ao[i];
      ++o.second;
    }
  double worst = -1.0;
  for (const auto& [octave, sum] : octaves)
    if (sum.second >= kMinOctavePixels) worst = std::max(worst, sum.first / sum.second);
  return worst;
}

// near_plane: MAE on what lies within 0.5 units of the camera (a sphere and a box).
double nearError(Context& context, const Mode& mode) {
  const Frame& f = sceneFrame(context, "near_plane", 320, 180, 64);
  const std::vector<float> ao = context.run(f, mode);
  const Mask near = where(interiorMask(f), [&](size_t i) { return f.render.depth[i] < 0.5f; });
  return meanOver(near, [&](size_t i) { return std::abs(ao[i] - f.render.ao[i]); });
}

}  // namespace

// Measured: at most 0.0009 false occlusion in any octave for the full-resolution modes, 0.01
// at half scale (the octave of 8-16 units, next to the box at 10), nothing from 10^3 to 10^5
// (float depth, ulp 0.008 at 10^5, with R = 1 is enough for the relative tests); MAE 0.014-0.042
// within 0.5 of the camera.
std::vector<Case> farFieldCases() {
  const char* octave = "worst depth octave: mean (truth − AO) where open";
  return {
      {SSAO_STABILITY_GROUP, "far_field (10³ units), from 10 units", octave, Bound::AtMost,
       everyMode(0.002, 0.002, 0.002, 0.013, 0.002, 0.002),
       [=](Context& c, const Mode& m) { return worstOctave(c, m, "far_field", 10.0f, false); },
       "no false occlusion grows with distance out to 10⁵ units, with given normals or normals "
       "from the float depth; at half scale the open floor next to a box at 10 units darkens"},
      {SSAO_STABILITY_GROUP, "far_field_1e5 (10⁵ units), from 10³ units", octave, Bound::AtMost,
       everyMode(0.002, 0.002, 0.002, 0.002, 0.002, 0.002),
       [=](Context& c, const Mode& m) {
         return worstOctave(c, m, "stability/far_field_1e5", 1000.0f, false);
       }},
      {SSAO_STABILITY_GROUP, "far_field_1e5, normals from the float depth, from 10³ units", octave,
       Bound::AtMost, everyMode(0.002, 0.002, 0.002, 0.002, 0.002, 0.002),
       [=](Context& c, const Mode& m) {
         return worstOctave(c, m, "stability/far_field_1e5", 1000.0f, true);
       }},
      {SSAO_STABILITY_GROUP, "near_plane, within 0.5 of the camera (near 0.05)", "MAE",
       Bound::AtMost, everyMode(0.02, 0.035, 0.05, 0.02, 0.02, 0.037),
       [](Context& c, const Mode& m) { return nearError(c, m); },
       "near the camera the radius spans much of the screen; the error there stays moderate, "
       "largest for SSM_GTAO, whose few steps miss the small occluders"},
  };
}

}  // namespace ssao::stability
