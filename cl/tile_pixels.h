// The tile of a kernel with one work-item per tile (tiles.cl, blur_tiles.cl). Not in tiles.h,
// which the sampling kernels include: PoCL's code for the HQ ray casting came out 5 % slower
// with this function in its source, unused (measured, not investigated).
#ifndef SSAO_CL_TILE_PIXELS_H
#define SSAO_CL_TILE_PIXELS_H

#include "params.h"

// The pixels [x0, x1) x [y0, y1) of the work-item's tile, its id clamped into the grid.
typedef struct {
  int x0, y0, x1, y1;
} SsaoTilePixels;
static inline SsaoTilePixels ssao_work_item_tile(SurfaceTilesParams p) {
  SsaoTilePixels t;
  t.x0 = min((int)get_global_id(0), p.tiles_x - 1) * SSAO_TILE_WIDTH;
  t.y0 = min((int)get_global_id(1), p.tiles_y - 1) * SSAO_TILE_HEIGHT;
  t.x1 = min(t.x0 + SSAO_TILE_WIDTH, p.screen.width);
  t.y1 = min(t.y0 + SSAO_TILE_HEIGHT, p.screen.height);
  return t;
}

#endif
