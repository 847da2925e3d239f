#include <algorithm>
#include <cmath>
#include <vector>

#include "reference/common.hpp"
#include "reference/kernels.hpp"

namespace ssao::reference {
namespace {

using std::sqrt;
#include "hash.h"      // the kernels' integer hash, shared verbatim
#include "horizon.h"   // the horizon integral of gtao.cl
#include "rotation.h"  // and their polynomial cos/sin of the per-pixel angle

}  // namespace

void gtao(const GtaoParams& a, const GtaoTables& tables, const float* ray_depth,
          const glm::vec3* normals, const float* tiles, float* ao) {
  const ScreenParams& s = a.screen;
  const std::vector<float>& rotation = tables.rotations;
  const std::vector<float>& tone = tables.tone;
  for (int y = 0; y < s.height; ++y) {
    for (int x = 0; x < s.width; ++x) {
      const int idx = y * s.width + x;
      const float d = ray_depth[SSAO_RAY_DEPTH_INDEX(x, y, s.width)];
      if (!tileHasSurface(tiles, s.width, x, y) || !isSurface(d, s.sky_depth)) {
        ao[idx] = 1.0f;
        continue;
      }
      const glm::vec3 p = viewPosition(s, x + 0.5f, y + 0.5f, d);
      const glm::vec3 n = normals[idx];
      const glm::vec3 v = towardsEye(s, p);
      const float r = ssao_hemisphere_radius(a.hemisphere, d);
      const float radius_px = r * 0.5f * s.width / (s.scale_x * (s.ortho ? 1.0f : d));

      const unsigned h = ssao_noise_rotation(x, y, a.seed, a.tiled);
      const float jitter = ssao_noise_jitter(x, y, a.seed, a.tiled, h);
      const float c0 = ssao_rotation_cos(h), s0 = ssao_rotation_sin(h);

      float visible = 0.0f, open = 0.0f;  // the slices' visible and unoccluded integrals
      for (int slice = 0; slice < a.slice_count; ++slice) {
        const float cr = rotation[2 * slice], sr = rotation[2 * slice + 1];
        const glm::vec3 dir(c0 * cr - s0 * sr, s0 * cr + c0 * sr, 0.0f);  // view space
        const glm::vec3 ortho_dir = dir - glm::dot(dir, v) * v;
        const glm::vec3 axis = glm::normalize(glm::cross(ortho_dir, v));
        const glm::vec3 q = n - axis * glm::dot(n, axis);  // the normal projected in the slice
        const float q_len = glm::length(q);
        const float cos_n = std::clamp(glm::dot(q, v) / std::max(q_len, 1e-20f), 0.0f, 1.0f);
        const float sign_n = glm::dot(q, ortho_dir) < 0.0f ? -1.0f : 1.0f;
        const float sin_n = sign_n * std::sqrt(1.0f - cos_n * cos_n);
        // Side 0 searches along +dir, side 1 along -dir; both start at the tangent plane.
        const float low[2] = {-sin_n, sin_n};
        float horizon[2] = {low[0], low[1]};
        for (int j = 0; j < a.step_count; ++j) {
          const float off = std::max((j + jitter) / a.step_count * radius_px, 1.0f);
          for (int side = 0; side < 2; ++side) {
            const float sign = side == 0 ? 1.0f : -1.0f;
            // Rows grow downwards, view +Y upwards.
            const float fx = x + 0.5f + sign * off * dir.x, fy = y + 0.5f - sign * off * dir.y;
            if (!(fx >= 0.0f && fx < s.width && fy >= 0.0f && fy < s.height)) continue;
            const int ix = static_cast<int>(fx), iy = static_cast<int>(fy);
            const float db = ray_depth[SSAO_RAY_DEPTH_INDEX(ix, iy, s.width)];
            const glm::vec3 delta = viewPosition(s, ix + 0.5f, iy + 0.5f, db) - p;
            if (!isSurface(db, s.sky_depth) || !(glm::dot(delta, delta) > 0.0f)) continue;
            const float elevation = glm::dot(delta, v) / glm::length(delta);  // cos to v
            const glm::vec3 scaled(delta.x, delta.y, delta.z / a.hemisphere.depth_range);
            const float w = std::clamp((r - glm::length(scaled)) / (a.falloff * r), 0.0f, 1.0f);
            // Only points above the tangent plane raise the horizon; the others stand at the
            // lowest one, and may let it sink back (see cl/gtao.cl).
            const bool raises = glm::dot(delta, n) > a.depth_epsilon * d;
            const float sample = raises ? low[side] + (elevation - low[side]) * w : low[side];
            // Up to a higher sample at once; back down towards a lower one by thin_occluder.
            horizon[side] =
                std::max(sample, horizon[side] + (sample - horizon[side]) * a.thin_occluder * w);
          }
        }
        const float hc0 = std::min(1.0f, std::max(horizon[0], low[0]));
        const float hc1 = std::min(1.0f, std::max(horizon[1], low[1]));
        const float h1 = ssao_acos(hc0), h0 = -ssao_acos(hc1);
        visible += q_len * (ssao_horizon_arc(h0, hc1, -std::sqrt(1.0f - hc1 * hc1), cos_n, sin_n) +
                            ssao_horizon_arc(h1, hc0, std::sqrt(1.0f - hc0 * hc0), cos_n, sin_n));
        open += q_len * (cos_n + sign_n * ssao_acos(cos_n) * sin_n);
      }
      const float visibility = std::clamp(visible / std::max(open, 1e-20f), 0.0f, 1.0f);
      const float u = (1.0f - visibility) * kGtaoToneSteps;
      const int i0 = std::min(static_cast<int>(u), kGtaoToneSteps - 1);
      ao[idx] = tone[i0] + (tone[i0 + 1] - tone[i0]) * (u - i0);
    }
  }
}

}  // namespace ssao::reference
