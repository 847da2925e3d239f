// Conventions shared by the kernels (and mirrored by host/src/reference/common.hpp).
//
// View space follows Blender: the camera looks down -Z, +X is right, +Y is up; depth is planar
// (distance along the camera axis), so z = -depth. Pixel (x, y) has its centre at
// (x + 0.5, y + 0.5); row 0 is the top of the image. With scale = (tan(fov_x/2), tan(fov_y/2))
// for perspective cameras, or the half extents in world units for orthographic ones:
//   view.x = (2 (x + 0.5) / width - 1) * scale.x * (ortho ? 1 : depth)
//   view.y = (1 - 2 (y + 0.5) / height) * scale.y * (ortho ? 1 : depth)
//
// The kernels are written in scalar arithmetic with one masked store at the end: LLVM (and so
// PoCL) does not vectorise the work-item loop over instructions of vector type, over calls to
// most builtins (PoCL 3.1's fabs() among them; fmax, min, sqrt are fine), or over early returns;
// GPUs do not mind either way.
#ifndef SSAO_CL_SCREEN_H
#define SSAO_CL_SCREEN_H

#include "params.h"
#include "sky.h"

// The column of the work-item. When the host launches exactly `width` work-items per row
// (EXACT_WIDTH: the width is a multiple of the work-group width), no clamp is needed, and loads
// at y * width + x stay affine in the work-item id: PoCL loads whole vectors instead of gathering.
// The index is a size_t built from get_global_id itself: an int column, sign-extended back to
// 64 bits, is no longer affine to LLVM, and every load through it becomes a gather.
#ifdef EXACT_WIDTH
#define SSAO_COLUMN(gx, width) (gx)
#define SSAO_COLUMN_INDEX(width) get_global_id(0)
#else
#define SSAO_COLUMN(gx, width) min((gx), (width)-1)
#define SSAO_COLUMN_INDEX(width) (size_t) min((int)get_global_id(0), (width)-1)
#endif

// |v| by clearing the sign bit: one instruction on a vector (PoCL 3.1's fabs() stops the
// work-item loop vectoriser, fmax(v, -v) takes two). NaN stays NaN.
static inline float ssao_abs(float v) {
  return as_float(as_uint(v) & 0x7fffffffu);
}

// One vminps / vmaxps each: (a < b ? a : b) is b when either is NaN (fmin is not one instruction).
#define SSAO_MIN(a, b) ((a) < (b) ? (a) : (b))
#define SSAO_MAX(a, b) ((a) > (b) ? (a) : (b))

// The screen's fields as locals, the names SSAO_VIEW_X/Y read.
#define SSAO_SCREEN(s)                                                 \
  const int width = (s).width, height = (s).height, ortho = (s).ortho; \
  const float scale_x = (s).scale_x, scale_y = (s).scale_y, sky_depth = (s).sky_depth

// View-space x (y) of the centre of pixel column x (row y) at depth d (the convention above).
#define SSAO_VIEW_X(x, d) ((2.0f * ((x) + 0.5f) / width - 1.0f) * scale_x * (ortho ? 1.0f : (d)))
#define SSAO_VIEW_Y(y, d) ((1.0f - 2.0f * ((y) + 0.5f) / height) * scale_y * (ortho ? 1.0f : (d)))

// The work-item's pixel: its ids gx, gy; x, y clamped into the screen, so that every load stays
// in bounds and only the final store is masked (gx < width && gy < height); idx = y * width + x.
#define SSAO_PIXEL(width, height)                                \
  const int gx = get_global_id(0);                               \
  const int gy = get_global_id(1);                               \
  const int x = SSAO_COLUMN(gx, width), y = min(gy, height - 1); \
  const size_t idx = (size_t)y * (size_t)(width) + SSAO_COLUMN_INDEX(width)

// The work-item's pixel in ray_depth's layout (params.h, SSAO_RAY_DEPTH_INDEX), affine in the
// work-item id as idx is.
#define SSAO_RAY_DEPTH_PIXEL(width) \
  ((size_t)(y + 1) * SSAO_RAY_DEPTH_STRIDE(width) + SSAO_COLUMN_INDEX(width) + 1)

// The taps of a 1-D pass at constant offsets, its direction a build option (HORIZONTAL: along
// the row, else along the column), so that every tap's address is the centre's plus a constant
// and PoCL loads whole vectors of taps instead of gathering them. SSAO_PASS_TAP(buffer, i): tap
// i of the buffer. Along a row, a tap off the image is loaded under a mask (it may lie outside
// the buffer) and reads 0, a depth that is not a surface: its weight is 0 without a test of its
// own. Along a column, it reads the nearest row on the image (the same for the whole work-group
// row, so the load stays a vector load), and SSAO_PASS_ON_IMAGE(i) (uniform across the row)
// zeroes it.
// The row's test is one unsigned comparison (a column left of the image wraps past the width):
// written as two signed ones, it compiled to 64-bit compares, a quarter of a blur pass's time.
#ifdef HORIZONTAL
#define SSAO_PASS_TAP(buffer, i) ((uint)(x + (i)) < (uint)width ? (buffer)[idx + (i)] : 0.0f)
#define SSAO_PASS_ON_IMAGE(i) 1
#else
#define SSAO_PASS_TAP(buffer, i) (buffer)[idx + (long)(clamp(y + (i), 0, height - 1) - y) * width]
#define SSAO_PASS_ON_IMAGE(i) (y + (i) >= 0 && y + (i) < height)
#endif

#endif
