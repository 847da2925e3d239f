// Double-depth SSAO (r_double_depth_ssao): the terrain, rendered into its own depth buffer, is
// blurred (blur.cl run on the terrain depth itself, which rounds off the facets of a coarse
// mesh) and the rest of the geometry is laid over it where it is in front of the terrain. The
// combined buffer feeds the SSAO passes. On terrain pixels the renderer's normals belong to the
// facets too, so they are marked unusable (NaN) and the normals pass reconstructs them from the
// smoothed depth.
#include "screen.h"

__kernel void ssao_combine_terrain(__global const float* depth, __global const float* terrain,
                                   __global const float* terrain_smooth, __global float* combined,
                                   __global float* normals, CombineTerrainParams p) {
  const int width = p.screen.width, height = p.screen.height;
  const float sky_depth = p.screen.sky_depth;
  SSAO_PIXEL(width, height);
  const float d = depth[idx], t = terrain[idx], ts = terrain_smooth[idx];
  // The pixel shows the terrain when the scene's depth is the terrain's (within epsilon); an
  // object in front of the terrain, or a pixel without terrain, keeps the scene's depth.
  const int on_terrain = ssao_is_surface(t, sky_depth) && !(d < t * (1.0f - p.epsilon));
  const float out = on_terrain ? ts : d;
  const int plane = width * height;
  if (gx < width && gy < height) {
    combined[idx] = out;
    if (p.has_normals && on_terrain) {
      normals[idx] = NAN;
      normals[plane + idx] = NAN;
      normals[2 * plane + idx] = NAN;
    }
  }
}

#ifndef TAPS
#define TAPS 8
#endif

// One 1-D pass of the terrain blur. The facets of a coarse terrain are as wide on screen as the
// mesh is coarse, so the blur works in world units: its taps are spaced so that they span the
// AO radius at the pixel's depth (radius_px / TAPS pixels apart, between pixels: linear
// interpolation), Gaussian weights of sigma = TAPS / 2 taps (half the radius).
// It averages inverse depth, which is affine in screen coordinates on any plane, in symmetric
// pairs of taps (+k, -k): the mean of a pair is exactly the centre's value on a plane, so slopes
// stay flat however wide the blur and only the kinks between facets are rounded off. A pair
// whose mean is more than 1 / sensitivity (relative) off the centre straddles a discontinuity
// (a hill before the terrain behind it) and is left out, as is a pair with a tap off the image
// or on the sky: the blur never tilts a surface.
__kernel void ssao_terrain_blur(__global const float* terrain, __constant float* spatial,
                                __global float* out, TerrainBlurParams p) {
  const int width = p.screen.width, height = p.screen.height;
  const float scale_x = p.screen.scale_x, sky_depth = p.screen.sky_depth;
  const int ortho = p.screen.ortho;
  SSAO_PIXEL(width, height);
  const float d_raw = terrain[idx];
  const int surface = ssao_is_surface(d_raw, sky_depth);
  const float d0 = surface ? d_raw : 1.0f;
  const float w0 = 1.0f / d0;
  const int extent = p.horizontal ? width : height;
  const int pos = p.horizontal ? x : y;
  const int stride = p.horizontal ? 1 : width;
  // Pixels per world unit at this depth, along x (square pixels: the same along y).
  const float pixels_per_unit = 0.5f * width / (scale_x * (ortho ? 1.0f : d0));
  const float spacing = fmin(fmax(p.radius * pixels_per_unit / TAPS, 1.0f), 64.0f);

  float sum = w0 * spatial[0], weight_sum = spatial[0];
#pragma unroll
  for (int k = 1; k <= TAPS; ++k) {
    // The pair at -k and +k tap spacings, each linearly interpolated between two pixels.
    const float p_lo = (float)pos - (float)k * spacing, p_hi = (float)pos + (float)k * spacing;
    const int valid = p_lo >= 0.0f && p_hi <= (float)(extent - 1);
    const int a0 = valid ? (int)p_lo : pos, b0 = valid ? (int)p_hi : pos;
    const int a1 = min(a0 + 1, extent - 1), b1 = min(b0 + 1, extent - 1);
    const float ta = p_lo - (float)a0, tb = p_hi - (float)b0;
    const float da0 = terrain[idx + (a0 - pos) * stride], da1 = terrain[idx + (a1 - pos) * stride];
    const float db0 = terrain[idx + (b0 - pos) * stride], db1 = terrain[idx + (b1 - pos) * stride];
    const int ok = valid && ssao_is_surface(da0, sky_depth) && ssao_is_surface(da1, sky_depth) &&
                   ssao_is_surface(db0, sky_depth) && ssao_is_surface(db1, sky_depth);
    const float pair =
        0.5f * ((1.0f - ta) / da0 + ta / da1) + 0.5f * ((1.0f - tb) / db0 + tb / db1);
    const float off = pair - w0;
    const int keep = ok && p.sensitivity * fmax(off, -off) <= w0;
    const float w = keep ? 2.0f * spatial[k] : 0.0f;
    sum += keep ? w * pair : 0.0f;
    weight_sum += w;
  }
  const float result = surface ? weight_sum / sum : d_raw;
  if (gx < width && gy < height) out[idx] = result;
}
