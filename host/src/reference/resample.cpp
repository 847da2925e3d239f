#include <algorithm>
#include <cmath>

#include "reference/common.hpp"
#include "reference/kernels.hpp"

namespace ssao::reference {

void downsample(const ResampleParams& p, const float* depth, const glm::vec3* normals,
                float* half_depth, glm::vec3* half_normals) {
  const ScreenParams& full = p.full;
  for (int hy = 0; hy < p.half_height; ++hy) {
    for (int hx = 0; hx < p.half_width; ++hx) {
      // The 2x2 block's nearest surface on even pixels, farthest on odd ones (checkerboard);
      // sky only when the whole block is sky. Ties keep the first in x-major block order.
      const bool want_far = ((hx + hy) & 1) != 0;
      const int xs[2] = {2 * hx, std::min(2 * hx + 1, full.width - 1)};
      const int ys[2] = {2 * hy, std::min(2 * hy + 1, full.height - 1)};
      const int order[4][2] = {{0, 0}, {1, 0}, {0, 1}, {1, 1}};
      int best = ys[0] * full.width + xs[0];
      bool best_surface = false;
      for (const auto& o : order) {
        const int i = ys[o[1]] * full.width + xs[o[0]];
        if (!isSurface(depth[i], full.sky_depth)) continue;
        const bool better =
            !best_surface || (want_far ? depth[i] > depth[best] : depth[i] < depth[best]);
        if (better) best = i, best_surface = true;
      }
      const int out = hy * p.half_width + hx;
      half_depth[out] = depth[best];
      if (normals && p.has_normals) half_normals[out] = normals[best];
    }
  }
}

void upsample(const ResampleParams& p, const float* half_ao, const float* half_depth,
              const float* depth, float* ao) {
  const ScreenParams& full = p.full;
  const int half_width = p.half_width, half_height = p.half_height;
  for (int y = 0; y < full.height; ++y) {
    for (int x = 0; x < full.width; ++x) {
      const float d = depth[y * full.width + x];
      if (!isSurface(d, full.sky_depth)) {
        ao[y * full.width + x] = 1.0f;
        continue;
      }
      // The 2x2 half-resolution samples around the pixel, bilinear weights, kept only where the
      // sample's depth is within the tolerance; else the sample nearest in depth.
      const float u = 0.5f * (x + 0.5f) - 0.5f, v = 0.5f * (y + 0.5f) - 0.5f;
      const float fu = std::floor(u), fv = std::floor(v), tu = u - fu, tv = v - fv;
      const int cols[2] = {std::clamp(static_cast<int>(fu), 0, half_width - 1),
                           std::clamp(static_cast<int>(fu) + 1, 0, half_width - 1)};
      const int rows[2] = {std::clamp(static_cast<int>(fv), 0, half_height - 1),
                           std::clamp(static_cast<int>(fv) + 1, 0, half_height - 1)};
      const float wu[2] = {1.0f - tu, tu}, wv[2] = {1.0f - tv, tv};
      const float tol2 = p.tolerance * p.tolerance * d * d;
      float sum = 0, weight = 0, nearest = 1.0f, nearest_d2 = INFINITY;
      for (int j = 0; j < 2; ++j) {
        for (int i = 0; i < 2; ++i) {
          const int k = rows[j] * half_width + cols[i];
          const float h = half_depth[k];
          const float d2 = isSurface(h, full.sky_depth) ? (h - d) * (h - d) : INFINITY;
          if (d2 <= tol2) sum += wu[i] * wv[j] * half_ao[k], weight += wu[i] * wv[j];
          if (d2 < nearest_d2) nearest = half_ao[k], nearest_d2 = d2;
        }
      }
      ao[y * full.width + x] = weight > 0.0f ? sum / weight : nearest;
    }
  }
}

}  // namespace ssao::reference
