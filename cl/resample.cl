// Half-scale SSAO (r_half_scale_ssao): the frame is downsampled to ceil(w/2) x ceil(h/2) before
// the ray casting and the AO upsampled back after the blur, both depth-aware.
#include "screen.h"

// Where the width is even (no ODD_WIDTH, a build option) and the device little-endian, full
// columns 2 hx and 2 hx + 1 are one 64-bit word, the first in its low half: one vector load or
// store, where two accesses at stride 2 gather and scatter.
#if !defined(ODD_WIDTH) && defined(__ENDIAN_LITTLE__)
#define COLUMN_PAIRS
#endif
// a, b: full columns 2 column and 2 column + 1 (the last one on an odd width) of the full row
// that starts at `row`, for the kernel's locals `column` (its half-resolution column) and `width`.
#ifdef COLUMN_PAIRS
#define SSAO_PAIR(buffer, row, a, b)                                           \
  const ulong a##b = ((__global const ulong*)(buffer))[((row) >> 1) + column]; \
  const float a = as_float((uint)a##b), b = as_float((uint)(a##b >> 32))
#else
#define SSAO_PAIR(buffer, row, a, b)            \
  const float a = (buffer)[(row) + 2 * column]; \
  const float b = (buffer)[(row) + min(2 * column + 1, (size_t)width - 1)]
#endif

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
  // ODD_WIDTH: the last half column sees the last full column only.
  const size_t column = SSAO_COLUMN_INDEX(half_width);
  const size_t row0 = (size_t)(2 * hy) * width;
  const size_t row1 = (size_t)min(2 * hy + 1, height - 1) * width;
  // Key to maximise: depth for "farthest", -depth for "nearest"; sky is -infinity, so a
  // surface wins. (Arithmetic sign rather than nested selects, which stop PoCL vectorising.)
  const float sign = ((hx + hy) & 1) ? 1.0f : -1.0f;
  SSAO_PAIR(depth, row0, d00, d10);
  SSAO_PAIR(depth, row1, d01, d11);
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

  const size_t out = (size_t)hy * half_width + column;
  const int store = gx < half_width && gy < half_height;
  if (store) half_depth[out] = SSAO_PICK(d00, d10, d01, d11);
#ifdef HAS_NORMALS
  const size_t plane = (size_t)width * height, half_plane = (size_t)half_width * half_height;
#pragma unroll
  for (int c = 0; c < 3; ++c) {
    __global const float* n = normals_in + c * plane;
    SSAO_PAIR(n, row0, n00, n10);
    SSAO_PAIR(n, row1, n01, n11);
    const float picked = SSAO_PICK(n00, n10, n01, n11);
    if (store) half_normals[c * half_plane + out] = picked;
  }
#endif
#undef SSAO_PICK
}

// Full-resolution AO from the half-resolution one. Of the 2x2 half-resolution samples around
// the pixel, those whose depth is within `tolerance` (relative) of the pixel's own are blended
// bilinearly; when none is, the sample nearest in depth is taken alone. So a pixel never takes
// AO from another surface: no white or dark rims along silhouettes. Sky pixels are exactly 1.
// (tu, tv): the pixel's bilinear position between the samples (h00, a00) and (h11, a11).
static inline __attribute__((always_inline)) float ssao_upsample_pixel(
    float d, float tu, float tv, float h00, float h10, float h01, float h11, float a00, float a10,
    float a01, float a11, float sky_depth, float tolerance) {
  const int surface = ssao_is_surface(d, sky_depth);
  const float dd = surface ? d : 1.0f;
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
  const float blended = (w00 * a00 + w10 * a10 + w01 * a01 + w11 * a11) / fmax(w, 1e-20f);
  // Nearest in depth, for pixels with no matching sample (first minimum wins on ties).
  float nearest = a00, best = r00;
  nearest = r10 < best ? a10 : nearest;
  best = fmin(best, r10);
  nearest = r01 < best ? a01 : nearest;
  best = fmin(best, r01);
  nearest = r11 < best ? a11 : nearest;
  best = fmin(best, r11);
  return !surface ? 1.0f : (w > 0.0f ? blended : (best < INFINITY ? nearest : 1.0f));
}

