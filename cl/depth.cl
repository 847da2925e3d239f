// Hardware depth to planar view depth, so that engines hand over their depth buffer as it is.
// v in [0, 1], 0 at near (reversed: 1 at near), n and f the clip planes:
//   perspective   z = n f / (f - v (f - n)),  reversed z = n f / (n + v (f - n))
//   orthographic  z = n + v (f - n),          reversed z = f - v (f - n)
// (the reversed forms straight from v, whose precision is near 0 at far). The far value and
// beyond, and values that are not finite, are sky (+inf).
#include "screen.h"

__kernel void ssao_linearize_depth(__global const float* raw, __global float* depth,
                                   LinearizeDepthParams p) {
  const int width = p.screen.width, height = p.screen.height;
  SSAO_PIXEL(width, height);
  const float v = raw[idx];
  const float n = p.near_z, f = p.far_z, range = f - n;
  const float to_far = p.reversed ? v : 1.0f - v;  // 0 at the far plane
  const float z = p.screen.ortho ? (p.reversed ? f - v * range : n + v * range)
                                 : n * f / (p.reversed ? n + v * range : f - v * range);
  const float linear = to_far > 0.0f ? z : INFINITY;
  if (gx < width && gy < height) depth[idx] = linear;
}
