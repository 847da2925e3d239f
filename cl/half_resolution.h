// The half-resolution images of double depth: half pixel (hx, hy) is full pixel (2 hx, 2 hy).
#ifndef SSAO_CL_HALF_RESOLUTION_H
#define SSAO_CL_HALF_RESOLUTION_H

// The 2 x 2 half pixels a full pixel (x, y) interpolates bilinearly: (hx0 | hx1, hy0 | hy1) with
// weights w00, w10, w01, w11 (those of hx1 and hy1 are 0 on even columns and rows). An odd
// pixel lies halfway to the next half pixel; past the last one (even sizes) it is extrapolated
// from the one before, so the edge row and column keep their slope.
#define SSAO_HALF_NEIGHBOURS(x, y, half_width, half_height)                    \
  const int hx0 = (x) >> 1, hy0 = (y) >> 1;                                    \
  const int next_x = hx0 + 1 < (half_width), next_y = hy0 + 1 < (half_height); \
  const int hx1 = ((x)&1) ? (next_x ? hx0 + 1 : max(hx0 - 1, 0)) : hx0;        \
  const int hy1 = ((y)&1) ? (next_y ? hy0 + 1 : max(hy0 - 1, 0)) : hy0;        \
  const float fx = ((x)&1) && hx1 != hx0 ? (next_x ? 0.5f : -0.5f) : 0.0f;     \
  const float fy = ((y)&1) && hy1 != hy0 ? (next_y ? 0.5f : -0.5f) : 0.0f;     \
  const float w00 = (1.0f - fx) * (1.0f - fy), w10 = fx * (1.0f - fy);         \
  const float w01 = (1.0f - fx) * fy, w11 = fx * fy

#endif
