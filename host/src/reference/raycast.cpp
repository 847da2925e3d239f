#include <algorithm>
#include <limits>
#include <vector>

#include "reference/common.hpp"
#include "reference/kernels.hpp"

namespace ssao::reference {
namespace {

#include "hash.h"      // the kernels' integer hash, shared verbatim
#include "rotation.h"  // and their polynomial cos/sin of the per-pixel angle

glm::vec2 projectToPixel(const ScreenParams& s, const glm::vec3& v) {
  const glm::vec2 ndc = glm::vec2(v.x, v.y) / (scaleOf(s) * (s.ortho ? 1.0f : -v.z));
  return {(ndc.x + 1.0f) * 0.5f * s.width, (1.0f - ndc.y) * 0.5f * s.height};
}

// Duff et al. 2017, as in cl/raycast.cl.
void basisAround(const glm::vec3& n, glm::vec3* t, glm::vec3* b) {
  const float sign = n.z >= 0.0f ? 1.0f : -1.0f;
  const float a = -1.0f / (sign + n.z);
  const float c = n.x * n.y * a;
  *t = {1.0f + sign * n.x * n.x * a, sign * c, -sign * n.x};
  *b = {c, sign + n.y * n.y * a, -n.y};
}

// The depth of pixel (x, y), on the image, from rayDepth's image.
float depthAt(const ScreenParams& s, const float* ray_depth, int x, int y) {
  return ray_depth[SSAO_RAY_DEPTH_INDEX(x, y, s.width)];
}

// The rays of pixel (x, y) blocked within the radius (cl/raycast.cl's march).
int blockedRays(const RaycastParams& a, const std::vector<glm::vec4>& directions,
                const float* ray_depth, const glm::vec3* normals, const float* widths, int x,
                int y) {
  const ScreenParams& s = a.screen;
  const int steps = a.step_count;
  const float d = depthAt(s, ray_depth, x, y);
  const glm::vec3 p = viewPosition(s, x + 0.5f, y + 0.5f, d);
  const glm::vec3 n = normals[y * s.width + x];
  glm::vec3 t, b;
  basisAround(n, &t, &b);

  const float r = ssao_hemisphere_radius(a.hemisphere, d);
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
    dir.z *= a.hemisphere.depth_range;
    bool hit = false;
    float nearest_gap = std::numeric_limits<float>::infinity();  // of the blocking steps
    int gap_pixel = 0;
    // The ray's steps over the radius, then its near steps within near_reach radii.
    for (int k = 0; k < steps + a.near_step_count; ++k) {
      const bool near_step = k >= steps;
      const float along = near_step ? (k - steps + jitter) * (a.near_reach / a.near_step_count)
                                    : (k + jitter) * (1.0f / steps);
      const glm::vec3 q = origin + dir * along;
      if (q.z >= 0.0f) continue;  // behind the camera: no evidence
      const glm::vec2 pix = projectToPixel(s, q);
      if (!(pix.x >= 0.0f && pix.x < s.width && pix.y >= 0.0f && pix.y < s.height))
        continue;  // off screen: no evidence either way, counted as open
      const int ix = static_cast<int>(pix.x), iy = static_cast<int>(pix.y);
      const float db = depthAt(s, ray_depth, ix, iy);
      const float gap = -q.z - db;  // > 0: the step is behind the visible surface
      // Only a visible point above the tangent plane at p can block a hemisphere ray.
      const glm::vec3 visible = viewPosition(s, ix + 0.5f, iy + 0.5f, db);
      const float above = glm::dot(visible - p, n);
      const bool blocks = isSurface(db, s.sky_depth) && gap > a.depth_epsilon * -q.z &&
                          gap < (near_step ? a.near_reach * thickness : thickness) &&
                          above > a.depth_epsilon * d;
      hit = hit || blocks;
      if (blocks && gap < nearest_gap) {
        nearest_gap = gap;
        gap_pixel = iy * s.width + ix;
      }
    }
    // The thin-occluder test: behind an object by more than its width times the scale, the
    // ray passes behind it.
    if (hit && a.thin_width_scale > 0.0f)
      hit = nearest_gap < a.thin_width_scale * widths[gap_pixel];
    blocked += hit;
  }
  return blocked;
}

}  // namespace

void raycast(const RaycastParams& a, const RaycastTables& tables, const float* ray_depth,
             const glm::vec3* normals, const float* tiles, const float* widths, float* ao) {
  const ScreenParams& s = a.screen;
  for (int y = 0; y < s.height; ++y) {
    for (int x = 0; x < s.width; ++x) {
      const bool surface = isSurface(depthAt(s, ray_depth, x, y), s.sky_depth);
      const bool sampled = surface && tileHasSurface(tiles, s.width, x, y);
      ao[y * s.width + x] =
          !surface ? 1.0f
          : sampled
              ? tables.tone[blockedRays(a, tables.directions, ray_depth, normals, widths, x, y)]
              : tables.tone[0];
    }
  }
}

void detail(const DetailParams& a, const DetailTables& tables, const float* ray_depth,
            const glm::vec3* normals, const float* tiles, const float* widths, float* ao) {
  const ScreenParams& s = a.rays.screen;
  for (int y = 0; y < s.height; ++y) {
    for (int x = 0; x < s.width; ++x) {
      const float d = depthAt(s, ray_depth, x, y);
      if (!tileHasSurface(tiles, s.width, x, y) || !isSurface(d, s.sky_depth)) continue;  // sky
      const float occlusion = static_cast<float>(blockedRays(a.rays, tables.directions, ray_depth,
                                                             normals, widths, x, y)) /
                              a.rays.ray_count;
      const float fade = std::max(0.0f, 1.0f - a.fade_out * d);
      ao[y * s.width + x] *= 1.0f - a.strength * fade * occlusion;
    }
  }
}

}  // namespace ssao::reference
