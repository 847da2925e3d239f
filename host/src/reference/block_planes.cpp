#include <algorithm>
#include <cmath>

#include "reference/common.hpp"
#include "reference/kernels.hpp"

namespace ssao::reference {
namespace {

#include "plane.h"  // the pixels' plane functions, shared verbatim

float depthAt(const ScreenParams& s, const float* ray_depth, int x, int y) {
  return ray_depth[SSAO_RAY_DEPTH_INDEX(x, y, s.width)];
}

// The plane of block (bx, by)'s centre pixel, 0 where it is sky.
SsaoPlane referencePlane(const ScreenParams& s, const float* ray_depth, const glm::vec3* normals,
                         int bx, int by) {
  const int x = ssao_block_centre(bx, s.width), y = ssao_block_centre(by, s.height);
  const glm::vec3 n = normals[y * s.width + x];
  return ssao_pixel_plane(s, x, y, depthAt(s, ray_depth, x, y), n.x, n.y, n.z);
}

// Per channel, the block's value so far (the start of a maximum or a minimum).
void startSummary(float* v) {
  for (int c = 0; c < SSAO_PLANE_COLUMN_CHANNELS; ++c)
    v[c] = ssao_plane_channel_is_max(c) ? -INFINITY : INFINITY;
}

void addPixel(const ScreenParams& s, const SsaoPlane& ref, const float* ray_depth,
              const glm::vec3* normals, int x, int y, float* v) {
  const float d = depthAt(s, ray_depth, x, y);
  if (!(d < INFINITY)) return;  // sky
  const glm::vec3 n = normals[y * s.width + x];
  const SsaoPlane own = ssao_pixel_plane(s, x, y, d, n.x, n.y, n.z);
  const glm::vec3 point = viewPosition(s, x + 0.5f, y + 0.5f, d);
  float values[SSAO_PLANE_COLUMN_CHANNELS];
  values[SSAO_PLANE_E] = 1.0f / d - ((x + 1) * ref.x + ((y + 1) * ref.y + ref.c));
  values[SSAO_PLANE_D_MIN] = values[SSAO_PLANE_D_MAX] = d;
  values[SSAO_PLANE_LO_X] = values[SSAO_PLANE_HI_X] = own.x - ref.x;
  values[SSAO_PLANE_LO_Y] = values[SSAO_PLANE_HI_Y] = own.y - ref.y;
  values[SSAO_PLANE_LO_0] = values[SSAO_PLANE_HI_0] = own.c - ref.c;
  values[SSAO_PLANE_T_MIN] = values[SSAO_PLANE_T_MAX] = own.t;
  values[SSAO_PLANE_X_MIN] = values[SSAO_PLANE_X_MAX] = point.x;
  values[SSAO_PLANE_Y_MIN] = values[SSAO_PLANE_Y_MAX] = point.y;
  for (int c = 0; c < SSAO_PLANE_COLUMN_CHANNELS; ++c)
    v[c] = ssao_plane_channel_is_max(c) ? std::max(v[c], values[c]) : std::min(v[c], values[c]);
}

}  // namespace

void planeColumns(const BlockPlanesParams& p, const float* ray_depth, const glm::vec3* normals,
                  float* columns) {
  const ScreenParams& s = p.screen;
  const size_t count = static_cast<size_t>(s.width) * p.blocks_y;
  for (int by = 0; by < p.blocks_y; ++by)
    for (int x = 0; x < s.width; ++x) {
      const SsaoPlane ref = referencePlane(s, ray_depth, normals, x / SSAO_PLANE_BLOCK, by);
      float v[SSAO_PLANE_COLUMN_CHANNELS];
      startSummary(v);
      const int y1 = std::min((by + 1) * SSAO_PLANE_BLOCK, s.height);
      for (int y = by * SSAO_PLANE_BLOCK; y < y1; ++y)
        addPixel(s, ref, ray_depth, normals, x, y, v);
      for (int c = 0; c < SSAO_PLANE_COLUMN_CHANNELS; ++c)
        columns[c * count + static_cast<size_t>(by) * s.width + x] = v[c];
    }
}

void blockPlanes(const BlockPlanesParams& p, const float* ray_depth, const glm::vec3* normals,
                 const float* columns, float* planes) {
  const ScreenParams& s = p.screen;
  const size_t count = static_cast<size_t>(s.width) * p.blocks_y;
  const int blocks = p.blocks_x * p.blocks_y;
  for (int by = 0; by < p.blocks_y; ++by)
    for (int bx = 0; bx < p.blocks_x; ++bx) {
      const int b = by * p.blocks_x + bx;
      const int x1 = std::min((bx + 1) * SSAO_PLANE_BLOCK, s.width);
      for (int c = 0; c < SSAO_PLANE_COLUMN_CHANNELS; ++c) {
        float v = ssao_plane_channel_is_max(c) ? -INFINITY : INFINITY;
        for (int x = bx * SSAO_PLANE_BLOCK; x < x1; ++x) {
          const float u = columns[c * count + static_cast<size_t>(by) * s.width + x];
          v = ssao_plane_channel_is_max(c) ? std::max(v, u) : std::min(v, u);
        }
        planes[c * blocks + b] = v;
      }
      const SsaoPlane ref = referencePlane(s, ray_depth, normals, bx, by);
      planes[SSAO_PLANE_P_X * blocks + b] = ref.x;
      planes[SSAO_PLANE_P_Y * blocks + b] = ref.y;
      planes[SSAO_PLANE_P_0 * blocks + b] = ref.c;
    }
}

}  // namespace ssao::reference
