#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "reference/common.hpp"
#include "reference/kernels.hpp"

namespace ssao::reference {

void blur(const BlurParams& a, const float* ao_in, const float* ray_depth, const glm::vec3* normals,
          const float* tiles, float* ao_out) {
  const ScreenParams& s = a.screen;
  const int step_x = a.horizontal, step_y = 1 - a.horizontal;
  const float* spatial = a.spatial;
  const int axis = a.horizontal ? 0 : 1;  // the normal's component along the pass
  auto surfaceAt = [&](int x, int y, float* d) {
    if (x < 0 || x >= s.width || y < 0 || y >= s.height) return false;
    *d = ray_depth[SSAO_RAY_DEPTH_INDEX(x, y, s.width)];
    return isSurface(*d, s.sky_depth);
  };
  for (int y = 0; y < s.height; ++y) {
    for (int x = 0; x < s.width; ++x) {
      const int idx = y * s.width + x;
      const float a0 = ao_in[idx];
      const float d0 = ray_depth[SSAO_RAY_DEPTH_INDEX(x, y, s.width)];
      if (!tileHasSurface(tiles, s.width, x, y) || !isSurface(d0, s.sky_depth)) {
        ao_out[idx] = a0;
        continue;
      }
      // Slope of the surface along the pass, from the neighbour nearer in depth.
      float d_lo = 0, d_hi = 0;
      const bool ok_lo = surfaceAt(x - step_x, y - step_y, &d_lo);
      const bool ok_hi = surfaceAt(x + step_x, y + step_y, &d_hi);
      const float g_lo = d0 - d_lo, g_hi = d_hi - d0;
      const bool use_hi = ok_hi && (!ok_lo || std::fabs(g_hi) < std::fabs(g_lo));
      const float slope = use_hi ? g_hi : (ok_lo ? g_lo : 0.0f);

      const float sensitivity = a.depth_sensitivity / d0;
      const float n0 = normals[idx][axis];
      float sum = a0 * spatial[0], weight_sum = spatial[0];
      for (int i = -a.taps; i <= a.taps; ++i) {
        float di = 0;
        if (i == 0 || !surfaceAt(x + i * step_x, y + i * step_y, &di)) continue;
        const int tap = (y + i * step_y) * s.width + x + i * step_x;
        const float off_plane = std::fabs(di - (d0 + slope * i));
        const float dn = std::fabs(normals[tap][axis] - n0);
        const float w = spatial[std::abs(i)] * std::max(0.0f, 1.0f - sensitivity * off_plane) *
                        std::clamp(1.0f + a.normal_tolerance - dn, 0.0f, 1.0f);
        sum += w * ao_in[tap];
        weight_sum += w;
      }
      ao_out[idx] = a0 + (sum / weight_sum - a0) * a.strength;
    }
  }
}

}  // namespace ssao::reference
