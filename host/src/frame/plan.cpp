#include "frame/plan.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "ssao/error.hpp"

namespace ssao {
namespace {

// Upsample: half-resolution samples within this relative depth of the pixel's are blended.
constexpr float kUpsampleDepthTolerance = 0.05f;

// The blur's weight on the change of the normal along the pass (cl/blur.cl): full up to a
// change of kBlurNormalTolerance in the normal's component, none from one more. Sharper or
// earlier cut-offs gained little more over data/ and made the stairs flicker beyond the
// stability suite's thresholds (docs/ACCURACY.md, fine detail).
constexpr float kBlurNormalTolerance = 0.6f;

// Double depth: the terrain blur (cl/terrain.cl), at half resolution, reaches kTerrainBlurSpan
// AO radii each side along the surface with kTerrainBlurTaps taps (h then v); a tap
// farther from the centre than kTerrainBlurContinuity times its span lies on another surface.
// The span was chosen on the terrain scenes (tests/test_double_depth.cpp): wider spans round off
// more of a coarse mesh's facets but flatten valleys and contact with it, and darken the terrain
// next to silhouettes (docs/ACCURACY.md, double depth on coarse terrain). An object must be in
// front of the terrain by kTerrainEpsilon (relative) to keep its own depth.
constexpr int kTerrainBlurTaps = 8;
constexpr float kTerrainBlurSpan = 0.25f;
constexpr float kTerrainBlurContinuity = 2.5f;
constexpr float kTerrainEpsilon = 1e-3f;
// Then the AO is blurred along the terrain over one AO radius (the fixed taps of
// cl/terrain_ao.h each side, reaching two radii); an object within reach shortens that to
// kTerrainAoObjectScale times its distance (cl/terrain_ao.cl, ssao_terrain_ao_blur). Both chosen
// on the terrain scenes: a wider blur brings the valley's RMSE further down but adds false
// occlusion on its open slopes and loses contact occlusion around objects, and a larger scale
// loses more of that contact.
constexpr float kTerrainAoObjectScale = 0.25f;

// The blur leaves tiles whose taps all read AO 1 unblurred (cl/blur_tiles.cl): exactly so for
// the ray casting, whose AO is a count of rays. SSM_GTAO's open surfaces come out short of 1 by
// up to about 1e-4 (its polynomial acos, cl/horizon.h: 6.8e-5 rad a call), so for it a tile
// within kHorizonOpenTolerance of 1 counts as open, and its AO differs from the blurred one by
// less than that.
constexpr float kHorizonOpenTolerance = 1e-4f;

// The first look (RayMarch::first_look) samples a tile fully when its look rays, or those of a
// tile within kFirstLookReachX tiles across and kFirstLookReachY up or down (64 and 16 pixels),
// found one blocked. Over data/ one tile up and down (4 pixels) lost HQ 0.0006 of MAE_open on
// fine_gears, two 0.00052, four 0.00032 (its truth slightly occluded next to small occluders,
// which a single look ray a pixel misses); four cost the Default frame about 4 ms of the 10 the
// look saves.
constexpr int kFirstLookReachX = 1, kFirstLookReachY = 4;

struct Planner {
  FramePlan& plan;
  void add(const char* name, Operation op) { plan.render.push_back({name, std::move(op)}); }
};

// The hemisphere of the ray casting and of GTAO: the settings' Radius fields (the detail
// path's, copied there, for its rays).
HemisphereParams hemisphereParams(const SSAOSettings& st) {
  return {st.Radius, st.DepthRange, st.RadiusExpandStart, st.RadiusExpandCoef};
}

}  // namespace

FramePlan planFrame(const FrameInput& frame, const SSAOSettings& settings, const ConfigVars& vars,
                    int width, int height) {
  const FrameInputs inputs{frame.depth != nullptr, frame.normals != nullptr,
                           frame.terrain_depth != nullptr};
  return planFrame(frame, inputs, settings, vars, width, height);
}

FramePlan planFrame(const FrameInput& frame, const FrameInputs& inputs,
                    const SSAOSettings& settings, const ConfigVars& user_vars, int width,
                    int height) {
  if (frame.width != width || frame.height != height)
    throw Error("frame is " + std::to_string(frame.width) + "x" + std::to_string(frame.height) +
                " but the effect was made for " + std::to_string(width) + "x" +
                std::to_string(height));
  if (!inputs.depth) throw Error("frame has no depth buffer");
  if (!(frame.sky_depth > 0.0f)) throw Error("sky depth threshold must be > 0");
  validate(settings);
  // The variables resolved once (r_ssao_quality's row, ssao/vars.hpp): all below reads these.
  const ConfigVars vars = resolved(user_vars);
  if (vars.r_double_depth_ssao && !inputs.terrain)
    throw Error("r_double_depth_ssao needs a terrain depth buffer (--terrain-depth CH)");
  const Method& method = methodFor(vars.r_ssao_method);
  const bool horizon = method.algorithm == Algorithm::Horizon;
  const RayMarch rays = rayMarchFor(vars);
  const HorizonSearch search = horizonSearchFor(vars);
  if (horizon)
    validate(search);
  else
    validate(rays);
  const bool detail = usesDetailPath(vars, settings);
  const RayMarch detail_rays = detailRayMarchFor(vars);
  if (detail) validate(detail_rays);

  FramePlan plan;
  plan.off = vars.r_ssao_quality == kQualityOff;
  plan.full = screenParams(frame.camera, width, height, frame.sky_depth);
  plan.half = halfScreen(plan.full);
  plan.blur_open_tolerance = horizon ? kHorizonOpenTolerance : 0.0f;
  if (plan.off) return plan;
  Planner p{plan};
  if (frame.depth_encoding != DepthEncoding::Linear) {
    const Camera& c = frame.camera;
    if (!(c.near_clip > 0.0f && c.near_clip < c.far_clip && std::isfinite(c.far_clip)))
      throw Error("hardware depth needs the camera's near and far planes, 0 < near < far");
    plan.depth_input = Image::DepthIn;
    p.add("linearize_depth",
          LinearizeDepthOp{linearizeDepthParams(plan.full, c, frame.depth_encoding), Image::DepthIn,
                           Image::Depth});
  }
  const bool has_normals = inputs.normals;
  plan.upload_normals = has_normals;
  const Image normals_in = has_normals ? Image::NormalsIn : Image::None;

  // r_double_depth_ssao: the terrain blurred at half resolution, the rest laid over it.
  if (vars.r_double_depth_ssao) {
    plan.upload_terrain = true;
    p.add("terrain_downsample", TerrainDownsampleOp{resampleParams(plan.full, false),
                                                    Image::Terrain, Image::HalfTerrain});
    p.add("terrain_blur_h", TerrainBlurOp{terrainBlurParams(plan.full, settings.Radius, true),
                                          Image::HalfTerrain, Image::TerrainScratch});
    p.add("terrain_blur_v", TerrainBlurOp{terrainBlurParams(plan.full, settings.Radius, false),
                                          Image::TerrainScratch, Image::TerrainSmooth});
    p.add("terrain_combine",
          CombineTerrainOp{combineTerrainParams(plan.full, has_normals), Image::Depth,
                           Image::Terrain, Image::TerrainSmooth, Image::Combined, normals_in});
    plan.full_depth = Image::Combined;
    const TerrainAoParams h = terrainAoParams(plan.full, settings.Radius, true);
    const TerrainAoParams v = terrainAoParams(plan.full, settings.Radius, false);
    plan.finish = {
        {"terrain_ao_down", TerrainAoDownOp{h, Image::Depth, Image::Terrain, Image::Ao,
                                            Image::TerrainGeometry, Image::TerrainAo}},
        {"terrain_ao_blur_h", TerrainAoBlurOp{h, Image::TerrainGeometry, Image::TerrainAo,
                                              Image::TerrainAo, Image::TerrainAoScratch}},
        {"terrain_ao_blur_v", TerrainAoBlurOp{v, Image::TerrainGeometry, Image::TerrainAoScratch,
                                              Image::TerrainAo, Image::TerrainAoChange}},
        {"terrain_ao_up", TerrainAoUpOp{h, Image::Depth, Image::Terrain, Image::TerrainAoChange,
                                        Image::Ao, Image::AoScratch}}};
    plan.output = Image::AoScratch;
  }

  // r_half_scale_ssao: the SSAO passes at half resolution.
  ScreenParams work = plan.full;
  Image depth = plan.full_depth, work_normals_in = normals_in, normals = Image::Normals;
  plan.half_scale = vars.r_half_scale_ssao != 0;
  if (plan.half_scale) {
    work = plan.half;
    p.add("downsample", DownsampleOp{resampleParams(plan.full, has_normals), plan.full_depth,
                                     normals_in, Image::HalfDepth, Image::HalfNormalsIn});
    depth = Image::HalfDepth;
    work_normals_in = has_normals ? Image::HalfNormalsIn : Image::None;
    normals = Image::HalfNormals;
    plan.ao = Image::HalfAo;
    plan.scratch = Image::HalfAoScratch;
  }
  plan.depth = depth;
  plan.normals = normals;

  const Image tiles = plan.tiles;
  p.add("tiles", SurfaceTilesOp{surfaceTilesParams(work), depth, tiles});
  p.add("normals", NormalsOp{normalsParams(work, has_normals, normalsToView(frame)), depth,
                             work_normals_in, tiles, normals});
  // The thin-occluder test's widths, where the rays (base or detail) use it.
  const bool thin =
      !horizon && (rays.thin_width_scale > 0.0f || (detail && detail_rays.thin_width_scale > 0.0f));
  const Image widths = !thin             ? Image::None
                       : plan.half_scale ? Image::HalfOccluderWidths
                                         : Image::OccluderWidths;
  if (thin) p.add("widths", OccluderWidthOp{{work}, depth, widths});
  auto widthsFor = [&](const RayMarch& m) {
    return m.thin_width_scale > 0.0f ? widths : Image::None;
  };
  // The sampling's depth: +infinity for sky and on a border around it (cl/ray_depth.cl).
  const Image ray_depth = plan.ray_depth = plan.half_scale ? Image::HalfRayDepth : Image::RayDepth;
  p.add("ray_depth", RayDepthOp{{work}, depth, ray_depth});
  // Where no ray can be blocked, the ray casting gives the open AO without sampling
  // (cl/open_blocks.cl); the bound is for perspective cameras.
  const bool open_blocks = !horizon && !work.ortho;
  const BlockPlanesParams blocks = blockPlanesParams(work);
  if (open_blocks) {
    p.add("plane_columns", PlaneColumnsOp{blocks, ray_depth, normals, Image::PlaneColumns});
    p.add("block_planes",
          BlockPlanesOp{blocks, ray_depth, normals, Image::PlaneColumns, Image::BlockPlanes});
  }
  // The tiles a ray casting samples: the surface tiles, less the open blocks' for its rays.
  auto rayTilesFor = [&](const char* open_name, const char* tiles_name, const RaycastParams& rays,
                         Image open, Image ray_tiles) {
    if (!open_blocks) return tiles;
    const OpenBlocksParams params{rays, blocks.blocks_x, blocks.blocks_y};
    p.add(open_name, OpenBlocksOp{params, Image::BlockPlanes, open});
    p.add(tiles_name, RayTilesOp{params, tiles, open, ray_tiles});
    return ray_tiles;
  };
  // The first look (RayMarch::first_look): one ray a pixel over the ray tiles, into the scratch
  // image (unused until the blur), with neutral tones (1 exactly where it found nothing); then
  // the ray casting samples only the ray tiles with a shaded tile of the look within reach
  // (kFirstLookReachX, _Y). Elsewhere its pixels get what open rays give: a tile where none of
  // its 256 look rays, nor its neighbours', was blocked holds little occlusion
  // (docs/PERFORMANCE.md, first look). `one`: the pass's march with one ray (oneRay), `look`
  // the pass's parameters for it.
  struct LookNames {
    const char *look, *shaded, *sample;
  };
  auto oneRay = [](RayMarch m) {
    m.ray_count = 1;
    m.first_look = false;
    return m;
  };
  auto firstLook = [&](const LookNames& names, const RayMarch& one, const RaycastParams& look,
                       Image ray_tiles, Image look_tiles) {
    SSAOSettings neutral = settings;
    neutral.Brightness = neutral.Contrast = 1.0f;
    p.add(names.look, RaycastOp{look, raycastTables(neutral, one), ray_depth, normals, ray_tiles,
                                widthsFor(one), plan.scratch});
    const SurfaceTilesParams tiles_params = surfaceTilesParams(work);
    p.add(names.shaded, ShadedTilesOp{{tiles_params, 0.0f}, plan.scratch, Image::ShadedTiles});
    p.add(names.sample, BlurTilesOp{{tiles_params, kFirstLookReachX, kFirstLookReachY},
                                    ray_tiles,
                                    Image::ShadedTiles,
                                    look_tiles});
    return look_tiles;
  };
  if (horizon)
    p.add("gtao", GtaoOp{gtaoParams(work, settings, search, vars.r_optimized_ssao != 0, frame.seed),
                         gtaoTables(settings, search), ray_depth, normals, tiles, plan.ao});
  else {
    const RaycastParams params = raycastParams(work, settings, rays, frame.seed);
    Image ray_tiles =
        rayTilesFor("open_blocks", "ray_tiles", params, Image::OpenBlocks, Image::RayTiles);
    if (rays.first_look) {
      const RayMarch one = oneRay(rays);
      ray_tiles =
          firstLook({"look", "look_tiles", "sample_tiles"}, one,
                    raycastParams(work, settings, one, frame.seed), ray_tiles, Image::LookTiles);
    }
    p.add("raycast", RaycastOp{params, raycastTables(settings, rays), ray_depth, normals, ray_tiles,
                               widthsFor(rays), plan.ao});
  }
  if (detail) {
    const DetailParams params = detailParams(work, settings, detail_rays, frame.seed);
    Image ray_tiles = rayTilesFor("detail_open_blocks", "detail_ray_tiles", params.rays,
                                  Image::DetailOpenBlocks, Image::DetailRayTiles);
    if (detail_rays.first_look) {
      const RayMarch one = oneRay(detail_rays);
      ray_tiles = firstLook({"detail_look", "detail_look_tiles", "detail_sample_tiles"}, one,
                            detailParams(work, settings, one, frame.seed).rays, ray_tiles,
                            Image::DetailLookTiles);
    }
    p.add("detail", DetailOp{params, detailTables(detail_rays), ray_depth, normals, ray_tiles,
                             widthsFor(detail_rays), plan.ao});
  }
  return plan;
}

std::vector<Pass> planBlur(const FramePlan& plan, const SSAOSettings& settings, int pass_count) {
  std::vector<Pass> passes;
  if (plan.off) return passes;
  const ScreenParams& work = plan.half_scale ? plan.half : plan.full;
  // Each pass blurs the tiles with an AO below 1 within its reach (cl/blur_tiles.cl).
  auto blur = [&](const char* name, bool horizontal, Image in, Image out) {
    const BlurParams params = blurParams(work, settings, horizontal);
    const BlurTilesParams tiles = blurTilesParams(params);
    passes.push_back(
        {"shaded_tiles",
         ShadedTilesOp{{tiles.tiles, plan.blur_open_tolerance}, in, Image::ShadedTiles}});
    passes.push_back(
        {"blur_tiles", BlurTilesOp{tiles, plan.tiles, Image::ShadedTiles, Image::BlurTiles}});
    passes.push_back(
        {name, BlurOp{params, in, plan.ray_depth, plan.normals, Image::BlurTiles, out}});
  };
  for (int pass = 0; pass < pass_count; ++pass) {
    blur("blur_h", true, plan.ao, plan.scratch);
    blur("blur_v", false, plan.scratch, plan.ao);
  }
  if (plan.half_scale)
    passes.push_back({"upsample", UpsampleOp{resampleParams(plan.full, false), plan.ao, plan.depth,
                                             plan.full_depth, Image::Ao}});
  passes.insert(passes.end(), plan.finish.begin(), plan.finish.end());
  return passes;
}

ImageSizes imageSizes(const FramePlan& plan) {
  const SurfaceTilesParams tiles = surfaceTilesParams(plan.full);
  const BlockPlanesParams blocks = blockPlanesParams(plan.full);
  auto area = [](int width, int height) { return static_cast<size_t>(width) * height; };
  return {area(plan.full.width, plan.full.height),
          area(plan.half.width, plan.half.height),
          area(tiles.tiles_x, tiles.tiles_y),
          SSAO_RAY_DEPTH_COUNT(plan.full.width, plan.full.height),
          SSAO_RAY_DEPTH_COUNT(plan.half.width, plan.half.height),
          area(blocks.blocks_x, blocks.blocks_y),
          area(plan.full.width, blocks.blocks_y)};
}

ScreenParams screenParams(const Camera& camera, int width, int height, float sky_depth) {
  const glm::vec2 scale = screenScale(camera, width, height);
  return {width,
          height,
          scale.x,
          scale.y,
          camera.projection == Camera::Projection::Orthographic ? 1 : 0,
          sky_depth};
}

ScreenParams halfScreen(const ScreenParams& full) {
  ScreenParams half = full;
  half.width = (full.width + 1) / 2;
  half.height = (full.height + 1) / 2;
  return half;
}

SurfaceTilesParams surfaceTilesParams(const ScreenParams& screen) {
  return {screen, ssao_tile_count(screen.width, SSAO_TILE_WIDTH),
          ssao_tile_count(screen.height, SSAO_TILE_HEIGHT)};
}

BlurTilesParams blurTilesParams(const BlurParams& blur) {
  const int taps = blur.taps;
  return {surfaceTilesParams(blur.screen),
          blur.horizontal ? ssao_tile_count(taps, SSAO_TILE_WIDTH) : 0,
          blur.horizontal ? 0 : ssao_tile_count(taps, SSAO_TILE_HEIGHT)};
}

BlockPlanesParams blockPlanesParams(const ScreenParams& screen) {
  return {screen, ssao_tile_count(screen.width, SSAO_PLANE_BLOCK),
          ssao_tile_count(screen.height, SSAO_PLANE_BLOCK)};
}

NormalsParams normalsParams(const ScreenParams& screen, bool has_input, const glm::mat3& to_view) {
  NormalsParams p{};
  p.screen = screen;
  p.has_input = has_input ? 1 : 0;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) p.to_view[3 * r + c] = to_view[c][r];
  return p;
}

