#include <algorithm>

#include "reference/kernels.hpp"

namespace ssao::reference {

void shadedTiles(const ShadedTilesParams& sp, const float* ao, float* shaded) {
  const SurfaceTilesParams& p = sp.tiles;
  const ScreenParams& s = p.screen;
  const float open = 1.0f - sp.open_tolerance;
  std::fill(shaded, shaded + p.tiles_x * p.tiles_y, 0.0f);
  for (int y = 0; y < s.height; ++y)
    for (int x = 0; x < s.width; ++x)
      if (!(ao[y * s.width + x] >= open))
        shaded[(y / SSAO_TILE_HEIGHT) * p.tiles_x + x / SSAO_TILE_WIDTH] = 1.0f;
}

void blurTiles(const BlurTilesParams& p, const float* surface_tiles, const float* shaded,
               float* blur_tiles) {
  const int tiles_x = p.tiles.tiles_x, tiles_y = p.tiles.tiles_y;
  for (int ty = 0; ty < tiles_y; ++ty)
    for (int tx = 0; tx < tiles_x; ++tx) {
      bool near = false;  // a shaded tile within the pass's reach
      for (int uy = std::max(ty - p.reach_y, 0); uy <= std::min(ty + p.reach_y, tiles_y - 1); ++uy)
        for (int ux = std::max(tx - p.reach_x, 0); ux <= std::min(tx + p.reach_x, tiles_x - 1);
             ++ux)
          near = near || shaded[uy * tiles_x + ux] != 0.0f;
      const int t = ty * tiles_x + tx;
      blur_tiles[t] = surface_tiles[t] != 0.0f && near ? 1.0f : 0.0f;
    }
}

}  // namespace ssao::reference
