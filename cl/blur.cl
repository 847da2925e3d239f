// One 1-D pass of the depth-aware separable blur (BlurSSAO runs it horizontally, then
// vertically, BlurPassCount times). Tap i is weighted by
//   spatial[|i|]                        a Gaussian with sigma = TAPS / 2 pixels (BlurParams)
// * max(0, 1 - S * |d_i - (d_0 + i * slope)| / d_0)
// * clamp(1 + T - |n_i - n_0|, 0, 1)
// where S = BlurDepthSensitivity and slope is the centre's one-sided depth slope along the pass
// (from the neighbour nearer in depth). Measuring the distance to that plane instead of to d_0
// lets sloped surfaces blur like flat ones, while a depth discontinuity (more than 1/S of the
// depth away from the plane) stops the blur: occlusion does not leak onto unrelated geometry.
// n is the view-space normal's component along the pass (x for rows, y for columns), T how far
// it may change at full weight (BlurParams.normal_tolerance; the weight is 0 one unit further):
// fins, vents, grooves and folds are one continuous surface in depth, but their walls turn the
// normal, and the weight keeps the dark gap from being averaged with the ridges beside it
// (docs/ACCURACY.md, fine detail).
// Taps outside the image or on sky get weight 0: the depth comes from ray_depth.cl's image,
// +infinity there, and so the depth weight is 0 without a test of its own. Result: mix(ao_0,
// weighted mean, strength).
//
// The direction is a build option (HORIZONTAL; SSAO_PASS_TAP in screen.h). The spatial weights
// are a field of BlurParams (see there).
#include "screen.h"
#include "tiles.h"

#ifndef TAPS
#define TAPS 4
#endif

// A tap of the depth, at offset i along the pass in ray_depth's layout (params.h): along a row
// loaded under a mask as SSAO_PASS_TAP (its border is one pixel wide; a tap further off the image
// would read the next row), along a column from the border row where it is off the image.
#ifdef HORIZONTAL
#define SSAO_DEPTH_TAP(i) ((uint)(x + (i)) < (uint)width ? ray_depth[ridx + (i)] : INFINITY)
#else
#define SSAO_DEPTH_TAP(i) ray_depth[ridx + (long)(clamp(y + (i), -1, height) - y) * stride]
#endif

__kernel void ssao_blur(__global const float* ao_in, __global const float* ray_depth,
                        __global const float* normals, __global const int* tiles,
                        __global float* ao_out, BlurParams p) {
  const int width = p.screen.width, height = p.screen.height;
  const float sky_depth = p.screen.sky_depth;
  SSAO_PIXEL(width, height);
  const float a0 = ao_in[idx];
  float out = a0;  // sky keeps its AO
  // A work-group within a tile of sky has nothing to blur (tiles.h).
  if (ssao_group_has_surface(tiles, width)) {
    const uint stride = SSAO_RAY_DEPTH_STRIDE(width);
    const size_t ridx = SSAO_RAY_DEPTH_PIXEL(width);
    const float d_raw = ray_depth[ridx];
    const int surface = ssao_is_surface(d_raw, sky_depth);
    const float d0 = surface ? d_raw : 1.0f;

    const float d_lo = SSAO_DEPTH_TAP(-1), d_hi = SSAO_DEPTH_TAP(1);
    const int use_lo = ssao_is_surface(d_lo, sky_depth);
    const int use_hi = ssao_is_surface(d_hi, sky_depth);
    const float g_lo = d0 - d_lo, g_hi = d_hi - d0;
    const int hi = use_hi & (!use_lo | (g_hi * g_hi < g_lo * g_lo));
    const float slope = hi ? g_hi : (use_lo ? g_lo : 0.0f);

    const float sensitivity = p.depth_sensitivity / d0;
    // The normals are planar (x, then y, then z): the component along the pass is one plane.
#ifdef HORIZONTAL
    __global const float* normal_along = normals;
#else
    __global const float* normal_along = normals + (size_t)width * height;
#endif
    const float n0 = normal_along[idx];
    // The weights copied out of the argument first: Mesa's rusticl 22.3 (llvmpipe) crashes while
    // compiling reads of p.spatial[10] and beyond inside the tap loop. Unrolled, the copy is
    // the same registers on every driver.
    float spatial[TAPS + 1];
#pragma unroll
    for (int k = 0; k <= TAPS; ++k) spatial[k] = p.spatial[k];
    float sum = a0 * spatial[0], weight_sum = spatial[0];
#pragma unroll
    for (int i = -TAPS; i <= TAPS; ++i) {
      if (i == 0) continue;  // resolved at compile time: the loop is unrolled
      const float di = SSAO_DEPTH_TAP(i);
      const float ai = SSAO_PASS_TAP(ao_in, i);
      const float off = di - (d0 + slope * (float)i);
      const float off_plane = ssao_abs(off);
      const float dn = SSAO_PASS_TAP(normal_along, i) - n0;
      const float w_surface =
          SSAO_MAX(1.0f - sensitivity * off_plane, 0.0f) *
          SSAO_MIN(SSAO_MAX(1.0f + p.normal_tolerance - ssao_abs(dn), 0.0f), 1.0f);
      const float w = spatial[i < 0 ? -i : i] * w_surface;  // 0 off the image and on sky
      sum += w * ai;
      weight_sum += w;
    }
    out = surface ? a0 + (sum / weight_sum - a0) * p.strength : a0;
  }
  if (gx < width && gy < height) ao_out[idx] = out;
}
