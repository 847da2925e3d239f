// The summary of each block of SSAO_PLANE_BLOCK x SSAO_PLANE_BLOCK pixels that open_blocks.cl
// decides from (params.h, SSAO_PLANE_*): how far its depths rise above its reference plane, and
// how far its pixels' own tangent planes stray from it. Two passes: ssao_plane_columns, one
// work-item per column of a row of blocks, its SSAO_PLANE_BLOCK rows unrolled (the work-items of
// a row read neighbouring pixels: vector loads on a CPU, coalesced on a GPU); then
// ssao_block_planes, one work-item per block, over its columns.
#include "plane.h"
#include "screen.h"

// The reference plane of block (bx, by): its centre pixel's (0 where that is sky).
static inline SsaoPlane ssao_reference_plane(__global const float* ray_depth,
                                             __global const float* normals, ScreenParams s, int bx,
                                             int by) {
  const int x = ssao_block_centre(bx, s.width), y = ssao_block_centre(by, s.height);
  const int plane = s.width * s.height, i = y * s.width + x;
  return ssao_pixel_plane(s, x, y, ray_depth[SSAO_RAY_DEPTH_INDEX(x, y, s.width)], normals[i],
                          normals[plane + i], normals[2 * plane + i]);
}

__kernel void ssao_plane_columns(__global const float* ray_depth, __global const float* normals,
                                 __global float* columns, BlockPlanesParams p) {
  SSAO_SCREEN(p.screen);
  const int gx = get_global_id(0), by = min((int)get_global_id(1), p.blocks_y - 1);
  const int x = SSAO_COLUMN(gx, width);
  // Indices built from the work-item id (screen.h): the rows' loads are vector loads.
  const size_t column = SSAO_COLUMN_INDEX(width);
  const SsaoPlane ref =
      ssao_reference_plane(ray_depth, normals, p.screen, x / SSAO_PLANE_BLOCK, by);
  const int plane = width * height;
  float e = -INFINITY, d_min = INFINITY, d_max = -INFINITY;
  float lo_x = INFINITY, lo_y = INFINITY, lo_0 = INFINITY;
  float hi_x = -INFINITY, hi_y = -INFINITY, hi_0 = -INFINITY;
  float t_min = INFINITY, t_max = -INFINITY;
  float x_min = INFINITY, x_max = -INFINITY, y_min = INFINITY, y_max = -INFINITY;
#pragma unroll
  for (int k = 0; k < SSAO_PLANE_BLOCK; ++k) {
    const int y = min(by * SSAO_PLANE_BLOCK + k, height - 1);
    const float d = ray_depth[(size_t)(y + 1) * SSAO_RAY_DEPTH_STRIDE(width) + column + 1];
    // Rows past the screen's edge repeat its last row: the same values, no change to the range.
    const int surface = d < INFINITY;  // ray_depth: a surface's depth, or +infinity
    const size_t i = (size_t)y * width + column;
    const SsaoPlane own =
        ssao_pixel_plane(p.screen, x, y, d, normals[i], normals[plane + i], normals[2 * plane + i]);
    const float rise = 1.0f / d - ((float)(x + 1) * ref.x + ((float)(y + 1) * ref.y + ref.c));
    const float view_x = SSAO_VIEW_X(x, d), view_y = SSAO_VIEW_Y(y, d);
    e = surface ? SSAO_MAX(e, rise) : e;
    d_min = surface ? SSAO_MIN(d_min, d) : d_min;
    d_max = surface ? SSAO_MAX(d_max, d) : d_max;
    lo_x = surface ? SSAO_MIN(lo_x, own.x - ref.x) : lo_x;
    lo_y = surface ? SSAO_MIN(lo_y, own.y - ref.y) : lo_y;
    lo_0 = surface ? SSAO_MIN(lo_0, own.c - ref.c) : lo_0;
    hi_x = surface ? SSAO_MAX(hi_x, own.x - ref.x) : hi_x;
    hi_y = surface ? SSAO_MAX(hi_y, own.y - ref.y) : hi_y;
    hi_0 = surface ? SSAO_MAX(hi_0, own.c - ref.c) : hi_0;
    t_min = surface ? SSAO_MIN(t_min, own.t) : t_min;
    t_max = surface ? SSAO_MAX(t_max, own.t) : t_max;
    x_min = surface ? SSAO_MIN(x_min, view_x) : x_min;
    x_max = surface ? SSAO_MAX(x_max, view_x) : x_max;
    y_min = surface ? SSAO_MIN(y_min, view_y) : y_min;
    y_max = surface ? SSAO_MAX(y_max, view_y) : y_max;
  }
  const int count = width * p.blocks_y, at = by * width + x;
  if (gx < width && (int)get_global_id(1) < p.blocks_y) {
    columns[SSAO_PLANE_E * count + at] = e;
    columns[SSAO_PLANE_D_MIN * count + at] = d_min;
    columns[SSAO_PLANE_D_MAX * count + at] = d_max;
    columns[SSAO_PLANE_LO_X * count + at] = lo_x;
    columns[SSAO_PLANE_LO_Y * count + at] = lo_y;
    columns[SSAO_PLANE_LO_0 * count + at] = lo_0;
    columns[SSAO_PLANE_HI_X * count + at] = hi_x;
    columns[SSAO_PLANE_HI_Y * count + at] = hi_y;
    columns[SSAO_PLANE_HI_0 * count + at] = hi_0;
    columns[SSAO_PLANE_T_MIN * count + at] = t_min;
    columns[SSAO_PLANE_T_MAX * count + at] = t_max;
    columns[SSAO_PLANE_X_MIN * count + at] = x_min;
    columns[SSAO_PLANE_X_MAX * count + at] = x_max;
    columns[SSAO_PLANE_Y_MIN * count + at] = y_min;
    columns[SSAO_PLANE_Y_MAX * count + at] = y_max;
  }
}

__kernel void ssao_block_planes(__global const float* ray_depth, __global const float* normals,
                                __global const float* columns, __global float* planes,
                                BlockPlanesParams p) {
  const int width = p.screen.width;
  const int bx = min((int)get_global_id(0), p.blocks_x - 1);
  const int by = min((int)get_global_id(1), p.blocks_y - 1);
  const int count = width * p.blocks_y, blocks = p.blocks_x * p.blocks_y;
  const int x0 = bx * SSAO_PLANE_BLOCK, x1 = min(x0 + SSAO_PLANE_BLOCK, width);
  const int b = by * p.blocks_x + bx;
  const int store = (int)get_global_id(0) < p.blocks_x && (int)get_global_id(1) < p.blocks_y;
  for (int c = 0; c < SSAO_PLANE_COLUMN_CHANNELS; ++c) {
    const int is_max = ssao_plane_channel_is_max(c);
    float v = is_max ? -INFINITY : INFINITY;
    for (int x = x0; x < x1; ++x) {
      const float u = columns[c * count + by * width + x];
      v = is_max ? SSAO_MAX(v, u) : SSAO_MIN(v, u);
    }
    if (store) planes[c * blocks + b] = v;
  }
  const SsaoPlane ref = ssao_reference_plane(ray_depth, normals, p.screen, bx, by);
  if (store) {
    planes[SSAO_PLANE_P_X * blocks + b] = ref.x;
    planes[SSAO_PLANE_P_Y * blocks + b] = ref.y;
    planes[SSAO_PLANE_P_0 * blocks + b] = ref.c;
  }
}
