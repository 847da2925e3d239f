#include <algorithm>
#include <cmath>

#include "reference/kernels.hpp"

namespace ssao::reference {
namespace {

constexpr float kOpenMargin = 1e-5f;  // cl/open_blocks.cl's SSAO_OPEN_MARGIN

// The planes' value of channel c for block b.
struct Summary {
  const float* planes;
  int blocks;
  float operator()(int c, int b) const { return planes[c * blocks + b]; }
};

// Whether no ray of block b can be blocked (cl/open_blocks.cl derives the bound).
bool isOpen(const OpenBlocksParams& p, const Summary& at, int b) {
  const RaycastParams& r = p.rays;
  const ScreenParams& s = r.screen;
  const float d_min = at(SSAO_PLANE_D_MIN, b), d_max = at(SSAO_PLANE_D_MAX, b);
  if (!(d_min <= d_max)) return true;  // no surface
  const float eps = r.depth_epsilon;
  const float t_min = at(SSAO_PLANE_T_MIN, b), t_max = at(SSAO_PLANE_T_MAX, b);
  if (s.ortho || !(eps * t_max < 1.0f)) return false;
  const float mu_min = eps * t_min / (1.0f - eps * t_min);
  const float mu_max = eps * t_max / (1.0f - eps * t_max);
  const float radius = ssao_hemisphere_radius(r.hemisphere, d_max);
  const float reach = 1.001f * radius * (r.normal_bias + std::max(1.0f, r.hemisphere.depth_range));
  const float w_lo = d_min - reach, w_hi = d_max + reach;
  const float thickness = r.thickness_scale * radius;
  const float occluder_lo = w_lo - thickness;
  // Where a blocking step's visible point can lie: within this of the block's points.
  const float near_points =
      reach + 1.01f * thickness * std::sqrt(1.0f + s.scale_x * s.scale_x + s.scale_y * s.scale_y);
  if (!(w_lo > 1e-4f * d_max)) return false;  // a step may be behind the camera

  // The reach box in image pixels: x / w over the points' ranges, at the extremes.
  const float xs[2] = {at(SSAO_PLANE_X_MIN, b) - reach, at(SSAO_PLANE_X_MAX, b) + reach};
  const float ys[2] = {at(SSAO_PLANE_Y_MIN, b) - reach, at(SSAO_PLANE_Y_MAX, b) + reach};
  const float ws[2] = {w_lo, w_hi};
  float fx_lo = INFINITY, fx_hi = -INFINITY, fy_lo = INFINITY, fy_hi = -INFINITY;
  for (float w : ws) {
    for (float x : xs) fx_lo = std::min(fx_lo, x / w), fx_hi = std::max(fx_hi, x / w);
    for (float y : ys) fy_lo = std::min(fy_lo, y / w), fy_hi = std::max(fy_hi, y / w);
  }
  const float half_w = 0.5f * s.width, half_h = 0.5f * s.height;
  const float kx = half_w / s.scale_x, ky = -half_h / s.scale_y;
  const float col_lo = half_w + fx_lo * kx, col_hi = half_w + fx_hi * kx;
  const float row_lo = half_h + fy_hi * ky, row_hi = half_h + fy_lo * ky;
  if (std::isnan(col_lo) || std::isnan(col_hi) || std::isnan(row_lo) || std::isnan(row_hi))
    return false;
  auto pixel = [](float v, int last) {
    return static_cast<int>(std::min(std::max(v, 0.0f), static_cast<float>(last)));
  };
  const int px0 = pixel(col_lo - 1.0f, s.width - 1), px1 = pixel(col_hi + 1.0f, s.width - 1);
  const int py0 = pixel(row_lo - 1.0f, s.height - 1), py1 = pixel(row_hi + 1.0f, s.height - 1);

  const float px = at(SSAO_PLANE_P_X, b), py = at(SSAO_PLANE_P_Y, b), p0 = at(SSAO_PLANE_P_0, b);
  const float lo_x = at(SSAO_PLANE_LO_X, b), hi_x = at(SSAO_PLANE_HI_X, b);
  const float lo_y = at(SSAO_PLANE_LO_Y, b), hi_y = at(SSAO_PLANE_HI_Y, b);
  const float lo_0 = at(SSAO_PLANE_LO_0, b), hi_0 = at(SSAO_PLANE_HI_0, b);
  for (int uy = py0 / SSAO_PLANE_BLOCK; uy <= py1 / SSAO_PLANE_BLOCK; ++uy)
    for (int ux = px0 / SSAO_PLANE_BLOCK; ux <= px1 / SSAO_PLANE_BLOCK; ++ux) {
      const int u = uy * p.blocks_x + ux;
      const float u_min = at(SSAO_PLANE_D_MIN, u), u_max = at(SSAO_PLANE_D_MAX, u);
      if (!(u_min <= u_max) || u_max <= occluder_lo || u_min >= w_hi) continue;
      // The gap between the two blocks' boxes of points (view-space x, y and depth).
      auto gap = [&](int lo, int hi, float t_lo, float t_hi) {
        return std::max(0.0f, std::max(at(lo, u) - t_hi, t_lo - at(hi, u)));
      };
      const float gap_x =
          gap(SSAO_PLANE_X_MIN, SSAO_PLANE_X_MAX, at(SSAO_PLANE_X_MIN, b), at(SSAO_PLANE_X_MAX, b));
      const float gap_y =
          gap(SSAO_PLANE_Y_MIN, SSAO_PLANE_Y_MAX, at(SSAO_PLANE_Y_MIN, b), at(SSAO_PLANE_Y_MAX, b));
      const float gap_d = gap(SSAO_PLANE_D_MIN, SSAO_PLANE_D_MAX, d_min, d_max);
      if (gap_x * gap_x + gap_y * gap_y + gap_d * gap_d > near_points * near_points) continue;
      const float e = at(SSAO_PLANE_E, u);
      const float upx = at(SSAO_PLANE_P_X, u), upy = at(SSAO_PLANE_P_Y, u),
                  up0 = at(SSAO_PLANE_P_0, u);
      const float jxs[2] = {static_cast<float>(std::max(px0, ux * SSAO_PLANE_BLOCK) + 1),
                            static_cast<float>(std::min(px1, (ux + 1) * SSAO_PLANE_BLOCK - 1) + 1)};
      const float jys[2] = {static_cast<float>(std::max(py0, uy * SSAO_PLANE_BLOCK) + 1),
                            static_cast<float>(std::min(py1, (uy + 1) * SSAO_PLANE_BLOCK - 1) + 1)};
      for (float jy : jys)
        for (float jx : jxs) {
          const float rise = jx * upx + jy * upy + up0 + e;
          const float delta = std::max(-lo_x * jx, -hi_x * jx) + std::max(-lo_y * jy, -hi_y * jy) +
                              std::max(-lo_0, -hi_0);
          const float base = jx * px + jy * py + p0 - delta;
          const float bound = std::min((1.0f + mu_min) * base, (1.0f + mu_max) * base);
          const float size = std::fabs(jx * upx) + std::fabs(jy * upy) + std::fabs(up0) +
                             std::fabs(e) + std::fabs(jx * px) + std::fabs(jy * py) +
                             std::fabs(p0) + std::fabs(delta);
          if (!(rise <= bound - kOpenMargin * size)) return false;
        }
    }
  return true;
}

}  // namespace

void openBlocks(const OpenBlocksParams& p, const float* planes, float* open) {
  const Summary at{planes, p.blocks_x * p.blocks_y};
  for (int b = 0; b < p.blocks_x * p.blocks_y; ++b) open[b] = isOpen(p, at, b) ? 1.0f : 0.0f;
}

void rayTiles(const OpenBlocksParams& p, const float* surface_tiles, const float* open,
              float* ray_tiles) {
  const ScreenParams& s = p.rays.screen;
  const int tiles_x = ssao_tile_count(s.width, SSAO_TILE_WIDTH);
  const int tiles_y = ssao_tile_count(s.height, SSAO_TILE_HEIGHT);
  for (int ty = 0; ty < tiles_y; ++ty)
    for (int tx = 0; tx < tiles_x; ++tx) {
      bool all_open = true;  // every block the tile meets
      const int x1 = std::min((tx + 1) * SSAO_TILE_WIDTH, s.width) - 1;
      const int y1 = std::min((ty + 1) * SSAO_TILE_HEIGHT, s.height) - 1;
      for (int by = ty * SSAO_TILE_HEIGHT / SSAO_PLANE_BLOCK; by <= y1 / SSAO_PLANE_BLOCK; ++by)
        for (int bx = tx * SSAO_TILE_WIDTH / SSAO_PLANE_BLOCK; bx <= x1 / SSAO_PLANE_BLOCK; ++bx)
          all_open = all_open && open[by * p.blocks_x + bx] != 0.0f;
      const int t = ty * tiles_x + tx;
      ray_tiles[t] = surface_tiles[t] != 0.0f && !all_open ? 1.0f : 0.0f;
    }
}

}  // namespace ssao::reference
