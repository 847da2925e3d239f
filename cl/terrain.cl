// Double-depth SSAO (r_double_depth_ssao): the terrain, rendered into its own depth buffer, is
// blurred (blur.cl run on the terrain depth itself, which rounds off the facets of a coarse
// mesh) and the rest of the geometry is laid over it where it is in front of the terrain. The
// combined buffer feeds the SSAO passes. On terrain pixels the renderer's normals belong to the
// facets too, so they are marked unusable (NaN) and the normals pass reconstructs them from the
// smoothed depth.
#include "screen.h"

__kernel void ssao_combine_terrain(__global const float* depth, __global const float* terrain,
                                   __global const float* terrain_smooth,
                                   __global float* combined, __global float* normals,
                                   int width, int height, float sky_depth, float epsilon,
                                   int has_normals) {
  const int gx = get_global_id(0);
  const int gy = get_global_id(1);
  const int x = min(gx, width - 1), y = min(gy, height - 1);
  const int idx = y * width + x;
  const float d = depth[idx], t = terrain[idx], ts = terrain_smooth[idx];
  // The pixel shows the terrain when the scene's depth is the terrain's (within epsilon); an
  // object in front of the terrain, or a pixel without terrain, keeps the scene's depth.
  const int on_terrain = is_surface(t, sky_depth) && !(d < t * (1.0f - epsilon));
  const float out = on_terrain ? ts : d;
  const int plane = width * height;
  if (gx < width && gy < height) {
    combined[idx] = out;
    if (has_normals && on_terrain) {
      normals[idx] = NAN;
      normals[plane + idx] = NAN;
      normals[2 * plane + idx] = NAN;
    }
  }
}
