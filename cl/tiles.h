// Whether the work-group's pixels may hold a surface, from the tiles of tiles.cl: the normals,
// the ray casting, the horizon search and the blur do nothing for a work-group that lies within
// a tile of sky, whose pixels get what sky gets after the work. The value is the same for the whole
// work-group (it depends on the group's id alone), so the work-item loop of a CPU driver
// branches once per group around its vectorised body, and a GPU's warps skip it together. A
// work-group that spans more than one tile (a work-group shape that does not divide the tile)
// reads no tile and always works: the output is the same for any shape. Which of the two a
// kernel is built for is the build option SSAO_GROUP_IN_TILE, set by the host (opencl/kernels.cpp)
// where its work-group shape divides the tile.
#ifndef SSAO_CL_TILES_H
#define SSAO_CL_TILES_H

#include "params.h"

static inline int ssao_group_has_surface(__global const int* tiles, int width) {
#ifdef SSAO_GROUP_IN_TILE
  const int tiles_x = ssao_tile_count(width, SSAO_TILE_WIDTH);
  const int tx = (int)(get_group_id(0) * get_local_size(0)) / SSAO_TILE_WIDTH;
  const int ty = (int)(get_group_id(1) * get_local_size(1)) / SSAO_TILE_HEIGHT;
  return tiles[ty * tiles_x + tx] != 0;
#else
  return 1;
#endif
}

// Whether pixel (x, y)'s own tile is on, for a work-group the test above could not tell about
// (one across tiles: a kernel built without SSAO_GROUP_IN_TILE calls this). A kernel whose tiles
// are not exact (the ray casting's after a first look, frame/plan.cpp) keeps its output the same
// for any work-group shape with it.
static inline int ssao_pixel_tile_on(__global const int* tiles, int width, int x, int y) {
  const int tiles_x = ssao_tile_count(width, SSAO_TILE_WIDTH);
  return tiles[(y / SSAO_TILE_HEIGHT) * tiles_x + x / SSAO_TILE_WIDTH] != 0;
}

#endif
