// Horizon-based ambient occlusion (r_ssao_method = SSM_GTAO, beyond the specification), after
// Jimenez et al. 2016, "Practical Real-Time Strategies for Accurate Indirect Occlusion", as
// Intel's XeGTAO implements it. Per pixel, SLICE_COUNT planes through the view vector, rotated
// by a per-pixel angle, are each searched STEP_COUNT steps both ways along the screen for the
// highest horizon within Radius; the visible arc between the two horizons, weighted by the
// cosine to the normal projected into the slice, is integrated analytically (horizon.h). With
// neutral settings the result estimates the cosine-weighted visibility within Radius, like the
// ray casting, but from a continuous horizon rather than a count of rays. It is the visible
// integral of the pixel's slices over their unoccluded integral, |n_p| (cos n + n sin n) each,
// rather than their plain mean: the mean is right only on average over slice angles, and at a
// grazing angle a single slice ranges from cos(angle) to about pi/2, which a few slices per
// pixel turn into heavy noise on open surfaces. The ratio is 1 there, to the polynomial acos's
// error (short of it by up to about 1e-4: the blur tiles allow for that, frame/plan.cpp).
//
// A depth buffer has no back faces, so a horizon method assumes everything below the horizon
// is solid. Two heuristics keep thin occluders from casting halos:
//  - falloff: a sample's elevation counts fully up to (1 - falloff) of the radius and fades
//    to nothing at the radius (distance measured with camera Z scaled by 1 / DepthRange);
//  - thin_occluder: once the horizon is up, each later, lower sample pulls it back down by
//    this fraction (Jimenez et al.'s thickness heuristic): behind a pole the horizon sinks
//    again, while a wall or a slope keeps raising it.
// Steps are spaced evenly out to the radius (quadratic spacing, denser near the pixel, had a
// higher error against ground truth: the highest point within the radius is often far out),
// jittered per pixel, at least one pixel out. Off-screen
// and sky samples carry no evidence. Brightness/Contrast come from a 256-entry table,
// interpolated linearly (exact for Contrast = 1).
//
// Written like raycast.cl for PoCL's work-item loop vectoriser: scalar arithmetic, unrolled
// loops, a polynomial acos, one masked store.
#include "hash.h"
#include "horizon.h"
#include "rotation.h"
#include "screen.h"
#include "tiles.h"

#ifndef SLICE_COUNT
#define SLICE_COUNT 2
#endif
#ifndef STEP_COUNT
#define STEP_COUNT 2
#endif

// The slice rotations (cos, sin of pi * s / SLICE_COUNT), from the host as exact literals:
// constants folded into the unrolled loop, like raycast.cl's directions.
#ifndef SLICE_ROTATIONS
#error "SLICE_ROTATIONS: the host passes the slice rotations"
#endif
__constant float slice_rotation[2 * SLICE_COUNT] = {SLICE_ROTATIONS};

