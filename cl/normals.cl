// View-space normals for the ray-casting pass: either the renderer's normal buffer rotated into
// view space, or, where there is none (or a pixel's normal is unusable), reconstructed from
// the depth buffer. Normals are planar (all x, then all y, then all z: contiguous loads and
// stores vectorise, float4 ones gather); out: unit view-space normals facing the camera.
//
// Scalar arithmetic and a single masked store, like raycast.cl, so PoCL vectorises it.
#include "screen.h"
#include "tiles.h"

__kernel void ssao_normals(__global const float* depth, __global const float* normals_in,
                           __global const int* tiles, __global float* normals_out,
                           NormalsParams p) {
  SSAO_SCREEN(p.screen);
  const float* rot = p.to_view;
  SSAO_PIXEL(width, height);
  const size_t plane = (size_t)width * height;
  float out_x = 0.0f, out_y = 0.0f, out_z = 1.0f;  // sky
  // A work-group within a tile of sky has no normal to find (tiles.h).
  if (ssao_group_has_surface(tiles, width)) {
    const float d_raw = depth[idx];
    const int surface = ssao_is_surface(d_raw, sky_depth);
    const float d0 = surface ? d_raw : 1.0f;
    const float px = SSAO_VIEW_X(x, d0), py = SSAO_VIEW_Y(y, d0), pz = -d0;

    // Direction to the eye: +Z for orthographic cameras, -p normalised for perspective ones.
    const float inv_p = 1.0f / sqrt(px * px + py * py + pz * pz);
    const float ex = ortho ? 0.0f : -px * inv_p;
    const float ey = ortho ? 0.0f : -py * inv_p;
    const float ez = ortho ? 1.0f : -pz * inv_p;

    // The renderer's normal rotated into view space, where usable (false for zero and NaN).
    // HAS_INPUT (build option, NormalsParams.has_input): without it the buffer is a 3-float dummy.
#ifdef HAS_INPUT
    const float mx = normals_in[idx], my = normals_in[plane + idx];
    const float mz = normals_in[2 * plane + idx];
    const float vx = rot[0] * mx + rot[1] * my + rot[2] * mz;
    const float vy = rot[3] * mx + rot[4] * my + rot[5] * mz;
    const float vz = rot[6] * mx + rot[7] * my + rot[8] * mz;
    const float v_len2 = vx * vx + vy * vy + vz * vz;
    const int have_input = v_len2 > 1e-12f && v_len2 < 1e30f;
#else
    const float vx = 0.0f, vy = 0.0f, vz = 0.0f, v_len2 = 0.0f;
    const int have_input = 0;
#endif

    // Reconstruction from one-sided differences, towards the neighbour whose depth is closer to
    // the centre's: across a silhouette the other side belongs to another surface, and a central
    // difference would tilt the normal into a black line. Rows grow downwards and view +Y
    // upwards, so the vertical tangent points from row y + 1 to row y - 1. The neighbours are
    // loaded at constant offsets from idx, as in blur.cl: vector loads, no gathers.
    const float dl = x > 0 ? depth[idx - 1] : 0.0f;
    const float dr = x + 1 < width ? depth[idx + 1] : 0.0f;
    const float dd = depth[idx + (long)(min(y + 1, height - 1) - y) * width];
    const float du = depth[idx - (long)(y - max(y - 1, 0)) * width];
    const int ok_l = (x > 0) & ssao_is_surface(dl, sky_depth);
    const int ok_r = (x + 1 < width) & ssao_is_surface(dr, sky_depth);
    const int ok_d = (y + 1 < height) & ssao_is_surface(dd, sky_depth);
    const int ok_u = (y > 0) & ssao_is_surface(du, sky_depth);
    // (Squares rather than fabs(): PoCL's fabs blocks the work-item loop vectoriser.)
    const int use_r = ok_r && (!ok_l || (dr - d0) * (dr - d0) < (dl - d0) * (dl - d0));
    const int use_u = ok_u && (!ok_d || (du - d0) * (du - d0) < (dd - d0) * (dd - d0));
    const float dh = use_r ? dr : (ok_l ? dl : d0);  // horizontal neighbour used
    const float dv = use_u ? du : (ok_d ? dd : d0);  // vertical neighbour used
    const float hs = use_r ? 1.0f : -1.0f;           // tangent = sign * (neighbour - centre)
    const float vs = use_u ? 1.0f : -1.0f;
    const int hx = use_r ? x + 1 : x - 1, vy_row = use_u ? y - 1 : y + 1;
    const float tx = hs * (SSAO_VIEW_X(hx, dh) - px), ty = hs * (SSAO_VIEW_Y(y, dh) - py),
                tz = hs * (d0 - dh);
    const float ux = vs * (SSAO_VIEW_X(x, dv) - px), uy = vs * (SSAO_VIEW_Y(vy_row, dv) - py);
    const float uz = vs * (d0 - dv);
    const float cx = ty * uz - tz * uy, cy = tz * ux - tx * uz, cz = tx * uy - ty * ux;
    const float c_len2 = cx * cx + cy * cy + cz * cz;
    const int rebuilt = (ok_l || ok_r) && (ok_d || ok_u) && c_len2 > 0.0f;

    // Preference: input normal, else reconstruction, else (isolated pixel) facing the camera.
    const float inv_v = 1.0f / sqrt(have_input ? v_len2 : 1.0f);
    const float inv_c = 1.0f / sqrt(rebuilt ? c_len2 : 1.0f);
    float nx = have_input ? vx * inv_v : (rebuilt ? cx * inv_c : ex);
    float ny = have_input ? vy * inv_v : (rebuilt ? cy * inv_c : ey);
    float nz = have_input ? vz * inv_v : (rebuilt ? cz * inv_c : ez);
    const float facing = nx * ex + ny * ey + nz * ez < 0.0f ? -1.0f : 1.0f;  // only front faces
    out_x = surface ? facing * nx : 0.0f;
    out_y = surface ? facing * ny : 0.0f;
    out_z = surface ? facing * nz : 1.0f;
  }
  if (gx < width && gy < height) {
    normals_out[idx] = out_x;
    normals_out[plane + idx] = out_y;
    normals_out[2 * plane + idx] = out_z;
  }
}
