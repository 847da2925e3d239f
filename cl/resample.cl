// Half-scale SSAO (r_half_scale_ssao): the frame is downsampled to ceil(w/2) x ceil(h/2) before
// the ray casting and the AO upsampled back after the blur, both depth-aware.
#include "screen.h"

// Each half-resolution pixel takes one of its (up to) 2x2 full-resolution pixels whole: its
// depth and its input normal, never an average (an average of two surfaces is neither). Which
// one alternates in a checkerboard: the nearest depth on even pixels, the farthest on odd ones,
// so both sides of a silhouette survive in the half-resolution buffer and the upsample finds a
// matching sample for every full-resolution pixel. Sky is taken only if all four are sky.
// The half-resolution grid covers 2 * ceil(w/2) full columns: for odd sizes the last half
// column sees the last full column only (the screen scale passed to the half-resolution passes
// is widened to match: see halfScreen() on the host).
__kernel void ssao_downsample(__global const float* depth, __global const float* normals_in,
                              __global float* half_depth, __global float* half_normals,
                              ResampleParams p) {
  const int width = p.full.width, height = p.full.height;
  const int half_width = p.half_width, half_height = p.half_height;
  const float sky_depth = p.full.sky_depth;
  const int gx = get_global_id(0);
  const int gy = get_global_id(1);
  const int hx = SSAO_COLUMN(gx, half_width), hy = min(gy, half_height - 1);
  // size_t columns from get_global_id (see screen.h): the pairs of columns load as vectors and
  // shuffles. ODD_WIDTH (build option): the last half column sees the last full column only.
  const size_t x0 = 2 * SSAO_COLUMN_INDEX(half_width);
#ifdef ODD_WIDTH
  const size_t x1 = min(x0 + 1, (size_t)width - 1);
#else
  const size_t x1 = x0 + 1;
#endif
  const size_t row0 = (size_t)(2 * hy) * width;
  const size_t row1 = (size_t)min(2 * hy + 1, height - 1) * width;
  const size_t i00 = row0 + x0, i10 = row0 + x1, i01 = row1 + x0, i11 = row1 + x1;
  // Key to maximise: depth for "farthest", -depth for "nearest"; sky is -infinity, so a
  // surface wins. (Arithmetic sign rather than nested selects, which stop PoCL vectorising.)
  const float sign = ((hx + hy) & 1) ? 1.0f : -1.0f;
  const float d00 = depth[i00], d10 = depth[i10], d01 = depth[i01], d11 = depth[i11];
  const float k00 = ssao_is_surface(d00, sky_depth) ? sign * d00 : -INFINITY;
  const float k10 = ssao_is_surface(d10, sky_depth) ? sign * d10 : -INFINITY;
  const float k01 = ssao_is_surface(d01, sky_depth) ? sign * d01 : -INFINITY;
  const float k11 = ssao_is_surface(d11, sky_depth) ? sign * d11 : -INFINITY;
  // Which of the four wins, in x-major block order (the first on ties); the winner's values are
  // selected, not loaded again through its index (a gather).
  const int take10 = k10 > k00;
  const float key1 = fmax(k00, k10);
  const int take01 = k01 > key1;
  const float key2 = fmax(key1, k01);
  const int take11 = k11 > key2;
#define SSAO_PICK(v00, v10, v01, v11) (take11 ? (v11) : (take01 ? (v01) : (take10 ? (v10) : (v00))))

  const size_t out = (size_t)hy * half_width + SSAO_COLUMN_INDEX(half_width);
  const int store = gx < half_width && gy < half_height;
  if (store) half_depth[out] = SSAO_PICK(d00, d10, d01, d11);
#ifdef HAS_NORMALS
  const size_t plane = (size_t)width * height, half_plane = (size_t)half_width * half_height;
#pragma unroll
  for (int c = 0; c < 3; ++c) {
    __global const float* n = normals_in + c * plane;
    const float picked = SSAO_PICK(n[i00], n[i10], n[i01], n[i11]);
    if (store) half_normals[c * half_plane + out] = picked;
  }
#endif
#undef SSAO_PICK
}

