// The tangent plane of a pixel as a function of ray_depth's column and row (the ray casting's
// form, raycast.cl): for a perspective camera, the visible point at column jx and row jy of
// depth db lies on the tangent plane of pixel i iff 1 / db = P_i(jx, jy), with
//   P_i(j) = (jx ax + jy ay + a0 - nz) / dot(p_i, n_i),
// affine in j. Above the plane (where the ray casting's steps can be blocked) 1 / db is larger,
// when the camera sees the plane's front (dot(p_i, n_i) < 0). Shared by block_planes.cl,
// open_blocks.cl and their references.
#ifndef SSAO_CL_PLANE_H
#define SSAO_CL_PLANE_H

#include "params.h"

typedef struct {
  float x, y, c;  // P(j) = jx x + jy y + c
  float t;        // depth / -dot(p, n): +infinity where the camera does not see the front
                  // (and coefficients 0)
} SsaoPlane;

static inline SsaoPlane ssao_pixel_plane(ScreenParams s, int x, int y, float d, float nx, float ny,
                                         float nz) {
  const float cx1 = 2.0f * s.scale_x / s.width, cx0 = (1.0f / s.width - 1.0f) * s.scale_x - cx1;
  const float cy1 = -2.0f * s.scale_y / s.height;
  const float cy0 = (1.0f - 1.0f / s.height) * s.scale_y - cy1;
  const float px = (2.0f * (x + 0.5f) / s.width - 1.0f) * s.scale_x * d;
  const float py = (1.0f - 2.0f * (y + 0.5f) / s.height) * s.scale_y * d;
  const float k = px * nx + py * ny - d * nz;
  const float ax = cx1 * nx / k, ay = cy1 * ny / k, a0 = (cx0 * nx + cy0 * ny - nz) / k;
  // x - x is 0 for a finite x alone: a NaN or infinite coefficient, or sky (ray_depth's
  // +infinity), gives the plane 0 and t infinite.
  const int usable = k < 0.0f && d < INFINITY && (ax - ax) + (ay - ay) + (a0 - a0) == 0.0f;
  SsaoPlane plane;
  plane.x = usable ? ax : 0.0f;
  plane.y = usable ? ay : 0.0f;
  plane.c = usable ? a0 : 0.0f;
  plane.t = usable ? d / -k : INFINITY;
  return plane;
}

// The centre pixel of block (bx, by), on the screen.
static inline int ssao_block_centre(int b, int pixels) {
  const int c = b * SSAO_PLANE_BLOCK + SSAO_PLANE_BLOCK / 2;
  return c < pixels ? c : pixels - 1;
}

#endif
