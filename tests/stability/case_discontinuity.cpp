// Depth discontinuities (foreground_wall: a box 3 units from the camera before a wall 10 units
// away): occlusion leaking from the foreground silhouette onto the open background, after the
// blur (SSM_DEFAULT, SSM_HQ, SSM_GTAO against "no blur") and after the half-scale upsampling.
#include "leak.hpp"
#include "pixels.hpp"

namespace ssao::stability {

double backgroundLeak(Context& context, const Mode& mode, int min_px, int max_px,
                      const RunOptions& options) {
  const Frame& f = sceneFrame(context, "foreground_wall", 320, 180, 64);
  const std::vector<float> ao = context.run(f, mode, options);
  const std::vector<float>& truth = f.render.ao;
  const Mask band =
      where(backgroundBand(f, min_px, max_px), [&](size_t i) { return truth[i] > 0.98f; });
  return meanOver(band, [&](size_t i) { return truth[i] - ao[i]; });
}

// Measured 0.0015 at most (SSM_HQ's two wider passes, 3-8 px): the depth-aware blur and
// upsample stop at the silhouette. A blur that ignored depth leaks more than 0.01 here (the
// 16-tap, 8-pass row of the extreme group: 0.009).
std::vector<Case> discontinuityCases() {
  const char* figure = "leak: mean (truth − AO) on the open background";
  return {
      {SSAO_STABILITY_GROUP, "foreground_wall, background 1–2 px from the box", figure,
       Bound::AtMost, everyMode(0.004, 0.004, 0.004, 0.004, 0.004, 0.004),
       [](Context& c, const Mode& m) { return backgroundLeak(c, m, 1, 2); },
       "the depth-aware blur and the half-scale upsample keep the foreground's occlusion off "
       "the background beside it"},
      {SSAO_STABILITY_GROUP, "foreground_wall, background 3–8 px from the box", figure,
       Bound::AtMost, everyMode(0.004, 0.004, 0.004, 0.004, 0.004, 0.004),
       [](Context& c, const Mode& m) { return backgroundLeak(c, m, 3, 8); }},
  };
}

}  // namespace ssao::stability
