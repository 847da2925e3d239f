// Whether the work-group's pixels may hold a surface, from the tiles of tiles.cl: the normals,
// the ray casting, the horizon search and the blur do nothing for a work-group that lies within
// a tile of sky, whose pixels get what sky gets after the work. The value is the same for the whole
// work-group (it depends on the group's id alone), so the work-item loop of a CPU driver
// branches once per group around its vectorised body, and a GPU's warps skip it together. A
// work-group that spans more than one tile (a work-group shape that does not divide the tile)
// reads no tile and always works: the output is the same for any shape.
#ifndef SSAO_CL_TILES_H
#define SSAO_CL_TILES_H

#include "params.h"

static inline int ssao_group_has_surface(__global const int* tiles, int width) {
  const int lx = (int)get_local_size(0), ly = (int)get_local_size(1);
  const int within_one = SSAO_TILE_WIDTH % lx == 0 && SSAO_TILE_HEIGHT % ly == 0;
  const int tiles_x = ssao_tile_count(width, SSAO_TILE_WIDTH);
  const int tx = (int)get_group_id(0) * lx / SSAO_TILE_WIDTH;
  const int ty = (int)get_group_id(1) * ly / SSAO_TILE_HEIGHT;
  return !within_one || tiles[ty * tiles_x + tx] != 0;
}

// Whether pixel (x, y)'s own tile is on, for a work-group the test above could not tell about
// (one across tiles: the host builds with SSAO_GROUP_IN_TILE when the work-group shape divides
// the tile, and a kernel calls this only without it). A kernel whose tiles are not exact (the ray
// casting's after a first look, frame/plan.cpp) keeps its output the same for any work-group
// shape with it.
static inline int ssao_pixel_tile_on(__global const int* tiles, int width, int x, int y) {
  const int tiles_x = ssao_tile_count(width, SSAO_TILE_WIDTH);
  return tiles[(y / SSAO_TILE_HEIGHT) * tiles_x + x / SSAO_TILE_WIDTH] != 0;
}

#endif
