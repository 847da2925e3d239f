#pragma once
// A plain, scalar C++ version of every kernel in cl/: the oracle of the kernel tests and the
// `--device reference` path. Written to be read; each function mirrors one kernel and takes
// the same parameter struct (cl/params.h) and tables (frame/params.hpp). Normals are interleaved
// here. The kernels of cl/<file>.cl are defined in host/src/reference/<file>.cpp, the helpers they
// share in reference/common.hpp.
#include <glm/glm.hpp>

#include "frame/params.hpp"

namespace ssao::reference {

// cl/normals.cl. normals_in may be null (reconstruct everywhere). out: unit view-space normals
// facing the camera. tiles: surfaceTiles of depth (below); a tile of sky gets (0, 0, 1).
void normals(const NormalsParams& p, const float* depth, const glm::vec3* normals_in,
             const float* tiles, glm::vec3* out);

// cl/tiles.cl: 1 for each tile that holds a surface pixel, else 0.
void surfaceTiles(const SurfaceTilesParams& p, const float* depth, float* tiles);

// cl/widths.cl: the world-space width of the object each pixel shows (1e30: wide, or sky).
void occluderWidths(const OccluderWidthParams& p, const float* depth, float* widths);

// cl/ray_depth.cl: the depth with +infinity for sky and on a border of one pixel around it
// (cl/params.h, SSAO_RAY_DEPTH_INDEX).
void rayDepth(const RayDepthParams& p, const float* depth, float* ray_depth);

// cl/block_planes.cl: the blocks' summaries (cl/params.h, SSAO_PLANE_*), planar; per column of
// each row of blocks, then per block.
void planeColumns(const BlockPlanesParams& p, const float* ray_depth, const glm::vec3* normals,
                  float* columns);
void blockPlanes(const BlockPlanesParams& p, const float* ray_depth, const glm::vec3* normals,
                 const float* columns, float* planes);

// cl/open_blocks.cl: 1 for each block where no ray of p.rays can be blocked, else 0; then
// the ray tiles: the surface tiles (surfaceTiles) less those within open blocks.
void openBlocks(const OpenBlocksParams& p, const float* planes, float* open);
void rayTiles(const OpenBlocksParams& p, const float* surface_tiles, const float* open,
              float* ray_tiles);

// cl/raycast.cl. ray_depth: rayDepth of the depth. tiles: the tiles to sample, surfaceTiles of
// the depth or rayTiles: a surface pixel of another tile gets the open AO (tone[0]) without
// sampling, sky 1. widths: occluderWidths of the depth, read when p.thin_width_scale > 0 (else
// may be null).
void raycast(const RaycastParams& p, const RaycastTables& tables, const float* ray_depth,
             const glm::vec3* normals, const float* tiles, const float* widths, float* ao);

// cl/gtao.cl. ray_depth and tiles as for raycast.
void gtao(const GtaoParams& p, const GtaoTables& tables, const float* ray_depth,
          const glm::vec3* normals, const float* tiles, float* ao);

// cl/raycast.cl built with DETAIL_PATH: multiplies ao in place by the detail shadowing (not in
// tiles of sky).
void detail(const DetailParams& p, const DetailTables& tables, const float* ray_depth,
            const glm::vec3* normals, const float* tiles, const float* widths, float* ao);

// cl/blur_tiles.cl: 1 for each tile of ao with a value below 1 - p.open_tolerance (NaN included);
// then the tiles one blur pass blurs: the surface tiles with a shaded tile within p's reach.
void shadedTiles(const ShadedTilesParams& p, const float* ao, float* shaded);
void blurTiles(const BlurTilesParams& p, const float* surface_tiles, const float* shaded,
               float* blur_tiles);

// cl/blur.cl: one 1-D pass. ray_depth and tiles as for raycast: a tile of sky keeps its AO.
void blur(const BlurParams& p, const float* ao_in, const float* ray_depth, const glm::vec3* normals,
          const float* tiles, float* ao_out);

// cl/resample.cl. normals may be null (half_normals is then left as it is).
void downsample(const ResampleParams& p, const float* depth, const glm::vec3* normals,
                float* half_depth, glm::vec3* half_normals);
void upsample(const ResampleParams& p, const float* half_ao, const float* half_depth,
              const float* depth, float* ao);

// cl/depth.cl: hardware depth to planar view depth.
void linearizeDepth(const LinearizeDepthParams& p, const float* raw, float* depth);

// cl/terrain.cl: the terrain at half resolution (point samples).
void terrainDownsample(const ResampleParams& p, const float* terrain, float* half_terrain);

// cl/terrain.cl: one 1-D pass of the terrain blur.
void terrainBlur(const TerrainBlurParams& p, const float* in, float* out);

// cl/terrain_ao.cl: the AO blur along the terrain, its half-resolution images, one 1-D pass at
// half resolution (the vertical one writes the change from ao_base), and the change added to
// the AO.
void terrainAoDown(const TerrainAoParams& p, const float* depth, const float* terrain,
                   const float* ao, float* half_geometry, float* half_ao);
void terrainAoBlur(const TerrainAoParams& p, const float* geometry, const float* ao_in,
                   const float* ao_base, float* out);
void terrainAoUp(const TerrainAoParams& p, const float* depth, const float* terrain,
                 const float* half_change, const float* ao_in, float* ao_out);

// cl/terrain.cl. normals may be null.
void combineTerrain(const CombineTerrainParams& p, const float* depth, const float* terrain,
                    const float* terrain_smooth, float* combined, glm::vec3* normals);

}  // namespace ssao::reference