RaycastParams raycastParams(const ScreenParams& screen, const SSAOSettings& st,
                            const RayMarch& march, unsigned int seed) {
  return {screen,
          hemisphereParams(st),
          march.thickness_scale,
          march.normal_bias,
          march.depth_epsilon,
          seed,
          march.ray_count,
          march.step_count,
          march.tiled ? 1 : 0,
          march.thin_width_scale,
          march.near_step_count,
          march.near_reach};
}

RaycastTables raycastTables(const SSAOSettings& st, const RayMarch& march) {
  return {cosineDirections(march.ray_count),
          toneTable(march.ray_count, st.Brightness, st.Contrast)};
}

DetailParams detailParams(const ScreenParams& screen, const SSAOSettings& st, const RayMarch& march,
                          unsigned int seed) {
  // A seed of its own, so the detail rays are not rotated like the base pass's.
  SSAOSettings detail = st;
  detail.Radius = st.DetailRadius;
  detail.DepthRange = st.DetailDepthRange;
  detail.RadiusExpandStart = st.DetailRadiusExpandStart;
  detail.RadiusExpandCoef = st.DetailRadiusExpandCoef;
  return {raycastParams(screen, detail, march, seed ^ 0x9e3779b9u), st.DetailStrength,
          st.DetailFadeOut};
}

