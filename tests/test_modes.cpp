// The spec's modes through the whole effect: every combination of method, half scale,
// optimized randomization and double depth against the C++ reference, and each mode on the
// ground-truth scene it is for (data/scenes, ray traced by the scene renderer; double depth on
// the terrain scenes: test_double_depth.cpp).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "analytic_scene.hpp"
#include "frame/params.hpp"  // cl/params.h: the tiles' size
#include "scene_frame.hpp"
#include "ssao/compare.hpp"

namespace ssao::testing {
namespace {

struct Mode {
  int method, half, optimized, double_depth;
};

ConfigVars varsFor(const Mode& m) {
  ConfigVars v;
  v.r_ssao_method = m.method;
  v.r_half_scale_ssao = m.half;
  v.r_optimized_ssao = m.optimized;
  v.r_double_depth_ssao = m.double_depth;
  return v;
}

std::string modeName(const Mode& m) {
  return std::string(methodFor(m.method).spec_name) + (m.half ? "_Half" : "") +
         (m.optimized ? "_Optimized" : "") + (m.double_depth ? "_DoubleDepth" : "");
}

std::vector<Mode> allModes() {
  std::vector<Mode> modes;
  for (const Method& method : methods())
    for (int half : {0, 1})
      for (int optimized : {0, 1})
        for (int dd : {0, 1}) modes.push_back({method.id, half, optimized, dd});
  return modes;
}

class EveryMode : public ::testing::TestWithParam<Mode> {};

// Odd size on purpose (161 x 91: odd half-resolution buffers too).
TEST_P(EveryMode, OpenCLAgreesWithTheReference) {
  const SceneFrame& s = sceneFrame("terrain_rocks", 161, 91, 4);
  const FrameInput frame = s.input(/*with_terrain=*/true);
  const ConfigVars vars = varsFor(GetParam());
  const SSAOSettings& settings = settingsFor(vars);
  const auto got = runEffect(frame, settings, vars);
  const auto want = runEffect(frame, settings, vars, /*reference=*/true);
  double mean_abs = 0;
  for (size_t i = 0; i < got.size(); ++i) {
    ASSERT_TRUE(got[i] >= 0.0f && got[i] <= 1.0f) << i;
    if (isSky(s.render.depth[i])) {
      ASSERT_EQ(got[i], 1.0f) << i;
    }
    mean_abs += std::fabs(got[i] - want[i]) / got.size();
  }
  // Both run the same passes; a few rays flip on float rounding (up to 0.2 % of the pixels by one
  // ray, see test_kernels.cpp), a half-resolution flip covers four pixels, and the blur spreads
  // each over its taps: 5e-3 bounds the mean of that.
  EXPECT_LT(mean_abs, 5e-3);
}

INSTANTIATE_TEST_SUITE_P(Modes, EveryMode, ::testing::ValuesIn(allModes()),
                         [](const auto& info) { return modeName(info.param); });

TEST(HalfScale, TinyAndOddSizes) {
  for (const auto& [w, h] :
       {std::pair{1, 1}, std::pair{2, 1}, std::pair{1, 2}, std::pair{3, 3}, std::pair{5, 2}}) {
    GBuffer g;
    g.width = w;
    g.height = h;
    g.depth.resize(w * h);
    for (int i = 0; i < w * h; ++i) g.depth[i] = 2.0f + 0.1f * i;
    ConfigVars vars;
    vars.r_half_scale_ssao = 1;
    for (bool reference : {false, true}) {
      const auto ao = runEffect(g.view(Camera{}), kDefaultSSAOSettings, vars, reference);
      ASSERT_EQ(ao.size(), g.depth.size());
      for (float v : ao) EXPECT_TRUE(v >= 0.0f && v <= 1.0f) << w << "x" << h;
    }
  }
}

// Pixels within `radius` pixels of a silhouette (depth jump > 5 %).
std::vector<uint8_t> edgeBand(const SceneRender& r, int radius) {
  const auto sil = silhouetteMask(r.width, r.height, r.depth);
  std::vector<uint8_t> band(sil.size(), 0);
  for (int y = 0; y < r.height; ++y)
    for (int x = 0; x < r.width; ++x) {
      if (!sil[y * r.width + x]) continue;
      for (int dy = -radius; dy <= radius; ++dy)
        for (int dx = -radius; dx <= radius; ++dx) {
          const int xx = x + dx, yy = y + dy;
          if (xx >= 0 && xx < r.width && yy >= 0 && yy < r.height) band[yy * r.width + xx] = 1;
        }
    }
  return band;
}

// Half scale against full resolution, both with the Default settings (blurred), around depth
// edges (where half-resolution SSAO grows white or dark rims) and column by column (where it
// draws lines at the image centre or edges).
TEST(HalfScale, NoRimsAtSilhouettesAndNoLines) {
  for (const char* name : {"foreground_wall", "contact", "pillars_wall"}) {
    const SceneFrame& s = sceneFrame(name, 321, 181, 4);
    const SceneRender& r = s.render;
    ConfigVars half;
    half.r_half_scale_ssao = 1;
    const auto full_ao = runEffect(s.input(), kDefaultSSAOSettings, ConfigVars{});
    const auto half_ao = runEffect(s.input(), kDefaultSSAOSettings, half);
    const auto band = edgeBand(r, 2);
    double bias = 0, mae = 0, n = 0;
    std::vector<double> column_bias(r.width, 0.0), column_n(r.width, 0.0);
    for (int i = 0; i < r.width * r.height; ++i) {
      if (isSky(r.depth[i])) continue;
      const double e = half_ao[i] - full_ao[i];
      column_bias[i % r.width] += e;
      column_n[i % r.width] += 1;
      if (!band[i]) continue;
      bias += e, mae += std::fabs(e), ++n;
    }
    ASSERT_GT(n, 200) << name;
    double worst_column = 0;
    for (int x = 0; x < r.width; ++x)
      if (column_n[x] > 20)
        worst_column = std::max(worst_column, std::fabs(column_bias[x] / column_n[x]));
    std::printf("%s half vs full: edge band bias %+.4f MAE %.4f (n=%.0f), worst column bias %.4f\n",
                name, bias / n, mae / n, n, worst_column);
    EXPECT_LT(std::fabs(bias / n), 0.02) << name;  // no systematic rim, white or dark
    EXPECT_LT(mae / n, 0.08) << name;
    EXPECT_LT(worst_column, 0.05) << name;
  }
}

// r_optimized_ssao trades noise uniformity for speed: before the blur, on the floor next to a
// wall (a band where the truth varies slowly), its noise is stronger (half the rays) and
// periodic (the 4x4 tile): the horizontal autocorrelation of the noise at lag 4 stands out.
TEST(Optimized, NoiseIsStrongerAndPeriodicBeforeTheBlur) {
  const SceneFrame& s = sceneFrame("crease", 320, 180, 16);
  const SceneRender& r = s.render;
  const SSAOSettings raw = neutralSSAOSettings(r.ao_distance);  // no blur
  ConfigVars optimized;
  optimized.r_optimized_ssao = 1;
  struct Noise {
    double std, autocorrelation_lag4, autocorrelation_lag1;
  };
  auto noise = [&](const std::vector<float>& ao) {
    // Noise = AO minus its 9-pixel horizontal running mean, over occluded geometry.
    std::vector<double> e(ao.size(), 0.0);
    std::vector<uint8_t> use(ao.size(), 0);
    for (int y = 0; y < r.height; ++y)
      for (int x = 4; x + 4 < r.width; ++x) {
        const int i = y * r.width + x;
        bool ok = r.ao[i] < 0.95f;
        double mean = 0;
        for (int k = -4; k <= 4; ++k) ok &= !isSky(r.depth[i + k]), mean += ao[i + k] / 9.0;
        if (ok) e[i] = ao[i] - mean, use[i] = 1;
      }
    double sq = 0, c1 = 0, c4 = 0, n = 0, n1 = 0, n4 = 0;
    for (size_t i = 0; i + 4 < e.size(); ++i) {
      if (!use[i]) continue;
      sq += e[i] * e[i], ++n;
      if (use[i + 1]) c1 += e[i] * e[i + 1], ++n1;
      if (use[i + 4]) c4 += e[i] * e[i + 4], ++n4;
    }
    const double var = sq / n;
    return Noise{std::sqrt(var), c4 / n4 / var, c1 / n1 / var};
  };
  const Noise full = noise(runEffect(s.input(), raw, ConfigVars{}));
  const Noise opt = noise(runEffect(s.input(), raw, optimized));
  std::printf(
      "noise before blur: Default std %.4f, autocorrelation lag1 %+.3f lag4 %+.3f; "
      "Optimized std %.4f, lag1 %+.3f lag4 %+.3f\n",
      full.std, full.autocorrelation_lag1, full.autocorrelation_lag4, opt.std,
      opt.autocorrelation_lag1, opt.autocorrelation_lag4);
  EXPECT_GT(opt.std, full.std);
  EXPECT_GT(opt.autocorrelation_lag4, full.autocorrelation_lag4 + 0.1);
}

// r_ssao_ray_count and r_ssao_step_count (beyond the specification) reach the kernels: with
// neutral settings and no blur a pixel's AO is its open fraction of the rays, so 4 rays give
// multiples of 1/4 only, and more steps find occluders the coarse march steps over.
TEST(RayStepOverrides, ReachTheRayCasting) {
  const SceneFrame& s = sceneFrame("crease", 160, 90, 4);
  const SSAOSettings neutral = neutralSSAOSettings(s.render.ao_distance);
  ConfigVars four_rays;
  four_rays.r_ssao_ray_count = 4;
  const auto ao4 = runEffect(s.input(), neutral, four_rays);
  const auto ao8 = runEffect(s.input(), neutral, ConfigVars{});
  size_t quarters = 0, differ = 0;
  for (size_t i = 0; i < ao4.size(); ++i) {
    const float q = ao4[i] * 4.0f;
    quarters += std::fabs(q - std::round(q)) < 1e-4f;
    differ += ao4[i] != ao8[i];
  }
  EXPECT_EQ(quarters, ao4.size());
  EXPECT_GT(differ, ao4.size() / 20);

  ConfigVars many_steps;
  many_steps.r_ssao_step_count = 16;
  const auto ao16 = runEffect(s.input(), neutral, many_steps);
  EXPECT_NE(ao16, ao8);
  const auto want = runEffect(s.input(), neutral, many_steps, /*reference=*/true);
  double mean_abs = 0;
  for (size_t i = 0; i < ao16.size(); ++i) mean_abs += std::fabs(ao16[i] - want[i]) / ao16.size();
  EXPECT_LT(mean_abs, 5e-3);  // the reference follows the override too
}

// The near steps (r_ssao_near_step_count, beyond the specification) find the gaps between a
// grille's slats, which Default's even steps over the radius jump over. They only add steps to a
// ray, so with the same rotation and jitter no pixel comes out more open; the reference follows.
TEST(NearSteps, DarkenNarrowGapsAndNeverOpenAPixel) {
  const SceneFrame& s = sceneFrame("fine_grille", 160, 90, 4);
  const SSAOSettings neutral = neutralSSAOSettings(s.render.ao_distance);
  ConfigVars off, on;
  off.r_ssao_near_step_count = -1;
  ASSERT_EQ(rayMarchFor(off).near_step_count, 0);
  ASSERT_GT(rayMarchFor(on).near_step_count, 0);
  const auto ao_off = runEffect(s.input(), neutral, off);
  const auto ao_on = runEffect(s.input(), neutral, on);
  double mean_off = 0, mean_on = 0;
  size_t opened = 0;
  for (size_t i = 0; i < ao_on.size(); ++i) {
    opened += ao_on[i] > ao_off[i] + 1e-6f;
    mean_off += ao_off[i] / ao_on.size();
    mean_on += ao_on[i] / ao_on.size();
  }
  EXPECT_EQ(opened, 0u);
  EXPECT_LT(mean_on, mean_off - 0.01) << "the near steps found nothing";
  const double truth_mean = [&] {
    double m = 0;
    for (const float t : s.render.ao) m += t / s.render.ao.size();
    return m;
  }();
  EXPECT_LT(std::fabs(mean_on - truth_mean), std::fabs(mean_off - truth_mean));
  const auto want = runEffect(s.input(), neutral, on, /*reference=*/true);
  double mean_abs = 0;
  for (size_t i = 0; i < ao_on.size(); ++i)
    mean_abs += std::fabs(ao_on[i] - want[i]) / ao_on.size();
  EXPECT_LT(mean_abs, 5e-3);
}

// The first look (r_ssao_first_look, beyond the specification) only ever turns whole tiles open:
// each pixel keeps its rays' AO, or its tile (64 x 4, cl/params.h) came out open as a whole,
// where the rays found little. On the contact scene's open floor it finds such tiles, and its
// error against the truth stays within the margins of a sampling change (2 % RMSE, 0.0005
// MAE_open). Neutral settings without blur: the AO of the rays themselves; 640 x 360, where the
// look's reach (16 pixels up and down) leaves open floor beyond it.
TEST(FirstLook, OpensOnlyWholeTilesWhereTheRaysFoundLittle) {
  const SceneFrame& s = sceneFrame("contact", 640, 360, 16);
  SSAOSettings neutral = neutralSSAOSettings(s.render.ao_distance);
  neutral.BlurPassCount = 0;
  ConfigVars off, on;
  off.r_ssao_first_look = 0;
  ASSERT_TRUE(rayMarchFor(on).first_look);
  ASSERT_FALSE(rayMarchFor(off).first_look);
  const auto ao_off = runEffect(s.input(), neutral, off);
  const auto ao_on = runEffect(s.input(), neutral, on);
  const int w = s.render.width, h = s.render.height;
  int opened_tiles = 0, shaded_before = 0;
  for (int ty = 0; ty * SSAO_TILE_HEIGHT < h; ++ty)
    for (int tx = 0; tx * SSAO_TILE_WIDTH < w; ++tx) {
      bool differs = false, all_open = true, shaded = false;
      for (int y = ty * SSAO_TILE_HEIGHT; y < std::min(h, (ty + 1) * SSAO_TILE_HEIGHT); ++y)
        for (int x = tx * SSAO_TILE_WIDTH; x < std::min(w, (tx + 1) * SSAO_TILE_WIDTH); ++x) {
          const size_t i = static_cast<size_t>(y) * w + x;
          differs |= ao_on[i] != ao_off[i];
          all_open &= ao_on[i] == 1.0f;
          shaded |= ao_off[i] < 1.0f;
        }
      EXPECT_TRUE(!differs || all_open) << "tile " << tx << ", " << ty;
      opened_tiles += differs;
      shaded_before += shaded;
    }
  EXPECT_GT(opened_tiles, 0) << "the first look skipped no tile with a blocked ray";
  EXPECT_LT(opened_tiles, shaded_before / 4) << "it skipped most of the shaded tiles";
  const AOMetrics e_off = compareAO(w, h, ao_off, s.render.ao, s.render.depth).interior;
  const AOMetrics e_on = compareAO(w, h, ao_on, s.render.ao, s.render.depth).interior;
  ASSERT_TRUE(e_off.rmse && e_on.rmse && e_off.mae_open && e_on.mae_open);
  std::printf(
      "first look: %d of %d shaded tiles opened; RMSE %.5f -> %.5f, MAE_open %.5f -> %.5f\n",
      opened_tiles, shaded_before, *e_off.rmse, *e_on.rmse, *e_off.mae_open, *e_on.mae_open);
  EXPECT_LE(*e_on.rmse, 1.02 * *e_off.rmse);
  EXPECT_LE(*e_on.mae_open, *e_off.mae_open + 0.0005);
}

}  // namespace
}  // namespace ssao::testing
