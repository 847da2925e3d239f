// Flat and grazing surfaces (stability/tilted_plane: an infinite plane alone, seen by an
// orthographic camera so that every pixel sees it at the same angle): the truth is exactly 1,
// any darkening is false occlusion. The plane is turned about X to 0, 60, 80, 85 and 89 degrees
// from the view direction, with the G-buffer's normals, and at 89 degrees with normals
// reconstructed from depth.
#include <cmath>
#include <string>

#include "pixels.hpp"

namespace ssao::stability {
namespace {

double falseOcclusion(Context& context, const Mode& mode, float angle_deg, bool from_depth) {
  const Frame& f = context.frame("tilted_plane/" + std::to_string(angle_deg), [&] {
    Scene scene = loadSuiteScene("stability/tilted_plane");
    const float a = glm::radians(angle_deg);
    scene.planes.at(0).normal = glm::vec3(0.0f, std::sin(a), std::cos(a));
    return renderFrame(scene, 320, 180, 16);
  });
  RunOptions options;
  options.reconstruct_normals = from_depth;
  const std::vector<float> ao = context.run(f, mode, options);
  return meanOver(interiorMask(f), [&](size_t i) { return 1.0 - ao[i]; });
}

Case angleCase(float angle_deg, bool from_depth, std::vector<Limit> limits, const char* note = "") {
  return {SSAO_STABILITY_GROUP,
          "plane at " + std::to_string(static_cast<int>(angle_deg)) + "° from the view" +
              (from_depth ? ", normals from depth" : ""),
          "false occlusion: mean (1 − AO)",
          Bound::AtMost,
          std::move(limits),
          [=](Context& c, const Mode& m) { return falseOcclusion(c, m, angle_deg, from_depth); },
          note};
}

}  // namespace

// Measured: 0 for the ray casting at every angle (the tangent-plane test), under 4e-5 for
// SSM_GTAO; 0.005 at half scale at 89 degrees with normals from depth (the half-resolution
// depth slopes). The floors of data/scenes are held to MAE_open <= 0.01 elsewhere
// (tests/test_accuracy.cpp); 0.002 here would catch a tenth of that.
std::vector<Case> grazingCases() {
  const std::vector<Limit> open = everyMode(0.002, 0.002, 0.002, 0.002, 0.002, 0.002);
  return {angleCase(0, false, open),
          angleCase(60, false, open),
          angleCase(80, false, open),
          angleCase(85, false, open),
          angleCase(89, false, open,
                    "flat and grazing surfaces stay open at every angle up to 89° from the view"),
          angleCase(89, true, everyMode(0.002, 0.002, 0.002, 0.007, 0.002, 0.002),
                    "with normals reconstructed from depth at half scale, an 89° plane darkens "
                    "slightly")};
}

}  // namespace ssao::stability
