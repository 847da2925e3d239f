#pragma once
// The images of a frame and their shapes. Each has a fixed resolution (full, or the half of
// r_half_scale_ssao) and channel count (normals: 3, as planes on OpenCL devices).
#include <cstddef>
#include <iterator>

#include "frame/params.hpp"  // cl/params.h: the blocks' channels

namespace ssao {

enum class Image {
  None,     // an optional input that is absent
  DepthIn,  // hardware depth (depth_encoding), before the linearisation into Depth
  Depth,
  NormalsIn,
  Terrain,  // r_double_depth_ssao: the terrain alone, then at half resolution, blurred
  HalfTerrain,
  TerrainSmooth,
  TerrainScratch,
  Combined,         // the scene laid over the smoothed terrain
  TerrainGeometry,  // then, after the effect, at half resolution: terrain (+depth) or not (-depth)
  TerrainAo,
  TerrainAoScratch,
  TerrainAoChange,
  Normals,
  Ao,  // the effect's output
  AoScratch,
  HalfDepth,
  HalfNormalsIn,
  HalfNormals,
  HalfAo,
  HalfAoScratch,
  OccluderWidths,  // the width of the object each pixel shows (cl/widths.cl), at either scale
  HalfOccluderWidths,
  RayDepth,  // the depth the ray casting reads (cl/ray_depth.cl), at either scale
  HalfRayDepth,
  SurfaceTiles,  // which tiles of the work resolution hold a surface (cl/tiles.cl): ints on
                 // OpenCL devices (cl/tiles.h says why), floats in the reference
  PlaneColumns,  // the blocks' summaries (cl/block_planes.cl), per column, then per block
  BlockPlanes,
  OpenBlocks,        // the blocks where no ray can be blocked (cl/open_blocks.cl), ints as tiles
  DetailOpenBlocks,  // the same for the detail path's rays
  RayTiles,          // the surface tiles less the open blocks': what the ray casting samples
  DetailRayTiles,
  ShadedTiles,      // the tiles of a blur pass's input with an AO below 1 (cl/blur_tiles.cl)
  BlurTiles,        // the surface tiles with a shaded tile within its reach: what the pass blurs
  LookTiles,        // the ray tiles with a ray the first look found blocked within reach of them
  DetailLookTiles,  // the same for the detail path's rays
  Count
};

struct ImageShape {
  bool half;            // at the half-resolution screen
  int channels;         // 1, or 3 for normals
  bool tiles = false;   // one value per tile of the full screen (SSAO_TILE_WIDTH x _HEIGHT)
  bool border = false;  // with a border of one pixel around its screen (cl/params.h, RayDepth)
  bool blocks = false;  // one value per block of the full screen (SSAO_PLANE_BLOCK square)
  bool block_columns = false;  // one value per column of each row of blocks
};

// One row per image, in the enum's order: a new image without its row does not build.
constexpr ImageShape kImageShapes[] = {
    {false, 1},               // None
    {false, 1},               // DepthIn
    {false, 1},               // Depth
    {false, 3},               // NormalsIn
    {false, 1},               // Terrain
    {true, 1},                // HalfTerrain
    {true, 1},                // TerrainSmooth
    {true, 1},                // TerrainScratch
    {false, 1},               // Combined
    {true, 1},                // TerrainGeometry
    {true, 1},                // TerrainAo
    {true, 1},                // TerrainAoScratch
    {true, 1},                // TerrainAoChange
    {false, 3},               // Normals
    {false, 1},               // Ao
    {false, 1},               // AoScratch
    {true, 1},                // HalfDepth
    {true, 3},                // HalfNormalsIn
    {true, 3},                // HalfNormals
    {true, 1},                // HalfAo
    {true, 1},                // HalfAoScratch
    {false, 1},               // OccluderWidths
    {true, 1},                // HalfOccluderWidths
    {false, 1, false, true},  // RayDepth
    {true, 1, false, true},   // HalfRayDepth
    {false, 1, true},         // SurfaceTiles: the full screen's tiles (a half screen has fewer)
    {false, SSAO_PLANE_COLUMN_CHANNELS, false, false, false, true},  // PlaneColumns
    {false, SSAO_PLANE_CHANNELS, false, false, true},                // BlockPlanes
    {false, 1, false, false, true},                                  // OpenBlocks
    {false, 1, false, false, true},                                  // DetailOpenBlocks
    {false, 1, true},                                                // RayTiles
    {false, 1, true},                                                // DetailRayTiles
    {false, 1, true},                                                // ShadedTiles
    {false, 1, true},                                                // BlurTiles
    {false, 1, true},                                                // LookTiles
    {false, 1, true},                                                // DetailLookTiles
};
static_assert(std::size(kImageShapes) == static_cast<size_t>(Image::Count),
              "kImageShapes has one row per Image");

constexpr ImageShape imageShape(Image image) {
  return kImageShapes[static_cast<size_t>(image)];
}

// The values of one channel of each kind of image, for one frame's screens.
struct ImageSizes {
  size_t full = 0, half = 0, tiles = 0, full_border = 0, half_border = 0, blocks = 0,
         block_columns = 0;
  size_t of(Image image) const {
    const ImageShape shape = imageShape(image);
    if (shape.tiles) return tiles;
    if (shape.blocks) return blocks;
    if (shape.block_columns) return block_columns;
    if (shape.border) return shape.half ? half_border : full_border;
    return shape.half ? half : full;
  }
};

}  // namespace ssao