// One work-item per half-resolution pixel (hx, hy), writing the full pixels (2 hx + i, 2 hy + j):
// its 3 x 3 half-resolution samples are loads at constant offsets, its full pixels two column
// pairs (COLUMN_PAIRS; else single floats, on an odd width the last one masked), where a
// work-item per full pixel gathers at x / 2. Half-resolution sample centres sit at full
// resolution 2 h + 0.5, so pixel 2 hx lies between samples hx - 1 and hx at 3/4 of the way
// (tu = 0.75), pixel 2 hx + 1 between hx and hx + 1 at 1/4; samples off the half-resolution
// image are replaced by the edge's.
__kernel void ssao_upsample(__global const float* half_ao, __global const float* half_depth,
                            __global const float* depth, __global float* ao, ResampleParams p) {
  const int width = p.full.width, height = p.full.height;
  const int half_width = p.half_width, half_height = p.half_height;
  const float sky_depth = p.full.sky_depth, tolerance = p.tolerance;
  const int gx = get_global_id(0);
  const int gy = get_global_id(1);
  const int hx = SSAO_COLUMN(gx, half_width), hy = min(gy, half_height - 1);
  const size_t column = SSAO_COLUMN_INDEX(half_width);
  // The three half-resolution rows (uniform across the work-group row) and columns.
  const size_t up = (size_t)max(hy - 1, 0) * half_width + column;
  const size_t mid = (size_t)hy * half_width + column;
  const size_t down = (size_t)min(hy + 1, half_height - 1) * half_width + column;
  const int has_left = hx > 0, has_right = hx + 1 < half_width;
#define SSAO_HALF_ROW(buffer, row, prefix)                         \
  const float prefix##c = (buffer)[row];                           \
  const float prefix##l_ = has_left ? (buffer)[(row)-1] : 0.0f;    \
  const float prefix##r_ = has_right ? (buffer)[(row) + 1] : 0.0f; \
  const float prefix##l = has_left ? prefix##l_ : prefix##c;       \
  const float prefix##r = has_right ? prefix##r_ : prefix##c
  SSAO_HALF_ROW(half_depth, up, hu);
  SSAO_HALF_ROW(half_depth, mid, hm);
  SSAO_HALF_ROW(half_depth, down, hd);
  SSAO_HALF_ROW(half_ao, up, au);
  SSAO_HALF_ROW(half_ao, mid, am);
  SSAO_HALF_ROW(half_ao, down, ad);
#undef SSAO_HALF_ROW

  // The full pixels' rows; the second does not exist on the last half row of an odd height.
  const size_t row0 = (size_t)(2 * hy) * width;
  const size_t row1 = (size_t)min(2 * hy + 1, height - 1) * width;
  const int store = gx < half_width && gy < half_height;
  const int store_row1 = store && 2 * hy + 1 < height;
  SSAO_PAIR(depth, row0, d00, d10);
  SSAO_PAIR(depth, row1, d01, d11);
  const float o00 = ssao_upsample_pixel(d00, 0.75f, 0.75f, hul, huc, hml, hmc, aul, auc, aml, amc,
                                        sky_depth, tolerance);
  const float o10 = ssao_upsample_pixel(d10, 0.25f, 0.75f, huc, hur, hmc, hmr, auc, aur, amc, amr,
                                        sky_depth, tolerance);
  const float o01 = ssao_upsample_pixel(d01, 0.75f, 0.25f, hml, hmc, hdl, hdc, aml, amc, adl, adc,
                                        sky_depth, tolerance);
  const float o11 = ssao_upsample_pixel(d11, 0.25f, 0.25f, hmc, hmr, hdc, hdr, amc, amr, adc, adr,
                                        sky_depth, tolerance);
#ifndef COLUMN_PAIRS
  const size_t x0 = 2 * column, x1 = min(x0 + 1, (size_t)width - 1);
  const int store_x1 = 2 * hx + 1 < width;
  if (store) ao[row0 + x0] = o00;
  if (store && store_x1) ao[row0 + x1] = o10;
  if (store_row1) ao[row1 + x0] = o01;
  if (store_row1 && store_x1) ao[row1 + x1] = o11;
#else
  if (store) ((__global ulong*)ao)[(row0 >> 1) + column] = as_uint(o00) | (ulong)as_uint(o10) << 32;
  if (store_row1)
    ((__global ulong*)ao)[(row1 >> 1) + column] = as_uint(o01) | (ulong)as_uint(o11) << 32;
#endif
}
