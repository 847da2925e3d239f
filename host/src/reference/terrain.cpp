#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>

#include "reference/common.hpp"
#include "reference/kernels.hpp"

namespace ssao::reference {

void terrainDownsample(const ResampleParams& p, const float* terrain, float* half_terrain) {
  for (int y = 0; y < p.half_height; ++y)
    for (int x = 0; x < p.half_width; ++x)
      half_terrain[y * p.half_width + x] = terrain[2 * y * p.full.width + 2 * x];
}

void terrainBlur(const TerrainBlurParams& p, const float* in, float* out) {
  const ScreenParams& s = p.screen;
  const bool horizontal = p.horizontal != 0, ortho = s.ortho != 0;
  const int extent = horizontal ? s.width : s.height;
  auto value = [&](float d) { return ortho ? d : 1.0f / d; };  // affine on planes
  for (int y = 0; y < s.height; ++y) {
    for (int x = 0; x < s.width; ++x) {
      const int idx = y * s.width + x;
      auto depthAt = [&](int q) { return in[horizontal ? y * s.width + q : q * s.width + x]; };
      const int pos = horizontal ? x : y;
      const float d0 = depthAt(pos);
      if (!isSurface(d0, s.sky_depth)) {
        out[idx] = d0;
        continue;
      }
      // View-space position of coordinate t along the pass at depth d, as (along, across, depth).
      const PassAxis axis =
          ssao_pass_axis(horizontal, x, y, s.width, s.height, s.scale_x, s.scale_y);
      auto position = [&](float t, float d) {
        const float m = ortho ? 1.0f : d;
        return glm::vec3((axis.along_a * t + axis.along_b) * m, axis.across * m, d);
      };
      const glm::vec3 p0 = position(static_cast<float>(pos), d0);
      // The footprint: world units per pixel along the surface, from the shorter chord to the
      // pixels the span reaches (at the footprint of a surface facing the camera) either side.
      const float g_min = (horizontal ? 2.0f * s.scale_x / s.width : 2.0f * s.scale_y / s.height) *
                          (ortho ? 1.0f : d0);
      const int reach = static_cast<int>(std::min(p.span / g_min + 1.0f, 64.0f * p.taps));
      float g2 = 1e30f;
      for (const int end : {std::max(pos - reach, 0), std::min(pos + reach, extent - 1)}) {
        if (end == pos || !isSurface(depthAt(end), s.sky_depth)) continue;
        const glm::vec3 chord = position(static_cast<float>(end), depthAt(end)) - p0;
        const float pixels = static_cast<float>(std::abs(end - pos));
        g2 = std::min(g2, glm::dot(chord, chord) / (pixels * pixels));
      }
      const float g = g2 < 1e30f ? std::max(std::sqrt(g2), g_min) : g_min;
      const float spacing = std::min(p.span / (g * p.taps), 64.0f);
      const float reach2 = p.continuity * p.continuity * g * g * spacing * spacing;
      // The tap at pixel t: its value, or false off the image, on the sky or too far.
      auto tap = [&](int t, float limit2, float* v) {
        if (t < 0 || t > extent - 1) return false;
        const float d = depthAt(t);
        if (!isSurface(d, s.sky_depth)) return false;
        const glm::vec3 e = position(static_cast<float>(t), d) - p0;
        *v = value(d);
        return glm::dot(e, e) <= limit2;
      };
      const float w0 = value(d0);
      // Biweight of the offset sampled, over the reach in pixels + 1.
      const float inv_reach = 1.0f / (spacing * p.taps + 1.0f);
      float sum = w0, weight_sum = 1.0f;
      for (int k = 1; k <= p.taps; ++k) {
        // Rounded to whole pixels: symmetric about the centre.
        const int offset = static_cast<int>(static_cast<float>(k) * spacing + 0.5f);
        const float limit2 = reach2 * static_cast<float>(k * k);
        float lo = 0, hi = 0;
        if (pos - offset < 0 || pos + offset > extent - 1) continue;
        if (!tap(pos - offset, limit2, &lo) || !tap(pos + offset, limit2, &hi)) continue;
        const float u = static_cast<float>(offset) * inv_reach;
        const float w = 2.0f * (1.0f - u * u) * (1.0f - u * u);
        sum += w * 0.5f * (lo + hi);
        weight_sum += w;
      }
      const float v = sum / weight_sum;
      out[idx] = v > 0.0f ? value(v) : d0;
    }
  }
}

void combineTerrain(const CombineTerrainParams& p, const float* depth, const float* terrain,
                    const float* terrain_smooth, float* combined, glm::vec3* normals) {
  const ScreenParams& s = p.screen;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const bool ortho = s.ortho != 0;
  auto value = [&](float d) { return ortho ? d : 1.0f / d; };
  for (int y = 0; y < s.height; ++y) {
    for (int x = 0; x < s.width; ++x) {
      const int i = y * s.width + x;
      const float t = terrain[i];
      const bool on_terrain = ssao_on_terrain(depth[i], t, s.sky_depth, p.epsilon);
      // The smoothed terrain at half resolution (half pixel (hx, hy) = full pixel (2hx, 2hy)),
      // bilinear in value; with a neighbour on the sky, the pixel's own terrain.
      float v = 0.0f;
      bool complete = true;
      for (const HalfTap& tap : halfTaps(x, y, p.half_width, p.half_height)) {
        if (tap.weight == 0.0f) continue;
        const float sm = terrain_smooth[tap.hy * p.half_width + tap.hx];
        complete = complete && isSurface(sm, s.sky_depth);
        v += tap.weight * value(sm);
      }
      const float smooth = complete && v > 0.0f ? value(v) : t;
      combined[i] = on_terrain ? smooth : depth[i];
      // Only pixels the blur moved (MOVED in terrain.cl: 3e-4 relative) lose their normals.
      const bool moved = (smooth - t) * (smooth - t) > 3e-4f * 3e-4f * t * t;
      if (normals && p.has_normals && on_terrain && moved) normals[i] = glm::vec3(nan);
    }
  }
}

}  // namespace ssao::reference
