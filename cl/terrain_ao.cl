// Double depth (r_double_depth_ssao), after the effect: the AO blurred along the terrain.
//
// Where a coarse terrain's facets are wider than the AO radius, the occlusion of its relief gathers
// at the kinks between facets (too dark) and leaves the facets between them too open. The smoothed
// depth (terrain.cl) cannot move it back without flattening the relief itself (docs/ACCURACY.md),
// but the total is about right: averaged along the surface over the AO radius, it is where the
// smooth terrain has it. The blur works at half resolution on the AO's change only:
// ssao_terrain_ao_down takes every other pixel, ssao_terrain_ao_blur blurs them (h, then v), and
// ssao_terrain_ao_up adds the blurred minus the unblurred, interpolated, to the full resolution AO.
// What the half resolution cannot hold (noise, the AO's own fine detail) stays.
// Only terrain pixels are blurred or averaged, and an object near the pixel (a rock resting on
// the terrain) shortens the radius to object_scale times its distance, so the contact
// occlusion it casts on the terrain stays where it is.
#include "half_resolution.h"
#include "pass_axis.h"
#include "screen.h"
#include "terrain_ao.h"

// The vertical pass's change where the pixel is not on the terrain.
#define NOT_TERRAIN 1e30f

// Half pixel (hx, hy) from full pixel (2 hx, 2 hy): its AO, and its geometry, the depth where it
// shows the terrain, minus the depth where it shows an object, and infinity elsewhere (the sky,
// invalid depths).
__kernel void ssao_terrain_ao_down(__global const float* depth, __global const float* terrain,
                                   __global const float* ao, __global float* half_geometry,
                                   __global float* half_ao, TerrainAoParams p) {
  const int width = p.full.width, half_width = p.half_width, half_height = p.half_height;
  const float sky_depth = p.full.sky_depth;
  const int gx = get_global_id(0);
  const int gy = get_global_id(1);
  const int hx = SSAO_COLUMN(gx, half_width), hy = min(gy, half_height - 1);
  const size_t i_full = (size_t)(2 * hy) * width + 2 * hx;
  const float d = depth[i_full], t = terrain[i_full];
  const int on_terrain = ssao_on_terrain(d, t, sky_depth, p.epsilon);
  const int surface = ssao_is_surface(d, sky_depth);
  const size_t i_half = (size_t)hy * half_width + hx;
  if (gx < half_width && gy < half_height) {
    half_geometry[i_half] = on_terrain ? d : (surface ? -d : INFINITY);
    half_ao[i_half] = ao[i_full];
  }
}

// Tap `offset` of the blur's pass: whether it shows a surface, and the terrain, and its squared
// distance from the centre (e along the pass, across_ndc * z across it, 0 under an orthographic
// camera, and z in depth).
#define TERRAIN_AO_TAP(offset)                                                    \
  const float g = SSAO_PASS_TAP(geometry, offset);                                \
  const float d = ssao_abs(g);                                                    \
  const int surface = SSAO_PASS_ON_IMAGE(offset) & ssao_is_surface(d, sky_depth); \
  const int tap_terrain = surface & (g > 0.0f);                                   \
  const float m = ortho ? 1.0f : d;                                               \
  const float e = (along_a * (pos + (offset)) + along_b) * m - e0, z = d - d0;    \
  const float r2 = e * e + across2 * z * z

