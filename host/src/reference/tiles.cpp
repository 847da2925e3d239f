#include <algorithm>

#include "reference/common.hpp"
#include "reference/kernels.hpp"

namespace ssao::reference {

void surfaceTiles(const SurfaceTilesParams& p, const float* depth, float* tiles) {
  const ScreenParams& s = p.screen;
  std::fill(tiles, tiles + p.tiles_x * p.tiles_y, 0.0f);
  for (int y = 0; y < s.height; ++y)
    for (int x = 0; x < s.width; ++x)
      if (isSurface(depth[y * s.width + x], s.sky_depth))
        tiles[(y / SSAO_TILE_HEIGHT) * p.tiles_x + x / SSAO_TILE_WIDTH] = 1.0f;
}

}  // namespace ssao::reference
