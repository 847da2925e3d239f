// ssao_surface_tiles: 1 for each tile of SSAO_TILE_WIDTH x SSAO_TILE_HEIGHT pixels (params.h)
// that holds at least one surface pixel, 0 for a tile of sky alone (sky.h), as ints (tiles.h
// says why). One work-item per tile, its rows read in order.
#include "screen.h"
#include "tile_pixels.h"

__kernel void ssao_surface_tiles(__global const float* depth, __global int* tiles,
                                 SurfaceTilesParams p) {
  const int tx = get_global_id(0), ty = get_global_id(1), width = p.screen.width;
  const SsaoTilePixels t = ssao_work_item_tile(p);
  int surface = 0;
  for (int y = t.y0; y < t.y1; ++y)
    for (int x = t.x0; x < t.x1; ++x)
      surface |= ssao_is_surface(depth[y * width + x], p.screen.sky_depth);
  if (tx < p.tiles_x && ty < p.tiles_y) tiles[ty * p.tiles_x + tx] = surface;
}
