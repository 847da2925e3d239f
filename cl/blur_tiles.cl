// The tiles one pass of the blur works on (tiles.h): those holding a surface with an AO below
// 1 - open_tolerance (ShadedTilesParams) within the pass's reach. Where every tap's AO is 1, the
// pass writes 1 (the sum of the weighted taps is the sum of the weights, term by term, since
// w * 1 is w); within the tolerance of 1, a value as near. Such tiles keep their AO unblurred:
// with a tolerance of 0 the output is the same. Open surfaces (the open blocks, rays that find
// nothing) and the sky are such tiles. Two kernels, one work-item per tile each, as tiles.cl:
// ssao_shaded_tiles marks the tiles of the pass's input with an AO below that (NaN included);
// ssao_blur_tiles takes the surface tiles with a shaded tile within the pass's reach. The first
// look (frame/plan.cpp) runs the same two over its one-ray AO, with the ray tiles for the
// surface tiles: what the full ray casting then samples.
#include "screen.h"
#include "tile_pixels.h"

__kernel void ssao_shaded_tiles(__global const float* ao, __global int* shaded,
                                ShadedTilesParams sp) {
  const SurfaceTilesParams p = sp.tiles;
  const float open = 1.0f - sp.open_tolerance;
  const int tx = get_global_id(0), ty = get_global_id(1), width = p.screen.width;
  const SsaoTilePixels t = ssao_work_item_tile(p);
  int other = 0;
  for (int y = t.y0; y < t.y1; ++y)
    for (int x = t.x0; x < t.x1; ++x) other |= !(ao[y * width + x] >= open);
  if (tx < p.tiles_x && ty < p.tiles_y) shaded[ty * p.tiles_x + tx] = other;
}

__kernel void ssao_blur_tiles(__global const int* surface_tiles, __global const int* shaded,
                              __global int* blur_tiles, BlurTilesParams p) {
  const int tiles_x = p.tiles.tiles_x, tiles_y = p.tiles.tiles_y;
  const int tx = min((int)get_global_id(0), tiles_x - 1);
  const int ty = min((int)get_global_id(1), tiles_y - 1);
  int near = 0;
  for (int uy = max(ty - p.reach_y, 0); uy <= min(ty + p.reach_y, tiles_y - 1); ++uy)
    for (int ux = max(tx - p.reach_x, 0); ux <= min(tx + p.reach_x, tiles_x - 1); ++ux)
      near |= shaded[uy * tiles_x + ux] != 0;
  const int t = ty * tiles_x + tx;
  if ((int)get_global_id(0) < tiles_x && (int)get_global_id(1) < tiles_y)
    blur_tiles[t] = surface_tiles[t] != 0 && near;
}
