// One 1-D pass of the depth-aware separable blur (BlurSSAO runs it horizontally, then
// vertically, BlurPassCount times). Tap i is weighted by
//   spatial[|i|]                        a Gaussian with sigma = TAPS / 2 pixels (BlurParams)
// * max(0, 1 - S * |d_i - (d_0 + i * slope)| / d_0)
// where S = BlurDepthSensitivity and slope is the centre's one-sided depth slope along the pass
// (from the neighbour nearer in depth). Measuring the distance to that plane instead of to d_0
// lets sloped surfaces blur like flat ones, while a depth discontinuity (more than 1/S of the
// depth away from the plane) stops the blur: occlusion does not leak onto unrelated geometry.
// Taps outside the image or on sky get weight 0. Result: mix(ao_0, weighted mean, strength).
//
// The direction is a build option (HORIZONTAL), so that every tap's address is the centre's plus
// a constant: PoCL loads whole vectors of taps instead of gathering them. Along a row, a tap
// off the image is loaded under a mask (it may lie outside the buffer); along a column, the
// clamped row is the same for the whole work-group row, so the load stays a vector load. The
// spatial weights are a field of BlurParams (see there).
#include "screen.h"

#ifndef TAPS
#define TAPS 4
#endif

// BLUR_TAP: tap i of the buffer along the pass. Along a row, a tap off the image reads 0, a
// depth that is not a surface: its weight is 0 without a test of its own. Along a column, it
// reads the nearest row on the image, and BLUR_ON_IMAGE (uniform across the row) zeroes it.
#ifdef HORIZONTAL
#define BLUR_TAP(buffer, i) (x + (i) >= 0 && x + (i) < width ? (buffer)[idx + (i)] : 0.0f)
#define BLUR_ON_IMAGE(i) 1
#else
#define BLUR_TAP(buffer, i) (buffer)[idx + (long)(clamp(y + (i), 0, height - 1) - y) * width]
#define BLUR_ON_IMAGE(i) (y + (i) >= 0 && y + (i) < height)
#endif

__kernel void ssao_blur(__global const float* ao_in, __global const float* depth,
                        __global float* ao_out, BlurParams p) {
  const int width = p.screen.width, height = p.screen.height;
  const float sky_depth = p.screen.sky_depth;
  SSAO_PIXEL(width, height);
  const float a0 = ao_in[idx];
  const float d_raw = depth[idx];
  const int surface = ssao_is_surface(d_raw, sky_depth);
  const float d0 = surface ? d_raw : 1.0f;

  const float d_lo = BLUR_TAP(depth, -1), d_hi = BLUR_TAP(depth, 1);
  const int use_lo = BLUR_ON_IMAGE(-1) & ssao_is_surface(d_lo, sky_depth);
  const int use_hi = BLUR_ON_IMAGE(1) & ssao_is_surface(d_hi, sky_depth);
  const float g_lo = d0 - d_lo, g_hi = d_hi - d0;
  const int hi = use_hi & (!use_lo | (g_hi * g_hi < g_lo * g_lo));
  const float slope = hi ? g_hi : (use_lo ? g_lo : 0.0f);

  const float sensitivity = p.depth_sensitivity / d0;
  float sum = a0 * p.spatial[0], weight_sum = p.spatial[0];
#pragma unroll
  for (int i = -TAPS; i <= TAPS; ++i) {
    if (i == 0) continue;  // resolved at compile time: the loop is unrolled
    const float di = BLUR_TAP(depth, i);
    const float ai = BLUR_TAP(ao_in, i);
    const float off = di - (d0 + slope * (float)i);
    const float off_plane = fmax(off, -off);
    const float w_depth = fmax(0.0f, 1.0f - sensitivity * off_plane);
    const float w = (BLUR_ON_IMAGE(i) & ssao_is_surface(di, sky_depth))
                        ? p.spatial[i < 0 ? -i : i] * w_depth
                        : 0.0f;
    sum += w * ai;
    weight_sum += w;
  }
  const float out = surface ? a0 + (sum / weight_sum - a0) * p.strength : a0;
  if (gx < width && gy < height) ao_out[idx] = out;
}
