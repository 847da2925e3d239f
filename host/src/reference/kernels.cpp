#include "reference/kernels.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <tuple>
#include <vector>

namespace ssao::reference {
namespace {

using std::sqrt;
#include "hash.h"        // the kernels' integer hash, shared verbatim
#include "horizon.h"     // the horizon integral of gtao.cl
#include "rotation.h"    // and their polynomial cos/sin of the per-pixel angle
#include "terrain_ao.h"  // the terrain AO blur's taps

bool isSurface(float d, float sky_depth) {
  return ssao_is_surface(d, sky_depth);
}

glm::vec2 scaleOf(const ScreenParams& s) {
  return {s.scale_x, s.scale_y};
}

glm::vec3 viewPosition(const ScreenParams& s, float px, float py, float depth) {
  const glm::vec2 ndc(2.0f * px / s.width - 1.0f, 1.0f - 2.0f * py / s.height);
  const glm::vec2 xy = ndc * scaleOf(s) * (s.ortho ? 1.0f : depth);
  return {xy.x, xy.y, -depth};
}

glm::vec2 projectToPixel(const ScreenParams& s, const glm::vec3& v) {
  const glm::vec2 ndc = glm::vec2(v.x, v.y) / (scaleOf(s) * (s.ortho ? 1.0f : -v.z));
  return {(ndc.x + 1.0f) * 0.5f * s.width, (1.0f - ndc.y) * 0.5f * s.height};
}

glm::vec3 towardsEye(const ScreenParams& s, const glm::vec3& p) {
  return s.ortho ? glm::vec3(0, 0, 1) : glm::normalize(-p);
}

// The one-sided difference towards the neighbour nearer in depth (see cl/normals.cl).
bool pickTangent(const ScreenParams& s, const float* depth, int x, int y, int dx, int dy,
                 glm::vec3* tangent) {
  const float d0 = depth[y * s.width + x];
  const glm::vec3 p0 = viewPosition(s, x + 0.5f, y + 0.5f, d0);
  auto neighbour = [&](int sign, float* d) {
    const int nx = x + sign * dx, ny = y + sign * dy;
    if (nx < 0 || nx >= s.width || ny < 0 || ny >= s.height) return false;
    *d = depth[ny * s.width + nx];
    return isSurface(*d, s.sky_depth);
  };
  float d_lo = 0, d_hi = 0;
  const bool ok_lo = neighbour(-1, &d_lo), ok_hi = neighbour(+1, &d_hi);
  if (!ok_lo && !ok_hi) return false;
  const bool use_hi = ok_hi && (!ok_lo || std::fabs(d_hi - d0) < std::fabs(d_lo - d0));
  if (use_hi)
    *tangent = viewPosition(s, x + dx + 0.5f, y + dy + 0.5f, d_hi) - p0;
  else
    *tangent = p0 - viewPosition(s, x - dx + 0.5f, y - dy + 0.5f, d_lo);
  return true;
}

// Duff et al. 2017, as in cl/raycast.cl.
void basisAround(const glm::vec3& n, glm::vec3* t, glm::vec3* b) {
  const float sign = n.z >= 0.0f ? 1.0f : -1.0f;
  const float a = -1.0f / (sign + n.z);
  const float c = n.x * n.y * a;
  *t = {1.0f + sign * n.x * n.x * a, sign * c, -sign * n.x};
  *b = {c, sign + n.y * n.y * a, -n.y};
}

}  // namespace

void normals(const NormalsParams& p, const float* depth, const glm::vec3* normals_in,
             glm::vec3* out) {
  const ScreenParams& s = p.screen;
  glm::mat3 to_view;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) to_view[c][r] = p.to_view[3 * r + c];
  for (int y = 0; y < s.height; ++y) {
    for (int x = 0; x < s.width; ++x) {
      const int idx = y * s.width + x;
      const float d0 = depth[idx];
      if (!isSurface(d0, s.sky_depth)) {
        out[idx] = {0, 0, 1};
        continue;
      }
      const glm::vec3 p0 = viewPosition(s, x + 0.5f, y + 0.5f, d0);
      const glm::vec3 to_eye = towardsEye(s, p0);
      glm::vec3 n(0.0f);
      bool have = false;
      if (p.has_input && normals_in) {
        const glm::vec3 v = to_view * normals_in[idx];
        const float len2 = glm::dot(v, v);
        have = len2 > 1e-12f && len2 < 1e30f;
        if (have) n = v / std::sqrt(len2);
      }
      if (!have) {
        glm::vec3 tx, ty;
        // Rows grow downwards and view +Y upwards: the vertical "high" neighbour is row y - 1.
        const bool ok_x = pickTangent(s, depth, x, y, 1, 0, &tx);
        const bool ok_y = pickTangent(s, depth, x, y, 0, -1, &ty);  // both tangents, always
        const bool ok = ok_x && ok_y;
        const glm::vec3 c = glm::cross(tx, ty);
        n = ok && glm::dot(c, c) > 0.0f ? glm::normalize(c) : to_eye;
      }
      if (glm::dot(n, to_eye) < 0.0f) n = -n;
      out[idx] = n;
    }
  }
}

