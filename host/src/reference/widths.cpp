#include <algorithm>
#include <cmath>

#include "reference/common.hpp"
#include "reference/kernels.hpp"

namespace ssao::reference {
namespace {

// The pixels continuing the depth of (x, y) from it in direction (dx, dy), up to SSAO_WIDTH_RUN,
// and whether the run stays open (reaches SSAO_WIDTH_RUN).
int runFrom(const ScreenParams& s, const float* depth, int x, int y, int dx, int dy, bool* open) {
  float previous = depth[y * s.width + x];
  for (int k = 1; k <= SSAO_WIDTH_RUN; ++k) {
    const int px = x + k * dx, py = y + k * dy;
    if (px < 0 || px >= s.width || py < 0 || py >= s.height) {
      *open = false;
      return k - 1;
    }
    const float v = depth[py * s.width + px];
    if (!(std::fabs(v - previous) < SSAO_WIDTH_CONTINUITY * previous)) {
      *open = false;
      return k - 1;
    }
    previous = v;
  }
  *open = true;
  return SSAO_WIDTH_RUN;
}

}  // namespace

void occluderWidths(const OccluderWidthParams& p, const float* depth, float* widths) {
  const ScreenParams& s = p.screen;
  constexpr float kWide = 1e30f;
  for (int y = 0; y < s.height; ++y)
    for (int x = 0; x < s.width; ++x) {
      const float d = depth[y * s.width + x];
      bool open_l, open_r, open_u, open_d;
      const int run_x =
          1 + runFrom(s, depth, x, y, -1, 0, &open_l) + runFrom(s, depth, x, y, 1, 0, &open_r);
      const int run_y =
          1 + runFrom(s, depth, x, y, 0, -1, &open_u) + runFrom(s, depth, x, y, 0, 1, &open_d);
      const float pixel = 2.0f * s.scale_x / s.width * (s.ortho ? 1.0f : d);
      const float wx = open_l || open_r ? kWide : run_x * pixel;
      const float wy = open_u || open_d ? kWide : run_y * pixel;
      widths[y * s.width + x] = isSurface(d, s.sky_depth) ? std::min(wx, wy) : kWide;
    }
}

}  // namespace ssao::reference