// One 1-D pass at half resolution (build option HORIZONTAL). Each tap weighs by its share of the
// pass (terrain_ao.h) times the biweight of its 3-D distance from the centre over the radius:
// a tap on another surface (a hill before the terrain behind it) weighs nothing. The horizontal
// pass writes the blurred AO; the vertical one its change from the unblurred (ao_base), or
// NOT_TERRAIN where the pixel is not on the terrain.
__kernel void ssao_terrain_ao_blur(__global const float* geometry, __global const float* ao_in,
                                   __global const float* ao_base, __global float* out,
                                   TerrainAoParams p) {
  const int width = p.half_width, height = p.half_height, ortho = p.full.ortho;
  const float scale_x = p.full.scale_x, scale_y = p.full.scale_y, sky_depth = p.full.sky_depth;
  SSAO_PIXEL(width, height);
  const float g0 = geometry[idx], a0 = ao_in[idx];
  const int on_terrain = ssao_is_surface(g0, sky_depth);
  const float d0 = on_terrain ? g0 : 1.0f;
#ifdef HORIZONTAL
  const int horizontal = 1;
#else
  const int horizontal = 0;
#endif
  const int pos = horizontal ? x : y;
  const PassAxis axis = ssao_pass_axis(horizontal, x, y, width, height, scale_x, scale_y);
  const float along_a = axis.along_a, along_b = axis.along_b, across_ndc = axis.across;
  const float m0 = ortho ? 1.0f : d0;
  const float e0 = (along_a * pos + along_b) * m0;
  const float across2 = ortho ? 1.0f : 1.0f + across_ndc * across_ndc;
  const int offsets[SSAO_TERRAIN_AO_TAPS] = SSAO_TERRAIN_AO_OFFSETS;
  const float shares[SSAO_TERRAIN_AO_TAPS] = SSAO_TERRAIN_AO_SHARES;

  // Two loops over the same taps, the first for the nearest object (which shortens the radius),
  // the second for the weighted mean: reloading a tap is cheaper than keeping 40 values live.
  float object2 = 1e30f;  // the nearest object's squared distance
#pragma unroll
  for (int i = 0; i < 2 * SSAO_TERRAIN_AO_TAPS; ++i) {
    TERRAIN_AO_TAP((i & 1) ? offsets[i >> 1] : -offsets[i >> 1]);
    object2 = (surface & !tap_terrain) ? fmin(object2, r2) : object2;
  }
  const float radius = fmin(p.radius, p.object_scale * sqrt(object2));
  const float inv_r2 = 1.0f / fmax(radius * radius, 1e-30f);
  float sum = a0, weight_sum = 1.0f;
#pragma unroll
  for (int i = 0; i < 2 * SSAO_TERRAIN_AO_TAPS; ++i) {
    const int offset = (i & 1) ? offsets[i >> 1] : -offsets[i >> 1];
    TERRAIN_AO_TAP(offset);
    const float u = tap_terrain ? fmin(r2 * inv_r2, 1.0f) : 1.0f;
    const float w = shares[i >> 1] * (1.0f - u) * (1.0f - u);
    sum += w * SSAO_PASS_TAP(ao_in, offset);
    weight_sum += w;
  }
#ifdef HORIZONTAL
  const float result = on_terrain ? sum / weight_sum : a0;
#else
  const float result = on_terrain ? sum / weight_sum - ao_base[idx] : NOT_TERRAIN;
#endif
  if (gx < width && gy < height) out[idx] = result;
}

// ao_out = ao_in (full resolution) + the blur's change, interpolated from the 2 x 2 half pixels
// around it, on terrain pixels whose half pixels all show the terrain; elsewhere (objects, next
// to them and to the sky) the AO stays.
__kernel void ssao_terrain_ao_up(__global const float* depth, __global const float* terrain,
                                 __global const float* half_change, __global const float* ao_in,
                                 __global float* ao_out, TerrainAoParams p) {
  const int width = p.full.width, height = p.full.height;
  const int half_width = p.half_width, half_height = p.half_height;
  const float sky_depth = p.full.sky_depth;
  SSAO_PIXEL(width, height);
  const float d = depth[idx], t = terrain[idx], a = ao_in[idx];
  SSAO_HALF_NEIGHBOURS(x, y, half_width, half_height);
  const size_t i00 = (size_t)hy0 * half_width + hx0, i10 = (size_t)hy0 * half_width + hx1;
  const size_t i01 = (size_t)hy1 * half_width + hx0, i11 = (size_t)hy1 * half_width + hx1;
  const float c00 = half_change[i00], c10 = w10 == 0.0f ? 0.0f : half_change[i10];
  const float c01 = w01 == 0.0f ? 0.0f : half_change[i01];
  const float c11 = w11 == 0.0f ? 0.0f : half_change[i11];
  const int complete =
      c00 < NOT_TERRAIN && c10 < NOT_TERRAIN && c01 < NOT_TERRAIN && c11 < NOT_TERRAIN;
  const float change = w00 * c00 + w10 * c10 + w01 * c01 + w11 * c11;
  const int apply = complete && ssao_on_terrain(d, t, sky_depth, p.epsilon);
  const float out = apply ? fmin(fmax(a + change, 0.0f), 1.0f) : a;
  if (gx < width && gy < height) ao_out[idx] = out;
}
