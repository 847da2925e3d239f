// ssao_occluder_widths: per pixel, the world-space width of the object it shows (params.h,
// OccluderWidthParams): the narrower of its row's and its column's run of continuous depth,
// times the pixel's size at that depth; a very large number where a run is open (a wide object)
// or the pixel is sky. What reads it: raycast.cl's thin-occluder test. A depth buffer has no
// back faces, but an object a few pixels wide is seldom deep.
#include "screen.h"

__kernel void ssao_occluder_widths(__global const float* depth, __global float* widths,
                                   OccluderWidthParams p) {
  SSAO_SCREEN(p.screen);
  SSAO_PIXEL(width, height);
  const float d = depth[idx];
  // Each direction's run grows while its next pixel is on the image and continues the depth.
  int go_l = 1, go_r = 1, go_u = 1, go_d = 1, run_x = 1, run_y = 1;
  float l = d, r = d, u = d, w = d;
#pragma unroll
  for (int k = 1; k <= SSAO_WIDTH_RUN; ++k) {
    const float vl = x - k >= 0 ? depth[idx - k] : 0.0f;
    const float vr = x + k < width ? depth[idx + k] : 0.0f;
    const float vu = depth[idx - (long)(y - max(y - k, 0)) * width];
    const float vd = depth[idx + (long)(min(y + k, height - 1) - y) * width];
    go_l &= (x - k >= 0) & (ssao_abs(vl - l) < SSAO_WIDTH_CONTINUITY * l);
    go_r &= (x + k < width) & (ssao_abs(vr - r) < SSAO_WIDTH_CONTINUITY * r);
    go_u &= (y - k >= 0) & (ssao_abs(vu - u) < SSAO_WIDTH_CONTINUITY * u);
    go_d &= (y + k < height) & (ssao_abs(vd - w) < SSAO_WIDTH_CONTINUITY * w);
    run_x += go_l + go_r;
    run_y += go_u + go_d;
    l = vl;
    r = vr;
    u = vu;
    w = vd;
  }
  const float pixel = 2.0f * scale_x / width * (ortho ? 1.0f : d);
  const float wide = 1e30f;
  const float wx = (go_l | go_r) ? wide : (float)run_x * pixel;
  const float wy = (go_u | go_d) ? wide : (float)run_y * pixel;
  const float out = ssao_is_surface(d, sky_depth) ? fmin(wx, wy) : wide;
  if (gx < width && gy < height) widths[idx] = out;
}
