// ssao_open_blocks: 1 for each block of SSAO_PLANE_BLOCK x SSAO_PLANE_BLOCK pixels where no ray
// of the ray casting (RaycastParams) can be blocked, so that raycast.cl gives its pixels the
// open AO without sampling; 0 where one might be. Conservative, never approximate: a block is
// open only if a bound proves it, from the summaries of block_planes.cl (params.h, plane.h).
//
// A step of pixel i at ray_depth's pixel j blocks only if the visible point there lies above
// i's tangent plane by the depth epsilon, that is (plane.h) 1 / db(j) > P_i(j) (1 + mu_i), with
// mu_i = eps t_i / (1 - eps t_i), and only if db lies within (qw - thickness, qw), qw the step's
// distance. The steps of the block's pixels lie within `reach` of their points (the radius at
// the block's largest depth, times normal_bias + max(1, depth_range)), hence within a box of
// ray_depth's columns and rows and a range of distances. For every block U that box meets, with
// depths in that range, 1 / db(j) <= P_U(j) + e_U; and P_i(j) >= P(j) - delta(j) from the range
// of the pixels' coefficients. Where the first bound lies below the second, times 1 + mu, at
// every corner of U's part of the box (both sides are affine, or concave, in j), nothing in U
// blocks. A margin of a few float roundings keeps the kernel's own rounding on the safe side.
// Perspective cameras only: an orthographic block is never open.
#include "plane.h"
#include "screen.h"

#define SSAO_OPEN_MARGIN 1e-5f  // relative to the size of the bounds' terms

