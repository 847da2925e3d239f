// Double-depth SSAO (r_double_depth_ssao): the terrain, rendered into its own depth buffer, is
// blurred (ssao_terrain_blur, which rounds off the facets of a coarse mesh) at half resolution,
// and the rest of the geometry is laid over it where it is in front of the terrain
// (ssao_combine_terrain, which brings the smoothed terrain back to full resolution). The
// combined buffer feeds the SSAO passes. On terrain pixels the blur moved, the renderer's
// normals belong to the facets, so they are marked unusable (NaN) and the normals pass
// reconstructs them from the smoothed depth.
#include "half_resolution.h"
#include "pass_axis.h"
#include "screen.h"

#ifndef TAPS
#define TAPS 8
#endif

// Relative depth change beyond which the combine counts a terrain pixel as moved by the blur.
#define MOVED 3e-4f

// The value the blur averages and the upsample interpolates: inverse depth under a perspective
// camera, depth under an orthographic one. Either is affine in screen coordinates on any plane.
inline float terrain_value(float d, int ortho) {
  return ortho ? d : 1.0f / d;
}

// The smoothed terrain comes at half resolution: half pixel (hx, hy) is full pixel (2 hx, 2 hy).
// A full pixel interpolates its (up to) 2 x 2 half-resolution neighbours bilinearly in
// terrain_value. Where one of them is on the sky (a silhouette), the pixel keeps its own
// terrain depth: the others alone would extrapolate a row or column nearer to the camera, a
// ledge standing out of the terrain that darkens the pixels behind it along every silhouette.
// (Leaving out neighbours far in depth as well measured worse: near the horizon neighbouring
// rows of the same terrain lie far apart in depth.)
__kernel void ssao_combine_terrain(__global const float* depth, __global const float* terrain,
                                   __global const float* terrain_smooth, __global float* combined,
                                   __global float* normals, CombineTerrainParams p) {
  const int width = p.screen.width, height = p.screen.height;
  const int half_width = p.half_width, half_height = p.half_height, ortho = p.screen.ortho;
  const float sky_depth = p.screen.sky_depth;
  SSAO_PIXEL(width, height);
  const float d = depth[idx], t = terrain[idx];
  // The pixel shows the terrain when the scene's depth is the terrain's (within epsilon); an
  // object in front of the terrain, or a pixel without terrain, keeps the scene's depth.
  const int on_terrain = ssao_on_terrain(d, t, sky_depth, p.epsilon);
  SSAO_HALF_NEIGHBOURS(x, y, half_width, half_height);
  const float s00 = terrain_smooth[hy0 * half_width + hx0];
  const float s10 = terrain_smooth[hy0 * half_width + hx1];
  const float s01 = terrain_smooth[hy1 * half_width + hx0];
  const float s11 = terrain_smooth[hy1 * half_width + hx1];
  const int complete = (w00 == 0.0f || ssao_is_surface(s00, sky_depth)) &&
                       (w10 == 0.0f || ssao_is_surface(s10, sky_depth)) &&
                       (w01 == 0.0f || ssao_is_surface(s01, sky_depth)) &&
                       (w11 == 0.0f || ssao_is_surface(s11, sky_depth));
  const float v = w00 * terrain_value(complete ? s00 : 1.0f, ortho) +
                  w10 * terrain_value(complete ? s10 : 1.0f, ortho) +
                  w01 * terrain_value(complete ? s01 : 1.0f, ortho) +
                  w11 * terrain_value(complete ? s11 : 1.0f, ortho);
  const float smooth = complete && v > 0.0f ? terrain_value(v, ortho) : t;
  const float out = on_terrain ? smooth : d;
  // Only where the blur moved the terrain are the facets' normals wrong; elsewhere (a facet's
  // plane, a pixel wider than the blur) the renderer's stay, better than any reconstruction.
  const int moved = (smooth - t) * (smooth - t) > MOVED * MOVED * t * t;
  const int plane = width * height;
  if (gx < width && gy < height) {
    combined[idx] = out;
    if (p.has_normals && on_terrain && moved) {
      normals[idx] = NAN;
      normals[plane + idx] = NAN;
      normals[2 * plane + idx] = NAN;
    }
  }
}

// The terrain at half resolution for the blur: half pixel (hx, hy) is full pixel (2 hx, 2 hy),
// taken whole (a surface sample, never an average across a silhouette).
__kernel void ssao_terrain_downsample(__global const float* terrain, __global float* half_terrain,
                                      ResampleParams p) {
  const int width = p.full.width, half_width = p.half_width, half_height = p.half_height;
  const int gx = get_global_id(0);
  const int gy = get_global_id(1);
  const int hx = SSAO_COLUMN(gx, half_width), hy = min(gy, half_height - 1);
  const float d = terrain[2 * hy * width + 2 * hx];
  if (gx < half_width && gy < half_height) half_terrain[hy * half_width + hx] = d;
}

