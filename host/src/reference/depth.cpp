#include <cmath>
#include <limits>

#include "reference/kernels.hpp"

namespace ssao::reference {

void linearizeDepth(const LinearizeDepthParams& p, const float* raw, float* depth) {
  const float n = p.near_z, f = p.far_z, range = f - n;
  const bool reversed = p.reversed != 0;
  const size_t count = static_cast<size_t>(p.screen.width) * p.screen.height;
  for (size_t i = 0; i < count; ++i) {
    const float v = raw[i];
    const float to_far = reversed ? v : 1.0f - v;
    float z;
    if (p.screen.ortho)
      z = reversed ? f - v * range : n + v * range;
    else
      z = n * f / (reversed ? n + v * range : f - v * range);
    depth[i] = to_far > 0.0f ? z : std::numeric_limits<float>::infinity();
  }
}

}  // namespace ssao::reference