__kernel void ssao_open_blocks(__global const float* planes, __global int* open,
                               OpenBlocksParams p) {
  const RaycastParams r = p.rays;
  SSAO_SCREEN(r.screen);
  const int bx = min((int)get_global_id(0), p.blocks_x - 1);
  const int by = min((int)get_global_id(1), p.blocks_y - 1);
  const int blocks = p.blocks_x * p.blocks_y, b = by * p.blocks_x + bx;
#define SSAO_PLANE_OF(channel, block) planes[(channel)*blocks + (block)]
  const float d_min = SSAO_PLANE_OF(SSAO_PLANE_D_MIN, b),
              d_max = SSAO_PLANE_OF(SSAO_PLANE_D_MAX, b);
  const float eps = r.depth_epsilon;
  const float t_min = SSAO_PLANE_OF(SSAO_PLANE_T_MIN, b),
              t_max = SSAO_PLANE_OF(SSAO_PLANE_T_MAX, b);
  int is_open = !(d_min <= d_max);  // no surface: nothing to sample
  // A work-item past the grid's edge (the launch rounds it up to whole work-groups) stores
  // nothing and scans nothing.
  const int in_grid = (int)get_global_id(0) < p.blocks_x && (int)get_global_id(1) < p.blocks_y;
  // Every pixel must see its plane's front with the epsilon taken off (mu finite).
  if (in_grid && !is_open && !ortho && eps * t_max < 1.0f) {
    const float mu_min = eps * t_min / (1.0f - eps * t_min);
    const float mu_max = eps * t_max / (1.0f - eps * t_max);
    const float radius = ssao_hemisphere_radius(r.hemisphere, d_max);
    const float reach =
        1.001f * radius * (r.normal_bias + SSAO_MAX(1.0f, r.hemisphere.depth_range));
    const float w_lo = d_min - reach, w_hi = d_max + reach;
    const float thickness = r.thickness_scale * radius;
    const float occluder_lo = w_lo - thickness;
    // A blocking step's visible point lies on the step's view ray, less than the thickness
    // nearer along the view axis: within reach + thickness * |q| / w of the pixel's point, and
    // |q| / w <= sqrt(1 + scale_x^2 + scale_y^2) for a step on the screen. A block whose box of
    // points lies farther than that from this block's holds no such point.
    const float near_points =
        reach + 1.01f * thickness * sqrt(1.0f + scale_x * scale_x + scale_y * scale_y);
    // The reach box, from the points' view-space ranges (x / w is monotonic in each).
    const float x_lo = SSAO_PLANE_OF(SSAO_PLANE_X_MIN, b) - reach;
    const float x_hi = SSAO_PLANE_OF(SSAO_PLANE_X_MAX, b) + reach;
    const float y_lo = SSAO_PLANE_OF(SSAO_PLANE_Y_MIN, b) - reach;
    const float y_hi = SSAO_PLANE_OF(SSAO_PLANE_Y_MAX, b) + reach;
    const float half_w = 0.5f * width, half_h = 0.5f * height;
    const float kx = half_w / scale_x, ky = -half_h / scale_y;
    const float fx_lo =
        SSAO_MIN(SSAO_MIN(x_lo / w_lo, x_lo / w_hi), SSAO_MIN(x_hi / w_lo, x_hi / w_hi));
    const float fx_hi =
        SSAO_MAX(SSAO_MAX(x_lo / w_lo, x_lo / w_hi), SSAO_MAX(x_hi / w_lo, x_hi / w_hi));
    const float fy_lo =
        SSAO_MIN(SSAO_MIN(y_lo / w_lo, y_lo / w_hi), SSAO_MIN(y_hi / w_lo, y_hi / w_hi));
    const float fy_hi =
        SSAO_MAX(SSAO_MAX(y_lo / w_lo, y_lo / w_hi), SSAO_MAX(y_hi / w_lo, y_hi / w_hi));
    // Image pixels (x, y) in the box; columns jx = x + 1 (rows alike). ky < 0: rows swap.
    const float col_lo = half_w + fx_lo * kx, col_hi = half_w + fx_hi * kx;
    const float row_lo = half_h + fy_hi * ky, row_hi = half_h + fy_lo * ky;
    // The steps must stay in front of the camera, and the box must be a number of pixels.
    if (w_lo > 1e-4f * d_max && col_lo == col_lo && col_hi == col_hi && row_lo == row_lo &&
        row_hi == row_hi) {
      const float last_x = (float)(width - 1), last_y = (float)(height - 1);
      const int px0 = (int)SSAO_MIN(SSAO_MAX(col_lo - 1.0f, 0.0f), last_x);
      const int px1 = (int)SSAO_MIN(SSAO_MAX(col_hi + 1.0f, 0.0f), last_x);
      const int py0 = (int)SSAO_MIN(SSAO_MAX(row_lo - 1.0f, 0.0f), last_y);
      const int py1 = (int)SSAO_MIN(SSAO_MAX(row_hi + 1.0f, 0.0f), last_y);
      const float px = SSAO_PLANE_OF(SSAO_PLANE_P_X, b), py = SSAO_PLANE_OF(SSAO_PLANE_P_Y, b);
      const float p0 = SSAO_PLANE_OF(SSAO_PLANE_P_0, b);
      const float lo_x = SSAO_PLANE_OF(SSAO_PLANE_LO_X, b),
                  hi_x = SSAO_PLANE_OF(SSAO_PLANE_HI_X, b);
      const float lo_y = SSAO_PLANE_OF(SSAO_PLANE_LO_Y, b),
                  hi_y = SSAO_PLANE_OF(SSAO_PLANE_HI_Y, b);
      const float lo_0 = SSAO_PLANE_OF(SSAO_PLANE_LO_0, b),
                  hi_0 = SSAO_PLANE_OF(SSAO_PLANE_HI_0, b);
      const float tx_lo = SSAO_PLANE_OF(SSAO_PLANE_X_MIN, b),
                  tx_hi = SSAO_PLANE_OF(SSAO_PLANE_X_MAX, b);
      const float ty_lo = SSAO_PLANE_OF(SSAO_PLANE_Y_MIN, b),
                  ty_hi = SSAO_PLANE_OF(SSAO_PLANE_Y_MAX, b);
      is_open = 1;
      for (int uy = py0 / SSAO_PLANE_BLOCK; uy <= py1 / SSAO_PLANE_BLOCK && is_open; ++uy) {
        for (int ux = px0 / SSAO_PLANE_BLOCK; ux <= px1 / SSAO_PLANE_BLOCK && is_open; ++ux) {
          const int u = uy * p.blocks_x + ux;
          const float u_min = SSAO_PLANE_OF(SSAO_PLANE_D_MIN, u);
          const float u_max = SSAO_PLANE_OF(SSAO_PLANE_D_MAX, u);
          // No surface, or none near enough to a step to block it.
          if (!(u_min <= u_max) || u_max <= occluder_lo || u_min >= w_hi) continue;
          // The gap between the two blocks' boxes of points (view-space x, y and depth).
          const float gap_x = SSAO_MAX(0.0f, SSAO_MAX(SSAO_PLANE_OF(SSAO_PLANE_X_MIN, u) - tx_hi,
                                                      tx_lo - SSAO_PLANE_OF(SSAO_PLANE_X_MAX, u)));
          const float gap_y = SSAO_MAX(0.0f, SSAO_MAX(SSAO_PLANE_OF(SSAO_PLANE_Y_MIN, u) - ty_hi,
                                                      ty_lo - SSAO_PLANE_OF(SSAO_PLANE_Y_MAX, u)));
          const float gap_d = SSAO_MAX(0.0f, SSAO_MAX(u_min - d_max, d_min - u_max));
          if (gap_x * gap_x + gap_y * gap_y + gap_d * gap_d > near_points * near_points) continue;
          const float e = SSAO_PLANE_OF(SSAO_PLANE_E, u);
          const float upx = SSAO_PLANE_OF(SSAO_PLANE_P_X, u),
                      upy = SSAO_PLANE_OF(SSAO_PLANE_P_Y, u);
          const float up0 = SSAO_PLANE_OF(SSAO_PLANE_P_0, u);
          // U's part of the box, in ray_depth's columns and rows.
          const float jx0 = (float)(max(px0, ux * SSAO_PLANE_BLOCK) + 1);
          const float jx1 = (float)(min(px1, ux * SSAO_PLANE_BLOCK + SSAO_PLANE_BLOCK - 1) + 1);
          const float jy0 = (float)(max(py0, uy * SSAO_PLANE_BLOCK) + 1);
          const float jy1 = (float)(min(py1, uy * SSAO_PLANE_BLOCK + SSAO_PLANE_BLOCK - 1) + 1);
          for (int corner = 0; corner < 4; ++corner) {
            const float jx = corner & 1 ? jx1 : jx0, jy = corner & 2 ? jy1 : jy0;
            const float rise = jx * upx + jy * upy + up0 + e;  // >= 1 / db in U
            const float delta = SSAO_MAX(-lo_x * jx, -hi_x * jx) +
                                SSAO_MAX(-lo_y * jy, -hi_y * jy) + SSAO_MAX(-lo_0, -hi_0);
            const float base = jx * px + jy * py + p0 - delta;  // <= P_i(j) for every pixel i
            const float bound = SSAO_MIN((1.0f + mu_min) * base, (1.0f + mu_max) * base);
            const float size = ssao_abs(jx * upx) + ssao_abs(jy * upy) + ssao_abs(up0) +
                               ssao_abs(e) + ssao_abs(jx * px) + ssao_abs(jy * py) + ssao_abs(p0) +
                               ssao_abs(delta);
            is_open &= rise <= bound - SSAO_OPEN_MARGIN * size;
          }
        }
      }
    }
  }
#undef SSAO_PLANE_OF
  if (in_grid) open[b] = is_open;
}

