// The SSAO ray casting, in two compiled variants of this one file:
//  - ssao_raycast (the base pass): AO = unblocked fraction of RAY_COUNT rays within Radius,
//    through Brightness/Contrast, which with neutral settings estimates the cosine-weighted
//    visibility within Radius;
//  - ssao_detail (built with -D DETAIL_PATH; the detail path of SSM_HQ): a second ray casting
//    with the Detail* settings, mixed into the base AO in place:
//      ao *= 1 - DetailStrength * fade * (1 - detail_visibility),
//      fade = max(0, 1 - DetailFadeOut * depth)
//    so detail shadowing darkens small creases the base radius smooths over, and is gone beyond
//    depth 1 / DetailFadeOut, where its small radius covers less than a pixel and would only
//    add noise.
// Built with -D NEAR_STEP_COUNT=n (the base pass at full resolution), a ray also takes n near
// steps within near_reach radii, with the occluder thickness scaled alike: even steps over the
// radius jump over gaps much narrower than it (fins, slats, the foot of a thin leg), and a near
// step as thick as a far one would take the surface beside a crease for an occluder.
// The tiles it reads are the ray tiles (open_blocks.cl): a tile of sky, or one within blocks
// where no ray can be blocked, is not sampled, and its pixels get what unblocked rays give; after
// a first look (frame/plan.cpp), also a tile where that look found no ray blocked near it.
// Sky stays exactly 1 in both. Built with -D TILED_RANDOMIZATION (r_optimized_ssao), the
// rotation and jitter come from a 4x4 tile (rotation.h) and the host halves RAY_COUNT: each
// pixel casts half the rays, the 16 rotations of a tile together cover the circle, and the blur
// gathers them; cheaper, at the price of a periodic, less uniform noise.
//
// Per pixel, RAY_COUNT directions from a cosine-distributed table (tangent space, z along the
// normal) are rotated by a per-pixel random angle, and each is marched in STEP_COUNT steps
// against the depth buffer (ray_depth.cl's copy, +infinity on sky and around the image). A step is
// evidence of an occluder when
//  - it lands behind the visible surface (by more than the depth epsilon) ...
//  - ... but by less than the occluder thickness (a depth buffer has no back faces: beyond
//    that, the step is more likely behind a thin object than inside a solid one), and
//  - the visible surface point there lies above the pixel's tangent plane. Nothing below that
//    plane can block a ray of the hemisphere, and this is what keeps flat and convex surfaces
//    free of self-occlusion at grazing angles, where snapping a step to its pixel centre alone
//    moves the buffer depth by more than any fixed bias.
// Off-screen steps carry no evidence either way and count as open.
//
// Written for PoCL's work-item loop vectoriser as much as for GPUs: scalar float arithmetic
// only, no calls to transcendental functions (the rotation comes from polynomials), fully
// unrolled loops (RAY_COUNT and STEP_COUNT are build options), one body in the kernel itself
// (moved into a helper function, the same code stops vectorising), and no branch but the
// work-group's (tiles.h) and the final masked store. Brightness/Contrast come from a table
// indexed by the number of blocked rays (tone_table[b] = clamp(Brightness * (1 - b /
// RAY_COUNT)^Contrast, 0, 1), built on the host): exact, and no pow().
#include "hash.h"
#include "rotation.h"
#include "screen.h"
#include "tiles.h"

#ifndef RAY_COUNT
#define RAY_COUNT 8
#endif
#ifndef STEP_COUNT
#define STEP_COUNT 4
#endif
#ifndef NEAR_STEP_COUNT
#define NEAR_STEP_COUNT 0
#endif

// The direction set (u, v, w per ray, tangent space), from the host as exact literals: constants
// the compiler folds into the unrolled loop. (Loaded from a buffer, each would be a gather per
// ray: a load cannot leave PoCL's work-item loop when a store in it may alias the buffer.)
#ifndef RAY_DIRECTIONS
#error "RAY_DIRECTIONS: the host passes the direction set"
#endif
__constant float ray_directions[3 * RAY_COUNT] = {RAY_DIRECTIONS};