// One 1-D pass of the terrain blur (at half resolution). The facets of a coarse terrain are as
// wide on screen as the mesh is coarse, so the blur works in world units measured along the
// surface: the pixel's footprint g (world units per pixel along the surface, below) spaces the
// taps so that they reach `span` each side whatever the viewing angle, rounded to whole pixels;
// where a pixel is wider than span / TAPS they all round to the centre and nothing is smoothed.
// Taps go in symmetric pairs (+k, -k): on a plane the mean of a pair is exactly the centre's
// value, so slopes stay flat however wide the blur and only the kinks between facets are
// rounded off. (A least-squares fit of a + b k^2 instead of the mean, meant to keep curvature,
// overshoots next to the kinks and darkens open terrain more than the mean: not used.)
// A pair with a tap off the image, on the sky, or farther from the centre (in 3-D) than
// `continuity` times its span along the surface (another surface: a hill before the terrain
// behind it) is left out: the blur never mixes surfaces and never tilts one.
__kernel void ssao_terrain_blur(__global const float* terrain, __global float* out,
                                TerrainBlurParams p) {
  const int width = p.screen.width, height = p.screen.height;
  const float scale_x = p.screen.scale_x, scale_y = p.screen.scale_y;
  const float sky_depth = p.screen.sky_depth;
  const int ortho = p.screen.ortho, horizontal = p.horizontal;
  SSAO_PIXEL(width, height);
  const float d_raw = terrain[idx];
  const int surface = ssao_is_surface(d_raw, sky_depth);
  const float d0 = surface ? d_raw : 1.0f;
  const float w0 = terrain_value(d0, ortho);
  const int extent = horizontal ? width : height;
  const int pos = horizontal ? x : y;
  const int stride = horizontal ? 1 : width;
  // View-space position as (along the pass, across it, depth), as in pass_axis.h.
  const PassAxis axis = ssao_pass_axis(horizontal, x, y, width, height, scale_x, scale_y);
  const float along_a = axis.along_a, along_b = axis.along_b, across_ndc = axis.across;
  const float m0 = ortho ? 1.0f : d0;
  const float a0 = (along_a * pos + along_b) * m0, c0 = across_ndc * m0;

  // The footprint g: world units per pixel along the surface, from the chord to the pixel the
  // span reaches (at g_min, the footprint of a surface facing the camera) on either side, the
  // shorter (across a silhouette the other chord spans two surfaces). Over that baseline it
  // varies smoothly from pixel to pixel even across the kinks between facets.
  const float g_min = (horizontal ? 2.0f * scale_x / width : 2.0f * scale_y / height) * m0;
  const int reach = (int)fmin(p.span / g_min + 1.0f, (float)(64 * TAPS));
  const int lo = max(pos - reach, 0), hi = min(pos + reach, extent - 1);
  const float d_lo = terrain[idx + (lo - pos) * stride], d_hi = terrain[idx + (hi - pos) * stride];
  const int ok_lo = lo < pos && ssao_is_surface(d_lo, sky_depth);
  const int ok_hi = hi > pos && ssao_is_surface(d_hi, sky_depth);
  const float m_lo = ortho ? 1.0f : d_lo, m_hi = ortho ? 1.0f : d_hi;
  const float la = (along_a * lo + along_b) * m_lo - a0, lc = across_ndc * m_lo - c0;
  const float ha = (along_a * hi + along_b) * m_hi - a0, hc = across_ndc * m_hi - c0;
  const float lz = d_lo - d0, hz = d_hi - d0;
  const float n_lo = (float)max(pos - lo, 1), n_hi = (float)max(hi - pos, 1);
  const float g2_lo = ok_lo ? (la * la + lc * lc + lz * lz) / (n_lo * n_lo) : 1e30f;
  const float g2_hi = ok_hi ? (ha * ha + hc * hc + hz * hz) / (n_hi * n_hi) : 1e30f;
  const float g2 = fmin(g2_lo, g2_hi);
  const float g = g2 < 1e30f ? fmax(sqrt(g2), g_min) : g_min;
  const float spacing = fmin(p.span / (g * TAPS), 64.0f);
  const float reach2 = p.continuity * p.continuity * g * g * spacing * spacing;

  // Biweight of the pixel offset actually sampled, over the reach in pixels (+ 1, so that every
  // tap weighs): as the spacing drifts from pixel to pixel, a rounded offset that jumps moves
  // with its own weight, and the blur changes smoothly instead of in steps.
  const float inv_reach = 1.0f / (spacing * TAPS + 1.0f);
  float sum = w0, weight_sum = 1.0f;
#pragma unroll
  for (int k = 1; k <= TAPS; ++k) {
    // The pair at -k and +k tap spacings, rounded to pixels: pos is a whole pixel, so the two
    // stay symmetric about it (one load each, no interpolation).
    const int offset = (int)((float)k * spacing + 0.5f);
    const int valid = pos - offset >= 0 && pos + offset <= extent - 1;
    const int step = valid ? offset * stride : 0;
    const float da = terrain[idx - step], db = terrain[idx + step];
    const int ok = valid && ssao_is_surface(da, sky_depth) && ssao_is_surface(db, sky_depth);
    // Both taps' distances from the centre, against k tap spacings of the footprint.
    const float ma = ortho ? 1.0f : da, mb = ortho ? 1.0f : db;
    const float ea = (along_a * (pos - offset) + along_b) * ma - a0;
    const float eb = (along_a * (pos + offset) + along_b) * mb - a0;
    const float fa = across_ndc * ma - c0, fb = across_ndc * mb - c0;
    const float za = da - d0, zb = db - d0;
    const float limit = reach2 * (float)(k * k);
    const int near = ea * ea + fa * fa + za * za <= limit && eb * eb + fb * fb + zb * zb <= limit;
    const float u = (float)offset * inv_reach;
    const float w = ok && near ? 2.0f * (1.0f - u * u) * (1.0f - u * u) : 0.0f;
    const float pair =
        0.5f * (terrain_value(ok ? da : 1.0f, ortho) + terrain_value(ok ? db : 1.0f, ortho));
    sum += w * pair;
    weight_sum += w;
  }
  const float v = sum / weight_sum;
  const float result = surface && v > 0.0f ? terrain_value(v, ortho) : d_raw;
  if (gx < width && gy < height) out[idx] = result;
}