__kernel void ssao_gtao(__global const float* ray_depth, __global const float* normals,
                        __global const int* tiles, __global float* ao_out, GtaoParams p,
                        __constant float* tone_table) {
  SSAO_SCREEN(p.screen);
  SSAO_PIXEL(width, height);
  float ao = 1.0f;  // sky: open, exactly
  // A work-group within a tile of sky has nothing to sample (tiles.h).
  if (ssao_group_has_surface(tiles, width)) {
    // The depth with a border of +infinity around it, as raycast.cl reads it (ray_depth.cl):
    // a sample off the image or on the sky is not valid, without a test of its own.
    const uint stride = SSAO_RAY_DEPTH_STRIDE(width);
    const float d_raw = ray_depth[SSAO_RAY_DEPTH_PIXEL(width)];
    const int surface = ssao_is_surface(d_raw, sky_depth);
    const float d = surface ? d_raw : 1.0f;

    const float persp = ortho ? 1.0f : d;
    const float px = SSAO_VIEW_X(x, d), py = SSAO_VIEW_Y(y, d), pz = -d;
    const int plane = width * height;
    const float nx = normals[idx], ny = normals[plane + idx], nz = normals[2 * plane + idx];
    // Towards the eye: +Z for orthographic cameras.
    const float inv_p = 1.0f / sqrt(px * px + py * py + pz * pz);
    const float vx = ortho ? 0.0f : -px * inv_p;
    const float vy = ortho ? 0.0f : -py * inv_p;
    const float vz = ortho ? 1.0f : -pz * inv_p;

    const float r = ssao_hemisphere_radius(p.hemisphere, d);
    const float radius_px = r * 0.5f * width / (scale_x * persp);
    const float falloff_mul = 1.0f / (p.falloff * r);
    const float inv_depth_range2 = 1.0f / (p.hemisphere.depth_range * p.hemisphere.depth_range);

    const uint h = ssao_noise_rotation((uint)x, (uint)y, p.seed, SSAO_TILED);
    const float jitter = ssao_noise_jitter((uint)x, (uint)y, p.seed, SSAO_TILED, h);
    const float c0 = ssao_rotation_cos(h), s0 = ssao_rotation_sin(h);

    // view.x of ray_depth's column ix (one more left of the image) at depth 1 is ix * cx1 + cx0
    // (rows likewise).
    const float cx1 = 2.0f * scale_x / width, cx0 = (1.0f / width - 1.0f) * scale_x - cx1;
    const float cy1 = -2.0f * scale_y / height, cy0 = (1.0f - 1.0f / height) * scale_y - cy1;
    const float fx_c = x + 1.5f, fy_c = y + 1.5f;
    const float plane_epsilon = p.depth_epsilon * d;

    float visible = 0.0f, open = 0.0f;
#pragma unroll
    for (int s = 0; s < SLICE_COUNT; ++s) {
      // The slice's direction in view space (x right, y up); on screen rows grow downwards.
      const float cr = slice_rotation[2 * s], sr = slice_rotation[2 * s + 1];
      const float dx = c0 * cr - s0 * sr, dy = s0 * cr + c0 * sr;
      // Its in-plane direction orthogonal to the view vector, and the plane's axis.
      const float dv = dx * vx + dy * vy;
      const float ox = dx - dv * vx, oy = dy - dv * vy, oz = -dv * vz;
      float ax = oy * vz - oz * vy, ay = oz * vx - ox * vz, az = ox * vy - oy * vx;
      const float inv_a = 1.0f / sqrt(ax * ax + ay * ay + az * az);
      ax *= inv_a;
      ay *= inv_a;
      az *= inv_a;
      // The normal projected into the slice: its length weights the slice, its angle n to the
      // view vector (signed towards +direction; only its cosine and sine are needed) centres the
      // visible half circle.
      const float na = nx * ax + ny * ay + nz * az;
      const float qx = nx - ax * na, qy = ny - ay * na, qz = nz - az * na;
      const float q_len = sqrt(qx * qx + qy * qy + qz * qz);
      const float cos_n =
          fmin(1.0f, fmax(0.0f, (qx * vx + qy * vy + qz * vz) / fmax(q_len, 1e-20f)));
      const float sign_n = qx * ox + qy * oy + qz * oz < 0.0f ? -1.0f : 1.0f;
      const float sin_n = sign_n * sqrt(1.0f - cos_n * cos_n);
      // The lowest horizons: the tangent plane, cos(n + pi/2) and cos(n - pi/2).
      const float low0 = -sin_n, low1 = sin_n;
      float hc0 = low0, hc1 = low1;
#pragma unroll
      for (int j = 0; j < STEP_COUNT; ++j) {
        const float off = fmax(((float)j + jitter) * (1.0f / STEP_COUNT) * radius_px, 1.0f);
#pragma unroll
        for (int side = 0; side < 2; ++side) {
          const float dir = side == 0 ? 1.0f : -1.0f;
          const float fx = fx_c + dir * off * dx, fy = fy_c - dir * off * dy;
          // ray_depth's column and row, off the image on its border (as in raycast.cl).
          const int jx = (int)fx, jy = (int)fy;
          const uint ix = min((uint)jx, (uint)width + 1u), iy = min((uint)jy, (uint)height + 1u);
          const float db = ray_depth[iy * stride + ix];
#ifdef ORTHOGRAPHIC  // a build option, as in raycast.cl: no select a sample
          const float persp_b = 1.0f;
#else
          const float persp_b = db;
#endif
          const float sx = ((float)jx * cx1 + cx0) * persp_b - px;
          const float sy = ((float)jy * cy1 + cy0) * persp_b - py;
          const float sz = -db - pz;
          const float len2 = sx * sx + sy * sy + sz * sz;
          // Only a point above the tangent plane raises the horizon. Steps snap to pixel centres,
          // off the slice by up to half a pixel: on a plane at a grazing angle that alone would
          // lift the horizon, as it would for the ray casting (raycast.cl).
          const float above = sx * nx + sy * ny + sz * nz;
          // At a depth of +infinity (sky, the border) len2 is infinite or NaN.
          const int valid = len2 > 0.0f && len2 < INFINITY;
          const int raises = valid && above > plane_epsilon;
          const float len = sqrt(valid ? len2 : 1.0f);
          const float shc_raw = (sx * vx + sy * vy + sz * vz) / len;
#ifdef UNIT_DEPTH_RANGE  // a build option: DepthRange 1, the distance is the length (if valid)
          const float dist = len;
#else
          const float dist = sqrt(sx * sx + sy * sy + sz * sz * inv_depth_range2);
#endif
          const float w = valid ? fmin(1.0f, fmax(0.0f, (r - dist) * falloff_mul)) : 0.0f;
          const float low = side == 0 ? low0 : low1;
          // A sample on or below the tangent plane stands at the lowest horizon: it cannot raise
          // the horizon, but it does let it sink back (thin occluders).
          const float shc = raises ? low + (shc_raw - low) * w : low;
          const float hc = side == 0 ? hc0 : hc1;
          const float next = valid ? fmax(shc, hc + (shc - hc) * p.thin_occluder * w) : hc;
          hc0 = side == 0 ? next : hc0;
          hc1 = side == 0 ? hc1 : next;
        }
      }
      // Horizons within [n - pi/2, n + pi/2]: no lower than the tangent plane.
      hc0 = fmin(1.0f, fmax(hc0, low0));
      hc1 = fmin(1.0f, fmax(hc1, low1));
      const float h1 = ssao_acos(hc0), sin_h1 = sqrt(1.0f - hc0 * hc0);
      const float h0 = -ssao_acos(hc1), sin_h0 = -sqrt(1.0f - hc1 * hc1);
      const float arc0 = ssao_horizon_arc(h0, hc1, sin_h0, cos_n, sin_n);
      const float arc1 = ssao_horizon_arc(h1, hc0, sin_h1, cos_n, sin_n);
      visible += q_len * (arc0 + arc1);
      open += q_len * (cos_n + sign_n * ssao_acos(cos_n) * sin_n);
    }
    const float visibility = fmin(1.0f, fmax(0.0f, visible / fmax(open, 1e-20f)));
    const float u = (1.0f - visibility) * 255.0f;
    const int i0 = min((int)u, 254);
    const float f = u - (float)i0;
    const float toned = tone_table[i0] + (tone_table[i0 + 1] - tone_table[i0]) * f;
    ao = surface ? toned : 1.0f;
  }
  if (gx < width && gy < height) ao_out[idx] = ao;
}