#ifdef DETAIL_PATH
__kernel void ssao_detail(__global const float* ray_depth, __global const float* normals,
                          __global const int* tiles, __global const float* widths,
                          __global float* ao_out, DetailParams dp) {
  const RaycastParams p = dp.rays;
#else
__kernel void ssao_raycast(__global const float* ray_depth, __global const float* normals,
                           __global const int* tiles, __global const float* widths,
                           __global float* ao_out, RaycastParams p, __constant float* tone_table) {
#endif
  SSAO_SCREEN(p.screen);
  SSAO_PIXEL(width, height);
  const float d_raw = ray_depth[SSAO_RAY_DEPTH_PIXEL(width)];
  const int surface = ssao_is_surface(d_raw, sky_depth);
  // What a pixel gets unsampled: sky keeps its AO (exactly 1 in the base pass), a surface in a
  // tile no ray can be blocked in gets what open rays give.
#ifdef DETAIL_PATH
  float factor = 1.0f;
#else
  float ao = surface ? tone_table[0] : 1.0f;
#endif
  // A work-group within a tile of sky, or of surface no ray can be blocked in (the ray tiles of
  // open_blocks.cl), has nothing to sample (tiles.h).
  if (ssao_group_has_surface(tiles, width)) {
    // ray_depth has a column more on either side and a row more above and below (params.h).
    // The steps index it in 32 bits: AVX-512 gathers half as many values with 64-bit indices.
    const uint stride = SSAO_RAY_DEPTH_STRIDE(width);
    const float d = surface ? d_raw : 1.0f;

    const float px = SSAO_VIEW_X(x, d), py = SSAO_VIEW_Y(y, d), pz = -d;
    const int plane = width * height;  // normals are planar: x, then y, then z
    const float nx = normals[idx], ny = normals[plane + idx], nz = normals[2 * plane + idx];

    // Orthonormal basis (t, b, n) without branches on n (Duff et al., 2017).
    const float sign = nz >= 0.0f ? 1.0f : -1.0f;
    const float ba = -1.0f / (sign + nz);
    const float bc = nx * ny * ba;
    const float tx = 1.0f + sign * nx * nx * ba, ty = sign * bc, tz = -sign * nx;
    const float bx = bc, by = sign + ny * ny * ba, bz = -ny;

    const float r = ssao_hemisphere_radius(p.hemisphere, d);
    const float thickness = p.thickness_scale * r;
    const float ox = px + nx * p.normal_bias * r;
    const float oy = py + ny * p.normal_bias * r;
    const float oz = pz + nz * p.normal_bias * r;

    // Per-pixel rotation of the direction set and jitter of the step positions.
    const uint h = ssao_noise_rotation((uint)x, (uint)y, p.seed, SSAO_TILED);
    const float jitter = ssao_noise_jitter((uint)x, (uint)y, p.seed, SSAO_TILED, h);
    const float ca = ssao_rotation_cos(h), sa = ssao_rotation_sin(h);

    // Projection to ray_depth's columns and rows (one more left and above than the image's):
    // column = 1 + half_size + ndc * half_size, ndc = v.xy / (scale * w), with w = -v.z the
    // distance along the view axis (1 for orthographic cameras).
    const float half_w = 0.5f * width, half_h = 0.5f * height;
    const float centre_x = half_w + 1.0f, centre_y = half_h + 1.0f;
    const float kx = half_w / scale_x, ky = -half_h / scale_y;  // rows grow downwards
    const float okx = ox * kx, oky = oy * ky;
    // The visible point at ray_depth's column ix and row iy, of depth db, is (X(ix) db, Y(iy) db,
    // -db), with X, Y affine (view.x of that column at depth 1 is ix * cx1 + cx0); for an
    // orthographic camera it is (X(ix), Y(iy), -db). Its height above the tangent plane at p,
    // dot(visible - p, n), is then db (ix ax + iy ay + a0 - nz) - dot(p, n), orthographic
    // ix ax + iy ay + a0 - db nz - dot(p, n): a few multiply-adds per step, and no division.
    // The projection is a build option (ORTHOGRAPHIC, from ScreenParams.ortho), so that each
    // variant has its own form without selects: every operation of a step shows in the time.
    const float cx1 = 2.0f * scale_x / width, cx0 = (1.0f / width - 1.0f) * scale_x - cx1;
    const float cy1 = -2.0f * scale_y / height, cy0 = (1.0f - 1.0f / height) * scale_y - cy1;
    const float ax = cx1 * nx, ay = cy1 * ny, a0 = cx0 * nx + cy0 * ny, a0_nz = a0 - nz;
    const float above_min = px * nx + py * ny + pz * nz + p.depth_epsilon * d;
    const float near_gap = 1.0f - p.depth_epsilon;  // the step's w must exceed db / near_gap
    const float near_thickness = p.near_reach * thickness;  // of the near steps

    int blocked = 0;
#pragma unroll
    for (int i = 0; i < RAY_COUNT; ++i) {
      const float u = ray_directions[3 * i], v = ray_directions[3 * i + 1];
      const float w = ray_directions[3 * i + 2];
      const float ru = ca * u - sa * v, rv = sa * u + ca * v;
      const float dx = (tx * ru + bx * rv + nx * w) * r;
      const float dy = (ty * ru + by * rv + ny * w) * r;
      const float dz = (tz * ru + bz * rv + nz * w) * r * p.hemisphere.depth_range;
      const float dkx = dx * kx, dky = dy * ky;
      float hit = -1.0f;  // > 0: some step blocks the ray
#ifdef THIN_OCCLUDERS
      // Of the blocking steps, the one least far behind the visible surface, and its pixel.
      float nearest_gap = INFINITY;
      uint gap_ix = x + 1, gap_iy = y + 1;  // in ray_depth's columns and rows
#endif
#pragma unroll
      for (int k = 0; k < STEP_COUNT + NEAR_STEP_COUNT; ++k) {
        // The loop is unrolled: each select on `near_step` is resolved at compile time.
        const int near_step = k >= STEP_COUNT;
        const float s = near_step
                            ? ((float)(k - STEP_COUNT) + jitter) * (p.near_reach / NEAR_STEP_COUNT)
                            : ((float)k + jitter) * (1.0f / STEP_COUNT);
        const float qw = -(oz + dz * s);  // the step's distance along the view axis
#ifdef ORTHOGRAPHIC
        const float inv_w = 1.0f;
#else
        const float inv_w = 1.0f / qw;
#endif
        const float fx = centre_x + (okx + dkx * s) * inv_w;
        const float fy = centre_y + (oky + dky * s) * inv_w;
        // The step's column and row of ray_depth. Off the image, they lie on its border, where
        // ray_depth holds +infinity: off-screen steps carry no evidence either way. Within a
        // pixel of the image, truncation lands on the border; further left (above), the int is
        // negative, and out of range or NaN it is INT_MIN: as unsigned numbers, beyond the
        // border on the right (below), where min() brings them back.
        const int jx = (int)fx, jy = (int)fy;
        const uint ix = min((uint)jx, (uint)width + 1u), iy = min((uint)jy, (uint)height + 1u);
        const float db = ray_depth[iy * stride + ix];  // 32-bit indices (see above)
        // Off the image (jx, jy) is not the pixel read, but nothing blocks there.
#ifdef ORTHOGRAPHIC
        const float above = (float)jx * ax + ((float)jy * ay + a0) - db * nz;
#else
        const float above = db * ((float)jx * ax + ((float)jy * ay + a0_nz));
#endif
        // The step blocks the ray if it lies behind the visible surface there by more than the
        // depth epsilon (qw - db > eps qw) but by less than the occluder thickness, and that
        // visible point lies above the tangent plane. Each test is a number, positive iff it
        // holds, and the step blocks iff the least is positive: min and max instead of a chain
        // of masks (which, 48 steps unrolled, spill). At a depth of +infinity (sky, the border)
        // the first number is -infinity, and it is negative for a step behind the camera
        // (qw <= 0). SSAO_MIN passes on a NaN of its second operand (the last test reads the
        // normal), and SSAO_MAX keeps hit: a NaN never blocks.
        const float blocks = SSAO_MIN(
            SSAO_MIN(qw * near_gap - db, (near_step ? near_thickness : thickness) - (qw - db)),
            above - above_min);
        hit = SSAO_MAX(blocks, hit);
#ifdef THIN_OCCLUDERS
        const float gap = qw - db;
        const int nearer = (blocks > 0.0f) & (gap < nearest_gap);
        nearest_gap = nearer ? gap : nearest_gap;
        gap_ix = nearer ? ix : gap_ix;
        gap_iy = nearer ? iy : gap_iy;
#endif
      }
#ifdef THIN_OCCLUDERS
      // Behind a thin object by more than its width times the scale, the ray passes behind it.
      const float object_width = widths[(gap_iy - 1) * width + gap_ix - 1];
      hit = nearest_gap < p.thin_width_scale * object_width ? hit : -1.0f;
#endif
      blocked += hit > 0.0f;
    }
#ifndef SSAO_GROUP_IN_TILE
    // A work-group across tiles sampled them all: a pixel of one that is off gets the open AO.
    // (Under the build option the source is left as it is: PoCL's code for this kernel moves with
    // any change, 12-20 % slower with this test compiled in and never taken.)
    blocked = ssao_pixel_tile_on(tiles, width, x, y) ? blocked : 0;
#endif
#ifdef DETAIL_PATH
    const float occlusion = (float)blocked * (1.0f / RAY_COUNT);
    const float fade = fmax(0.0f, 1.0f - dp.fade_out * d);
    factor = surface ? 1.0f - dp.strength * fade * occlusion : 1.0f;
#else
    ao = surface ? tone_table[blocked] : 1.0f;
#endif
  }
#ifdef DETAIL_PATH
  // Read under the store's mask: the work-items past the image's edge read the clamped pixel,
  // which its own work-item writes.
  if (gx < width && gy < height) ao_out[idx] *= factor;
#else
  if (gx < width && gy < height) ao_out[idx] = ao;
#endif
}
