// ssao_ray_depth: the depth the ray casting, the horizon search and the blur read (params.h,
// RayDepthParams): surfaces as they are, +infinity for sky and on the border of one pixel
// around the image. One work-item per value: the launch grid is the screen with its border.
#include "screen.h"

__kernel void ssao_ray_depth(__global const float* depth, __global float* ray_depth,
                             RayDepthParams p) {
  const int width = p.screen.width, height = p.screen.height;
  const int gx = get_global_id(0), gy = get_global_id(1);  // pixel (gx - 1, gy - 1)
  const int y = min(gy, height + 1) - 1;
  // Indices built from get_global_id itself stay affine in it (screen.h): vector loads and
  // stores. The load under the mask: on the border there is no pixel to read.
  const size_t column = get_global_id(0);
  const int on_image = gx >= 1 && gx <= width && y >= 0 && y < height;
  const float d = on_image ? depth[(size_t)y * width + column - 1] : INFINITY;
  const float out = ssao_is_surface(d, p.screen.sky_depth) ? d : INFINITY;
  if (gx < SSAO_RAY_DEPTH_STRIDE(width) && gy < height + 2)
    ray_depth[(size_t)(y + 1) * SSAO_RAY_DEPTH_STRIDE(width) + column] = out;
}