namespace {

// The rays of pixel (x, y) blocked within the radius (cl/raycast.cl's march).
int blockedRays(const RaycastParams& a, const std::vector<glm::vec4>& directions,
                const float* depth, const glm::vec3* normals, int x, int y) {
  const ScreenParams& s = a.screen;
  const int steps = a.step_count;
  const float d = depth[y * s.width + x];
  const glm::vec3 p = viewPosition(s, x + 0.5f, y + 0.5f, d);
  const glm::vec3 n = normals[y * s.width + x];
  glm::vec3 t, b;
  basisAround(n, &t, &b);

  const float r = a.radius * (1.0f + a.expand_coef * std::max(0.0f, d - a.expand_start));
  const float thickness = a.thickness_scale * r;
  const glm::vec3 origin = p + n * a.normal_bias * r;

  // Per-pixel rotation of the direction set and jitter of the step positions.
  const unsigned h = ssao_noise_rotation(x, y, a.seed, a.tiled);
  const float jitter = ssao_noise_jitter(x, y, a.seed, a.tiled, h);
  const float ca = ssao_rotation_cos(h), sa = ssao_rotation_sin(h);

  int blocked = 0;
  for (const glm::vec4& tap : directions) {
    const float ru = ca * tap.x - sa * tap.y, rv = sa * tap.x + ca * tap.y;
    glm::vec3 dir = (t * ru + b * rv + n * tap.z) * r;
    dir.z *= a.depth_range;
    bool hit = false;
    for (int k = 0; k < steps && !hit; ++k) {
      const glm::vec3 q = origin + dir * ((k + jitter) * (1.0f / steps));
      if (q.z >= 0.0f) continue;  // behind the camera: no evidence
      const glm::vec2 pix = projectToPixel(s, q);
      if (!(pix.x >= 0.0f && pix.x < s.width && pix.y >= 0.0f && pix.y < s.height))
        continue;  // off screen: no evidence either way, counted as open
      const int ix = static_cast<int>(pix.x), iy = static_cast<int>(pix.y);
      const float db = depth[iy * s.width + ix];
      const float gap = -q.z - db;  // > 0: the step is behind the visible surface
      // Only a visible point above the tangent plane at p can block a hemisphere ray.
      const glm::vec3 visible = viewPosition(s, ix + 0.5f, iy + 0.5f, db);
      const float above = glm::dot(visible - p, n);
      hit = isSurface(db, s.sky_depth) && gap > a.depth_epsilon * -q.z && gap < thickness &&
            above > a.depth_epsilon * d;
    }
    blocked += hit;
  }
  return blocked;
}

}  // namespace

void raycast(const RaycastParams& a, const float* depth, const glm::vec3* normals, float* ao) {
  const ScreenParams& s = a.screen;
  const std::vector<glm::vec4> directions = cosineDirections(a.ray_count);
  const std::vector<float> tone = toneTable(a.ray_count, a.brightness, a.contrast);
  for (int y = 0; y < s.height; ++y) {
    for (int x = 0; x < s.width; ++x) {
      const int idx = y * s.width + x;
      ao[idx] = isSurface(depth[idx], s.sky_depth)
                    ? tone[blockedRays(a, directions, depth, normals, x, y)]
                    : 1.0f;
    }
  }
}

void detail(const DetailParams& a, const float* depth, const glm::vec3* normals, float* ao) {
  const ScreenParams& s = a.rays.screen;
  const std::vector<glm::vec4> directions = cosineDirections(a.rays.ray_count);
  for (int y = 0; y < s.height; ++y) {
    for (int x = 0; x < s.width; ++x) {
      const int idx = y * s.width + x;
      const float d = depth[idx];
      if (!isSurface(d, s.sky_depth)) continue;  // sky keeps its 1
      const float occlusion =
          static_cast<float>(blockedRays(a.rays, directions, depth, normals, x, y)) /
          a.rays.ray_count;
      const float fade = std::max(0.0f, 1.0f - a.fade_out * d);
      ao[idx] *= 1.0f - a.strength * fade * occlusion;
    }
  }
}

