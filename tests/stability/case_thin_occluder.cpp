// Thin occluders before a wall (stability/thin_occluders: a pole 0.1 x 0.1, a plank 0.8 wide
// and 0.1 deep, a pillar 0.8 x 0.8, each 0.5 in front of the wall): a depth buffer cannot tell
// how thick they are, so the wall beside them gets a halo. Measured at the scene's AO distance
// (R = 1: thickness 0.1 R, 0.1 R, 0.8 R, gap 0.5 R) and at R = 0.25 (0.4 R, 0.4 R, 3.2 R; the
// gap of 2 R leaves the wall open in truth, so any darkening is halo).
#include <cmath>

#include "pixels.hpp"

namespace ssao::stability {
namespace {

constexpr int kWall = 0;
constexpr int kBandPx = 24;  // the wall beside an occluder: up to 24 px (~0.5 units) from it

const Frame& thinFrame(Context& context, float radius) {
  return context.frame("thin_occluders/R" + std::to_string(radius), [&] {
    Scene scene = loadSuiteScene("stability/thin_occluders");
    scene.ao_distance = radius;
    return renderFrame(scene, 320, 180, 64);
  });
}

// Wall pixels whose nearest occluder pixel in their row is `id`, at most kBandPx away.
Mask wallBeside(const Frame& f, int id) {
  const SceneRender& r = f.render;
  Mask band(r.depth.size(), 0);
  for (int y = 0; y < r.height; ++y)
    for (int x = 0; x < r.width; ++x) {
      const size_t i = static_cast<size_t>(y) * r.width + x;
      if (r.object_id[i] != kWall) continue;
      for (int d = 1; d <= kBandPx; ++d) {
        const int left = x - d, right = x + d;
        const float l = left >= 0 ? r.object_id[i - d] : kWall;
        const float rt = right < r.width ? r.object_id[i + d] : kWall;
        if (l == kWall && rt == kWall) continue;
        band[i] = l == id || rt == id;
        break;
      }
    }
  return band;
}

// Mean (truth - AO) on the wall beside occluder `id`: > 0 is a halo, < 0 occlusion missed.
// Bounded in magnitude: a thick pillar does occlude the wall, and missing it is an error too.
double halo(Context& context, const Mode& mode, float radius, int id) {
  const Frame& f = thinFrame(context, radius);
  const std::vector<float> ao = context.run(f, mode);
  const Mask band = wallBeside(f, id);
  return meanOver(band, [&](size_t i) { return f.render.ao[i] - ao[i]; });
}

Case haloCase(const char* name, float radius, int id, std::vector<Limit> limits,
              const char* note = "") {
  return {SSAO_STABILITY_GROUP,
          name,
          "halo: mean (truth − AO) on the wall within 24 px (< 0: occlusion missed)",
          Bound::MagnitudeAtMost,
          std::move(limits),
          [=](Context& c, const Mode& m) { return halo(c, m, radius, id); },
          note};
}

}  // namespace

// Measured: the ray casting darkens the wall beside the pole by 0.09 (SSM_GTAO's thin-occluder
// decay: 0.007) and misses 0.10-0.12 of the pillar's real occlusion in every mode (the
// occluder thickness of 0.35 R cuts it off); with the occluders 2 R away nothing shows.
std::vector<Case> thinOccluderCases() {
  return {
      haloCase("pole 0.1 R thick, 0.5 R before the wall", 1.0f, 1,
               everyMode(0.11, 0.12, 0.015, 0.11, 0.11, 0.11),
               "a depth buffer cannot tell a pole from a wall: the ray casting shades the wall "
               "beside a thin pole as if the pole were solid behind; SSM_GTAO's thin-occluder "
               "decay avoids most of it"),
      haloCase("plank 0.1 R thick, 0.8 R wide", 1.0f, 2,
               everyMode(0.04, 0.045, 0.04, 0.035, 0.06, 0.04)),
      haloCase("pillar 0.8 R thick", 1.0f, 3, everyMode(0.13, 0.12, 0.145, 0.13, 0.125, 0.13),
               "the other side of the same trade: behind a pillar thicker than the occluder "
               "thickness (0.35 R) every mode misses part of the wall's real occlusion"),
      haloCase("pole 0.4 R, 2 R before the wall (R = 0.25)", 0.25f, 1,
               everyMode(0.003, 0.003, 0.003, 0.003, 0.003, 0.003)),
      haloCase("plank 0.4 R, 2 R before the wall (R = 0.25)", 0.25f, 2,
               everyMode(0.003, 0.003, 0.003, 0.003, 0.003, 0.003)),
      haloCase("pillar 3.2 R, 2 R before the wall (R = 0.25)", 0.25f, 3,
               everyMode(0.003, 0.003, 0.003, 0.003, 0.003, 0.003)),
  };
}

}  // namespace ssao::stability