// Full-resolution AO from the half-resolution one. Of the 2x2 half-resolution samples around
// the pixel, those whose depth is within `tolerance` (relative) of the pixel's own are blended
// bilinearly; when none is, the sample nearest in depth is taken alone. So a pixel never takes
// AO from another surface: no white or dark rims along silhouettes. Sky pixels are exactly 1.
__kernel void ssao_upsample(__global const float* half_ao, __global const float* half_depth,
                            __global const float* depth, __global float* ao, ResampleParams p) {
  const int width = p.full.width, height = p.full.height;
  const int half_width = p.half_width, half_height = p.half_height;
  const float sky_depth = p.full.sky_depth, tolerance = p.tolerance;
  const int gx = get_global_id(0);
  const int gy = get_global_id(1);
  const int x = SSAO_COLUMN(gx, width), y = min(gy, height - 1);
  const float d = depth[y * width + x];
  const int surface = ssao_is_surface(d, sky_depth);
  const float dd = surface ? d : 1.0f;

  // Position in the half-resolution grid (sample centres at integer + 0.5).
  const float u = 0.5f * (x + 0.5f) - 0.5f, v = 0.5f * (y + 0.5f) - 0.5f;
  // floor() for u, v >= -0.5 without a builtin call (calls stop PoCL vectorising).
  const int iu = (int)(u + 1.0f) - 1, iv = (int)(v + 1.0f) - 1;
  const float tu = u - (float)iu, tv = v - (float)iv;
  const int ux0 = max(iu, 0), ux1 = min(iu + 1, half_width - 1);
  const int vy0 = max(iv, 0), vy1 = min(iv + 1, half_height - 1);
  const int j00 = vy0 * half_width + ux0, j10 = vy0 * half_width + ux1;
  const int j01 = vy1 * half_width + ux0, j11 = vy1 * half_width + ux1;
  const float h00 = half_depth[j00], h10 = half_depth[j10];
  const float h01 = half_depth[j01], h11 = half_depth[j11];
  // Relative depth difference; sky samples are infinitely far from any surface.
  const float r00 = ssao_is_surface(h00, sky_depth) ? (h00 - dd) * (h00 - dd) : INFINITY;
  const float r10 = ssao_is_surface(h10, sky_depth) ? (h10 - dd) * (h10 - dd) : INFINITY;
  const float r01 = ssao_is_surface(h01, sky_depth) ? (h01 - dd) * (h01 - dd) : INFINITY;
  const float r11 = ssao_is_surface(h11, sky_depth) ? (h11 - dd) * (h11 - dd) : INFINITY;
  const float tol2 = tolerance * tolerance * dd * dd;
  const float w00 = (1.0f - tu) * (1.0f - tv) * (r00 <= tol2);
  const float w10 = tu * (1.0f - tv) * (r10 <= tol2);
  const float w01 = (1.0f - tu) * tv * (r01 <= tol2);
  const float w11 = tu * tv * (r11 <= tol2);
  const float w = w00 + w10 + w01 + w11;
  const float a00 = half_ao[j00], a10 = half_ao[j10], a01 = half_ao[j01], a11 = half_ao[j11];
  const float blended = (w00 * a00 + w10 * a10 + w01 * a01 + w11 * a11) / fmax(w, 1e-20f);
  // Nearest in depth, for pixels with no matching sample (first minimum wins on ties).
  float nearest = a00, best = r00;
  nearest = r10 < best ? a10 : nearest;
  best = fmin(best, r10);
  nearest = r01 < best ? a01 : nearest;
  best = fmin(best, r01);
  nearest = r11 < best ? a11 : nearest;
  best = fmin(best, r11);
  const float out = !surface ? 1.0f : (w > 0.0f ? blended : (best < INFINITY ? nearest : 1.0f));
  if (gx < width && gy < height) ao[y * width + x] = out;
}
