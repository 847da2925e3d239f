// ssao_surface_tiles: 1 for each tile of SSAO_TILE_WIDTH x SSAO_TILE_HEIGHT pixels (params.h)
// that holds at least one surface pixel, 0 for a tile of sky alone (sky.h), as ints (tiles.h
// says why). One work-item per tile, its rows read in order.
#include "screen.h"

__kernel void ssao_surface_tiles(__global const float* depth, __global int* tiles,
                                 SurfaceTilesParams p) {
  const int tx = get_global_id(0), ty = get_global_id(1);
  const int width = p.screen.width, height = p.screen.height;
  const int x0 = min(tx, p.tiles_x - 1) * SSAO_TILE_WIDTH;
  const int y0 = min(ty, p.tiles_y - 1) * SSAO_TILE_HEIGHT;
  const int x1 = min(x0 + SSAO_TILE_WIDTH, width), y1 = min(y0 + SSAO_TILE_HEIGHT, height);
  int surface = 0;
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x)
      surface |= ssao_is_surface(depth[y * width + x], p.screen.sky_depth);
  if (tx < p.tiles_x && ty < p.tiles_y) tiles[ty * p.tiles_x + tx] = surface;
}
