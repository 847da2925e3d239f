// Depth discontinuities: occlusion leaking from a foreground silhouette onto the open background,
// after the blur (SSM_DEFAULT, SSM_HQ, SSM_GTAO against "no blur") and after the half-scale
// upsampling. foreground_wall: a box 3 units from the camera before a wall 10 units away (the
// ray casting's own halo); stability/ledge: a ledge darkened by the crease behind it, whose
// front edge is a silhouette against a wall 10 units beyond (what a blur would carry over).
#include "leak.hpp"
#include "pixels.hpp"

namespace ssao::stability {

double backgroundLeak(Context& context, const Mode& mode, const std::string& scene, int min_px,
                      int max_px, const RunOptions& options) {
  const Frame& f = sceneFrame(context, scene, 320, 180, 64);
  const std::vector<float> ao = context.run(f, mode, options);
  const std::vector<float>& truth = f.render.ao;
  const Mask band =
      where(backgroundBand(f, min_px, max_px), [&](size_t i) { return truth[i] > 0.98f; });
  return meanOver(band, [&](size_t i) { return truth[i] - ao[i]; });
}

// Measured 0.0018 at most (half scale, 1-2 px from the ledge; SSM_HQ's two wider passes
// 0.0015 beside foreground_wall's box): the depth-aware blur and upsample stop at the
// silhouette. With the blur's depth test off (--set BlurDepthSensitivity=0, ctest's
// stability.can_fail) the ledge's rows read 0.023-0.049 and fail.
std::vector<Case> discontinuityCases() {
  const char* figure = "leak: mean (truth − AO) on the open background";
  return {
      {SSAO_STABILITY_GROUP, "foreground_wall, background 1–2 px from the box", figure,
       Bound::AtMost, everyMode(0.004, 0.004, 0.004, 0.004, 0.004, 0.004),
       [](Context& c, const Mode& m) { return backgroundLeak(c, m, "foreground_wall", 1, 2); },
       "the depth-aware blur and the half-scale upsample keep the foreground's occlusion off "
       "the background beside it"},
      {SSAO_STABILITY_GROUP, "foreground_wall, background 3–8 px from the box", figure,
       Bound::AtMost, everyMode(0.004, 0.004, 0.004, 0.004, 0.004, 0.004),
       [](Context& c, const Mode& m) { return backgroundLeak(c, m, "foreground_wall", 3, 8); }},
      {SSAO_STABILITY_GROUP, "ledge, background 1–2 px from the occluded ledge", figure,
       Bound::AtMost, everyMode(0.004, 0.004, 0.004, 0.004, 0.004, 0.004),
       [](Context& c, const Mode& m) { return backgroundLeak(c, m, "stability/ledge", 1, 2); }},
      {SSAO_STABILITY_GROUP, "ledge, background 3–8 px from the occluded ledge", figure,
       Bound::AtMost, everyMode(0.004, 0.004, 0.004, 0.004, 0.004, 0.004),
       [](Context& c, const Mode& m) { return backgroundLeak(c, m, "stability/ledge", 3, 8); }},
  };
}

}  // namespace ssao::stability
