#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

#include "reference/common.hpp"
#include "reference/kernels.hpp"

namespace ssao::reference {
namespace {

#include "terrain_ao.h"  // the terrain AO blur's taps

// cl/terrain_ao.cl's NOT_TERRAIN.
constexpr float kNotTerrain = 1e30f;

}  // namespace

void terrainAoDown(const TerrainAoParams& p, const float* depth, const float* terrain,
                   const float* ao, float* half_geometry, float* half_ao) {
  for (int hy = 0; hy < p.half_height; ++hy) {
    for (int hx = 0; hx < p.half_width; ++hx) {
      const size_t full = static_cast<size_t>(2 * hy) * p.full.width + 2 * hx;
      const size_t half = static_cast<size_t>(hy) * p.half_width + hx;
      const float d = depth[full];
      const bool on_terrain = ssao_on_terrain(d, terrain[full], p.full.sky_depth, p.epsilon);
      half_geometry[half] = on_terrain ? d
                            : isSurface(d, p.full.sky_depth)
                                ? -d
                                : std::numeric_limits<float>::infinity();
      half_ao[half] = ao[full];
    }
  }
}

void terrainAoBlur(const TerrainAoParams& p, const float* geometry, const float* ao_in,
                   const float* ao_base, float* out) {
  const ScreenParams& s = p.full;
  const int width = p.half_width, height = p.half_height;
  const bool horizontal = p.horizontal != 0, ortho = s.ortho != 0;
  const int extent = horizontal ? width : height;
  constexpr int offsets[SSAO_TERRAIN_AO_TAPS] = SSAO_TERRAIN_AO_OFFSETS;
  constexpr float shares[SSAO_TERRAIN_AO_TAPS] = SSAO_TERRAIN_AO_SHARES;
  struct Tap {
    float r2, ao, share;
  };
  std::vector<Tap> taps;
  taps.reserve(2 * SSAO_TERRAIN_AO_TAPS);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      const size_t idx = static_cast<size_t>(y) * width + x;
      const float g0 = geometry[idx];
      if (!isSurface(g0, s.sky_depth)) {
        out[idx] = horizontal ? ao_in[idx] : kNotTerrain;
        continue;
      }
      auto at = [&](int q) {
        return horizontal ? static_cast<size_t>(y) * width + q : static_cast<size_t>(q) * width + x;
      };
      const int pos = horizontal ? x : y;
      const PassAxis axis = ssao_pass_axis(horizontal, x, y, width, height, s.scale_x, s.scale_y);
      const float along_a = axis.along_a, along_b = axis.along_b, across_ndc = axis.across;
      const float m0 = ortho ? 1.0f : g0;
      const float e0 = (along_a * pos + along_b) * m0;
      const float across2 = ortho ? 1.0f : 1.0f + across_ndc * across_ndc;
      // The terrain taps (squared distance, AO, share); the nearest object among the taps
      // shortens the radius.
      taps.clear();
      float object2 = 1e30f;
      for (int k = 0; k < SSAO_TERRAIN_AO_TAPS; ++k) {
        for (const int offset : {-offsets[k], offsets[k]}) {
          const int q = pos + offset;
          if (q < 0 || q > extent - 1) continue;
          const float g = geometry[at(q)], d = std::fabs(g);
          if (!isSurface(d, s.sky_depth)) continue;
          const float m = ortho ? 1.0f : d;
          const float e = (along_a * q + along_b) * m - e0, z = d - g0;
          const float r2 = e * e + across2 * z * z;
          if (g > 0.0f)
            taps.push_back({r2, ao_in[at(q)], shares[k]});
          else
            object2 = std::min(object2, r2);
        }
      }
      const float radius = std::min(p.radius, p.object_scale * std::sqrt(object2));
      const float inv_r2 = 1.0f / std::max(radius * radius, 1e-30f);
      float sum = ao_in[idx], weight_sum = 1.0f;
      for (const Tap& tap : taps) {
        const float u = std::min(tap.r2 * inv_r2, 1.0f);
        const float w = tap.share * (1.0f - u) * (1.0f - u);
        sum += w * tap.ao;
        weight_sum += w;
      }
      out[idx] = horizontal ? sum / weight_sum : sum / weight_sum - ao_base[idx];
    }
  }
}

void terrainAoUp(const TerrainAoParams& p, const float* depth, const float* terrain,
                 const float* half_change, const float* ao_in, float* ao_out) {
  const ScreenParams& s = p.full;
  for (int y = 0; y < s.height; ++y) {
    for (int x = 0; x < s.width; ++x) {
      const size_t i = static_cast<size_t>(y) * s.width + x;
      ao_out[i] = ao_in[i];
      if (!ssao_on_terrain(depth[i], terrain[i], s.sky_depth, p.epsilon)) continue;
      float change = 0.0f;
      bool complete = true;
      for (const HalfTap& tap : halfTaps(x, y, p.half_width, p.half_height)) {
        if (tap.weight == 0.0f) continue;
        const size_t h = static_cast<size_t>(tap.hy) * p.half_width + tap.hx;
        complete = complete && half_change[h] < kNotTerrain;
        change += tap.weight * half_change[h];
      }
      if (complete) ao_out[i] = std::min(std::max(ao_in[i] + change, 0.0f), 1.0f);
    }
  }
}

}  // namespace ssao::reference