void gtao(const GtaoParams& a, const float* depth, const glm::vec3* normals, float* ao) {
  const ScreenParams& s = a.screen;
  const std::vector<float> rotation = sliceRotations(a.slice_count);
  const std::vector<float> tone = toneTable(kGtaoToneSteps, a.brightness, a.contrast);
  for (int y = 0; y < s.height; ++y) {
    for (int x = 0; x < s.width; ++x) {
      const int idx = y * s.width + x;
      const float d = depth[idx];
      if (!isSurface(d, s.sky_depth)) {
        ao[idx] = 1.0f;
        continue;
      }
      const glm::vec3 p = viewPosition(s, x + 0.5f, y + 0.5f, d);
      const glm::vec3 n = normals[idx];
      const glm::vec3 v = towardsEye(s, p);
      const float r = a.radius * (1.0f + a.expand_coef * std::max(0.0f, d - a.expand_start));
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
            const float db = depth[iy * s.width + ix];
            const glm::vec3 delta = viewPosition(s, ix + 0.5f, iy + 0.5f, db) - p;
            if (!isSurface(db, s.sky_depth) || !(glm::dot(delta, delta) > 0.0f)) continue;
            const float elevation = glm::dot(delta, v) / glm::length(delta);  // cos to v
            const glm::vec3 scaled(delta.x, delta.y, delta.z / a.depth_range);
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

namespace {

// cl/half_resolution.h's SSAO_HALF_NEIGHBOURS: the 2 x 2 half pixels full pixel (x, y)
// interpolates, with their bilinear weights; odd pixels halfway to the next half pixel, or past the
// last one extrapolated from the one before.
struct HalfTap {
  int hx, hy;
  float weight;
};

std::array<HalfTap, 4> halfTaps(int x, int y, int half_width, int half_height) {
  auto between = [](int full, int half_extent, int* h1, float* f) {
    const int h0 = full / 2;
    const bool next = h0 + 1 < half_extent;
    *h1 = full % 2 ? (next ? h0 + 1 : std::max(h0 - 1, 0)) : h0;
    *f = full % 2 && *h1 != h0 ? (next ? 0.5f : -0.5f) : 0.0f;
    return h0;
  };
  int hx1 = 0, hy1 = 0;
  float fx = 0, fy = 0;
  const int hx0 = between(x, half_width, &hx1, &fx);
  const int hy0 = between(y, half_height, &hy1, &fy);
  return {HalfTap{hx0, hy0, (1 - fx) * (1 - fy)}, HalfTap{hx1, hy0, fx * (1 - fy)},
          HalfTap{hx0, hy1, (1 - fx) * fy}, HalfTap{hx1, hy1, fx * fy}};
}

}  // namespace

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
  // View-space position of coordinate t along the pass at depth d, as (along, across, depth).
  const float along_a = horizontal ? 2.0f * s.scale_x / s.width : -2.0f * s.scale_y / s.height;
  const float along_b =
      horizontal ? s.scale_x * (1.0f / s.width - 1.0f) : s.scale_y * (1.0f - 1.0f / s.height);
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
      const float across_ndc = horizontal ? s.scale_y * (1.0f - 2.0f * (y + 0.5f) / s.height)
                                          : s.scale_x * (2.0f * (x + 0.5f) / s.width - 1.0f);
      auto position = [&](float t, float d) {
        const float m = ortho ? 1.0f : d;
        return glm::vec3((along_a * t + along_b) * m, across_ndc * m, d);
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

namespace {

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
  const float along_a = horizontal ? 2.0f * s.scale_x / width : -2.0f * s.scale_y / height;
  const float along_b =
      horizontal ? s.scale_x * (1.0f / width - 1.0f) : s.scale_y * (1.0f - 1.0f / height);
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
      const float across_ndc = horizontal ? s.scale_y * (1.0f - 2.0f * (y + 0.5f) / height)
                                          : s.scale_x * (2.0f * (x + 0.5f) / width - 1.0f);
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

void blur(const BlurParams& a, const float* ao_in, const float* depth, float* ao_out) {
  const ScreenParams& s = a.screen;
  const int step_x = a.horizontal, step_y = 1 - a.horizontal;
  const float* spatial = a.spatial;
  auto surfaceAt = [&](int x, int y, float* d) {
    if (x < 0 || x >= s.width || y < 0 || y >= s.height) return false;
    *d = depth[y * s.width + x];
    return isSurface(*d, s.sky_depth);
  };
  for (int y = 0; y < s.height; ++y) {
    for (int x = 0; x < s.width; ++x) {
      const int idx = y * s.width + x;
      const float a0 = ao_in[idx];
      const float d0 = depth[idx];
      if (!isSurface(d0, s.sky_depth)) {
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
      float sum = a0 * spatial[0], weight_sum = spatial[0];
      for (int i = -a.taps; i <= a.taps; ++i) {
        float di = 0;
        if (i == 0 || !surfaceAt(x + i * step_x, y + i * step_y, &di)) continue;
        const float off_plane = std::fabs(di - (d0 + slope * i));
        const float w = spatial[std::abs(i)] * std::max(0.0f, 1.0f - sensitivity * off_plane);
        sum += w * ao_in[(y + i * step_y) * s.width + x + i * step_x];
        weight_sum += w;
      }
      ao_out[idx] = a0 + (sum / weight_sum - a0) * a.strength;
    }
  }
}

}  // namespace ssao::reference
