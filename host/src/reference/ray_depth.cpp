#include <limits>

#include "reference/common.hpp"
#include "reference/kernels.hpp"

namespace ssao::reference {

void rayDepth(const RayDepthParams& p, const float* depth, float* ray_depth) {
  const ScreenParams& s = p.screen;
  for (int y = -1; y <= s.height; ++y)
    for (int x = -1; x <= s.width; ++x) {
      const bool on_image = x >= 0 && x < s.width && y >= 0 && y < s.height;
      const float d = on_image ? depth[y * s.width + x] : 0.0f;
      ray_depth[SSAO_RAY_DEPTH_INDEX(x, y, s.width)] =
          on_image && isSurface(d, s.sky_depth) ? d : std::numeric_limits<float>::infinity();
    }
}

}  // namespace ssao::reference
