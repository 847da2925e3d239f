// The tile of a kernel with one work-item per tile (tiles.cl, blur_tiles.cl). Not in tiles.h,
// which the sampling kernels include: PoCL's code for the HQ ray casting came out 5 % slower
// with this function in its source, unused (measured, not investigated).
#ifndef SSAO_CL_TILE_PIXELS_H
#define SSAO_CL_TILE_PIXELS_H

#include "params.h"

// The pixels [x0, x1) x [y0, y1) of the work-item's tile, its id clamped into the grid; none
// for a work-item past the grid's edge (the launch rounds the grid up to whole work-groups, and
// a row of tiles is often narrower than one: 30 tiles at 1920 pixels, 64 work-items).
typedef struct {
  int x0, y0, x1, y1;
} SsaoTilePixels;
static inline SsaoTilePixels ssao_work_item_tile(SurfaceTilesParams p) {
  const int tx = get_global_id(0), ty = get_global_id(1);
  const int in_grid = tx < p.tiles_x && ty < p.tiles_y;
  SsaoTilePixels t;
  t.x0 = min(tx, p.tiles_x - 1) * SSAO_TILE_WIDTH;
  t.y0 = min(ty, p.tiles_y - 1) * SSAO_TILE_HEIGHT;
  t.x1 = in_grid ? min(t.x0 + SSAO_TILE_WIDTH, p.screen.width) : t.x0;
  t.y1 = in_grid ? min(t.y0 + SSAO_TILE_HEIGHT, p.screen.height) : t.y0;
  return t;
}

#endif