// ssao_ray_tiles: the tiles the ray casting samples (tiles.h): those of tiles.cl with a surface,
// less those that lie within open blocks. One work-item per tile.
__kernel void ssao_ray_tiles(__global const int* surface_tiles, __global const int* open,
                             __global int* ray_tiles, OpenBlocksParams p) {
  const int width = p.rays.screen.width, height = p.rays.screen.height;
  const int tiles_x = ssao_tile_count(width, SSAO_TILE_WIDTH);
  const int tiles_y = ssao_tile_count(height, SSAO_TILE_HEIGHT);
  const int tx = min((int)get_global_id(0), tiles_x - 1),
            ty = min((int)get_global_id(1), tiles_y - 1);
  const int x1 = min((tx + 1) * SSAO_TILE_WIDTH, width) - 1;
  const int y1 = min((ty + 1) * SSAO_TILE_HEIGHT, height) - 1;
  int all_open = 1;
  for (int by = ty * SSAO_TILE_HEIGHT / SSAO_PLANE_BLOCK; by <= y1 / SSAO_PLANE_BLOCK; ++by)
    for (int bx = tx * SSAO_TILE_WIDTH / SSAO_PLANE_BLOCK; bx <= x1 / SSAO_PLANE_BLOCK; ++bx)
      all_open &= open[by * p.blocks_x + bx] != 0;
  const int t = ty * tiles_x + tx;
  if ((int)get_global_id(0) < tiles_x && (int)get_global_id(1) < tiles_y)
    ray_tiles[t] = surface_tiles[t] != 0 && !all_open;
}