DetailTables detailTables(const RayMarch& march) {
  return {cosineDirections(march.ray_count)};
}

GtaoParams gtaoParams(const ScreenParams& screen, const SSAOSettings& st,
                      const HorizonSearch& search, bool tiled, unsigned int seed) {
  return {
      screen, hemisphereParams(st), search.falloff,    search.thin_occluder, search.depth_epsilon,
      seed,   search.slice_count,   search.step_count, tiled ? 1 : 0};
}

GtaoTables gtaoTables(const SSAOSettings& st, const HorizonSearch& search) {
  return {sliceRotations(search.slice_count),
          toneTable(kGtaoToneSteps, st.Brightness, st.Contrast)};
}

BlurParams blurParams(const ScreenParams& screen, const SSAOSettings& st, bool horizontal) {
  static_assert(kMaxBlurTapCount == SSAO_MAX_BLUR_TAPS);
  BlurParams p{screen,
               horizontal ? 1 : 0,
               st.BlurStrength,
               st.BlurDepthSensitivity,
               kBlurNormalTolerance,
               st.BlurTapCount,
               {}};
  const std::vector<float> spatial = blurSpatialWeights(st.BlurTapCount);
  std::copy(spatial.begin(), spatial.end(), p.spatial);
  return p;
}

LinearizeDepthParams linearizeDepthParams(const ScreenParams& screen, const Camera& camera,
                                          DepthEncoding encoding) {
  return {screen, camera.near_clip, camera.far_clip, encoding == DepthEncoding::ReversedZ ? 1 : 0};
}

ResampleParams resampleParams(const ScreenParams& full, bool has_normals) {
  const ScreenParams half = halfScreen(full);
  return {full, half.width, half.height, has_normals ? 1 : 0, kUpsampleDepthTolerance};
}

TerrainBlurParams terrainBlurParams(const ScreenParams& full, float radius, bool horizontal) {
  return {halfScreen(full), horizontal ? 1 : 0, radius * kTerrainBlurSpan, kTerrainBlurContinuity,
          kTerrainBlurTaps};
}

CombineTerrainParams combineTerrainParams(const ScreenParams& full, bool has_normals) {
  const ScreenParams half = halfScreen(full);
  return {full, half.width, half.height, kTerrainEpsilon, has_normals ? 1 : 0};
}

TerrainAoParams terrainAoParams(const ScreenParams& full, float radius, bool horizontal) {
  const ScreenParams half = halfScreen(full);
  return {
      full,           half.width, half.height, horizontal ? 1 : 0, radius, kTerrainAoObjectScale,
      kTerrainEpsilon};
}

glm::mat3 normalsToView(const FrameInput& frame) {
  return frame.normal_space == NormalSpace::World ? worldToCameraRotation(frame.camera)
                                                  : glm::mat3(1.0f);
}

}  // namespace ssao
