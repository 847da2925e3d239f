// r_double_depth_ssao on the terrain scenes (data/scenes/terrain_*.json, coarse_terrain.json),
// against the ground truth of the smooth terrain the coarse mesh stands for. Each scene pins one
// failure of a smoothing that removes more than the facets: contact with objects resting on the
// terrain, valleys, silhouettes against the sky, a grazing view. Each is also rendered with its
// terrain meshed as finely as the truth: what the effect reaches without facets (the best any
// smoothing could do), and where double depth must do no harm.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "scene_frame.hpp"
#include "ssao/compare.hpp"

namespace ssao::testing {
namespace {

// The tests' size: the scenes' own, so that the half-resolution terrain blur sees the terrain
// at 320 x 180; 128 samples per pixel keep the ground truth's noise (common to every
// candidate) below the differences measured. About 20 s for the six scenes.
constexpr int kWidth = 640, kHeight = 360, kSpp = 128;

// Error against the ground truth over a set of pixels; open: the truth above
// CompareOptions::open_above, where any darkening is false occlusion.
struct Errors {
  double rmse = 0, mae_open = 0, bias = 0;
  size_t n = 0, n_open = 0;
};

Errors errors(const SceneRender& r, const std::vector<float>& ao,
              const std::vector<uint8_t>& mask) {
  const float open_above = CompareOptions{}.open_above;
  Errors e;
  double se = 0, open = 0;
  for (size_t i = 0; i < mask.size(); ++i) {
    if (!mask[i]) continue;
    const double d = ao[i] - r.ao[i];
    se += d * d, e.bias += d, ++e.n;
    if (r.ao[i] > open_above) open += std::fabs(d), ++e.n_open;
  }
  e.rmse = std::sqrt(se / std::max<size_t>(e.n, 1));
  e.bias /= std::max<size_t>(e.n, 1);
  e.mae_open = open / std::max<size_t>(e.n_open, 1);
  return e;
}

// The interior pixels (CompareOptions' silhouettes apart) that show the terrain, and the rest
// (objects laid over it).
struct Masks {
  std::vector<uint8_t> terrain, objects;
};

Masks masks(const SceneRender& r) {
  const auto sil = silhouetteMask(r.width, r.height, r.depth);
  Masks m{std::vector<uint8_t>(r.depth.size()), std::vector<uint8_t>(r.depth.size())};
  for (size_t i = 0; i < r.depth.size(); ++i) {
    if (isSky(r.depth[i]) || sil[i]) continue;
    const bool on_terrain = !isSky(r.terrain_depth[i]) && r.depth[i] >= r.terrain_depth[i] * 0.999f;
    (on_terrain ? m.terrain : m.objects)[i] = 1;
  }
  return m;
}

// Neutral settings with Radius = the scene's AO distance and one blur pass (ray noise down, so
// what remains is the geometry's error), double depth off and on, and no AO at all.
// Double depth is measured against the rays alone (r_ssao_first_look off on both sides, so
// that its figures are the terrain treatment's, not the sampling's); terrain_look: double depth
// on with the first look, the presets' own sampling.
struct SceneFigures {
  Errors terrain_off, terrain_on, terrain_none, objects_off, objects_on, terrain_look;
};

SceneFigures sceneFigures(const std::string& name, bool smooth_terrain) {
  const SceneFrame& s = sceneFrame(name, kWidth, kHeight, kSpp, smooth_terrain);
  const SceneRender& r = s.render;
  const Masks m = masks(r);
  SSAOSettings settings = neutralSSAOSettings(r.ao_distance);
  settings.BlurPassCount = 1;
  ConfigVars rays, dd, dd_look;
  rays.r_ssao_first_look = 0;
  dd.r_double_depth_ssao = dd_look.r_double_depth_ssao = 1;
  dd.r_ssao_first_look = 0;
  const auto off = runEffect(s.input(true), settings, rays);
  const auto on = runEffect(s.input(true), settings, dd);
  const auto look = runEffect(s.input(true), settings, dd_look);
  const std::vector<float> none(r.depth.size(), 1.0f);
  const SceneFigures f = {errors(r, off, m.terrain),  errors(r, on, m.terrain),
                          errors(r, none, m.terrain), errors(r, off, m.objects),
                          errors(r, on, m.objects),   errors(r, look, m.terrain)};
  std::printf(
      "%-18s %-6s terrain (n=%zu, open %zu): RMSE off %.5f on %.5f none %.5f | MAE_open off %.5f "
      "on %.5f | bias off %+.4f on %+.4f | objects (n=%zu): RMSE off %.5f on %.5f | first look: "
      "RMSE %.5f MAE_open %.5f\n",
      name.c_str(), smooth_terrain ? "smooth" : "coarse", f.terrain_on.n, f.terrain_on.n_open,
      f.terrain_off.rmse, f.terrain_on.rmse, f.terrain_none.rmse, f.terrain_off.mae_open,
      f.terrain_on.mae_open, f.terrain_off.bias, f.terrain_on.bias, f.objects_on.n,
      f.objects_off.rmse, f.objects_on.rmse, f.terrain_look.rmse, f.terrain_look.mae_open);
  return f;
}

// The targets on terrain pixels: (a) RMSE below double depth off, (b) RMSE at most 0.8x
// that of no AO, (c) MAE_open at most 0.8x double depth off; and objects not worse. Each scene
// holds the targets met today; the others are reported by the figures printed above and in
// docs/ACCURACY.md (double depth on coarse terrain). Everywhere, double depth adds no false
// occlusion on open terrain and does not make the objects worse.
struct TerrainCase {
  const char* scene;
  bool rmse_below_off, rmse_vs_no_ao, open_vs_off;
};

class TerrainScene : public ::testing::TestWithParam<TerrainCase> {};

TEST_P(TerrainScene, DoubleDepthStandsForTheSmoothTerrain) {
  const TerrainCase& c = GetParam();
  const SceneFigures f = sceneFigures(c.scene, false);
  ASSERT_GT(f.terrain_on.n, 5000u);
  ASSERT_GT(f.terrain_on.n_open, 500u);
  EXPECT_LE(f.terrain_on.mae_open, f.terrain_off.mae_open);
  if (f.objects_on.n > 0) {
    EXPECT_LE(f.objects_on.rmse, f.objects_off.rmse);
  }
  if (c.rmse_below_off) {
    EXPECT_LT(f.terrain_on.rmse, f.terrain_off.rmse);
  }
  if (c.rmse_vs_no_ao) {
    EXPECT_LE(f.terrain_on.rmse, 0.8 * f.terrain_none.rmse);
  }
  if (c.open_vs_off) {
    EXPECT_LE(f.terrain_on.mae_open, 0.8 * f.terrain_off.mae_open);
  }
  // The first look keeps double depth's error within the margins of a sampling change: RMSE at
  // most 2 % higher, MAE_open at most 0.0005 (it was lower on every scene when measured).
  EXPECT_LE(f.terrain_look.rmse, 1.02 * f.terrain_on.rmse);
  EXPECT_LE(f.terrain_look.mae_open, f.terrain_on.mae_open + 0.0005);
}

// On the same scene without facets, double depth may cost at most this fraction of the
// terrain's RMSE (measured: 1.12 on terrain_rocks, the most; a ledge raised along silhouettes
// once cost the grazing view 1.6).
constexpr double kSmoothTerrainCost = 1.15;

TEST_P(TerrainScene, DoubleDepthKeepsASmoothTerrain) {
  const SceneFigures f = sceneFigures(GetParam().scene, true);
  ASSERT_GT(f.terrain_on.n, 5000u);
  EXPECT_LE(f.terrain_on.rmse, kSmoothTerrainCost * f.terrain_off.rmse);
}

// Measured (640 x 360, 128 spp), terrain RMSE off -> on (no AO; without facets, off), MAE_open
// off -> on:
//   coarse_terrain     0.0285 -> 0.0162 (0.0139; 0.0108), 0.00951 -> 0.00660
//   terrain_rocks      0.0292 -> 0.0275 (0.0395; 0.0136), 0.00413 -> 0.00349
//   terrain_resting    0.0392 -> 0.0380 (0.0677; 0.0263), 0.00355 -> 0.00266
//   terrain_valley     0.0273 -> 0.0176 (0.0204; 0.0148), 0.00323 -> 0.00287
//   terrain_silhouette 0.0181 -> 0.0118 (0.0123; 0.0104), 0.00425 -> 0.00336
//   terrain_grazing    0.0080 -> 0.0050 (0.0048; 0.0048), 0.00326 -> 0.00235
// Without facets the effect itself misses 0.8x no AO on terrain_silhouette and terrain_grazing.
INSTANTIATE_TEST_SUITE_P(DoubleDepth, TerrainScene,
                         ::testing::Values(TerrainCase{"coarse_terrain", true, false, true},
                                           TerrainCase{"terrain_rocks", true, true, false},
                                           TerrainCase{"terrain_resting", true, true, true},
                                           TerrainCase{"terrain_valley", true, false, false},
                                           TerrainCase{"terrain_silhouette", true, false, true},
                                           TerrainCase{"terrain_grazing", true, false, true}),
                         [](const auto& info) { return std::string(info.param.scene); });

}  // namespace
}  // namespace ssao::testing
