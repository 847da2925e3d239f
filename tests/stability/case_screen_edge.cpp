// Screen edges (screen_edge: objects cut by the image edges and one just off screen): what
// screen space cannot see. The error in a 16-px border band against the interior, at 640 x 360.
#include <cmath>

#include "pixels.hpp"

namespace ssao::stability {
namespace {

constexpr int kBorderPx = 16;

struct EdgeError {
  double border, inner;  // MAE over the border band and inside it (interior pixels)
};

EdgeError edgeError(Context& context, const Mode& mode) {
  const Frame& f = sceneFrame(context, "screen_edge", 640, 360, 64);
  const std::vector<float> ao = context.run(f, mode);
  const int w = f.render.width, h = f.render.height;
  auto in_border = [&](size_t i) {
    const int x = static_cast<int>(i % w), y = static_cast<int>(i / w);
    return x < kBorderPx || y < kBorderPx || x >= w - kBorderPx || y >= h - kBorderPx;
  };
  const Mask interior = interiorMask(f);
  auto error = [&](size_t i) { return std::abs(ao[i] - f.render.ao[i]); };
  return {meanOver(where(interior, in_border), error),
          meanOver(where(interior, [&](size_t i) { return !in_border(i); }), error)};
}

}  // namespace

// Measured: MAE 0.058-0.070 in the band, 1.5-2.7 times the error inside it.
std::vector<Case> screenEdgeCases() {
  return {
      {SSAO_STABILITY_GROUP, "screen_edge, 16-px border band", "MAE in the band", Bound::AtMost,
       everyMode(0.07, 0.068, 0.08, 0.07, 0.07, 0.075),
       [](Context& c, const Mode& m) { return edgeError(c, m).border; },
       "what lies off screen cannot occlude: the border band's error is a multiple of the "
       "inside's, most for the methods that are best inside"},
      {SSAO_STABILITY_GROUP, "screen_edge, border band against the rest", "MAE band / MAE inside",
       Bound::AtMost, everyMode(2.6, 3.1, 1.8, 2.6, 2.6, 2.1),
       [](Context& c, const Mode& m) {
         const EdgeError e = edgeError(c, m);
         return e.border / e.inner;
       }},
  };
}

}  // namespace ssao::stability
