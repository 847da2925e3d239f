// The effect against ray-traced ground truth on every committed scene (data/scenes, rendered
// here by the scene renderer at 320 x 180, 64 spp), with neutral settings and Radius = the
// scene's AO distance, the Default method at full resolution. Each threshold states the figure
// it guards, measured with exactly this setup.
#include <gtest/gtest.h>

#include <cstdio>

#include "scene_frame.hpp"
#include "ssao/compare.hpp"

namespace ssao::testing {
namespace {

struct SceneCase {
  const char* name;
  double max_mae_open;       // < 0: not checked
  double max_rmse_fraction;  // RMSE below this fraction of the no-AO baseline's; < 0: not checked
};

struct Result {
  Comparison ssao, baseline;
};

Result measure(const char* name) {
  const SceneFrame& s = sceneFrame(name, 320, 180, 64);
  const SceneRender& r = s.render;
  const auto ao = runEffect(s.input(), neutralSSAOSettings(r.ao_distance), ConfigVars{});
  const std::vector<float> open(ao.size(), 1.0f);
  return {compareAO(r.width, r.height, ao, r.ao, r.depth),
          compareAO(r.width, r.height, open, r.ao, r.depth)};
}

std::string fmt(const std::optional<double>& v) {
  char text[32];
  std::snprintf(text, sizeof text, v ? "%.4f" : "n/a", v ? *v : 0.0);
  return text;
}

class GroundTruth : public ::testing::TestWithParam<SceneCase> {};

TEST_P(GroundTruth, Accuracy) {
  const SceneCase c = GetParam();
  const SceneFrame& s = sceneFrame(c.name, 320, 180, 64);
  const auto ao = runEffect(s.input(), neutralSSAOSettings(s.render.ao_distance), ConfigVars{});
  for (size_t i = 0; i < ao.size(); ++i) {
    ASSERT_TRUE(ao[i] >= 0.0f && ao[i] <= 1.0f) << i;  // also false for NaN
    if (isSky(s.render.depth[i])) {
      ASSERT_EQ(ao[i], 1.0f) << "sky pixel " << i;
    }
  }
  const Result r = measure(c.name);
  const AOMetrics& m = r.ssao.interior;
  const AOMetrics& b = r.baseline.interior;
  std::printf("%-16s RMSE %s (no AO %s)  MAE_open %s (%s)  MAE_occluded %s (%s)\n", c.name,
              fmt(m.rmse).c_str(), fmt(b.rmse).c_str(), fmt(m.mae_open).c_str(),
              fmt(b.mae_open).c_str(), fmt(m.mae_occluded).c_str(), fmt(b.mae_occluded).c_str());
  EXPECT_EQ(r.ssao.nonfinite, 0u);
  EXPECT_EQ(r.ssao.out_of_range, 0u);
  if (c.max_mae_open >= 0) {
    ASSERT_TRUE(m.mae_open.has_value());
    EXPECT_LE(*m.mae_open, c.max_mae_open);
  }
  if (c.max_rmse_fraction >= 0) {
    ASSERT_TRUE(m.rmse && b.rmse);
    EXPECT_LT(*m.rmse, c.max_rmse_fraction * *b.rmse);
  }
}

// Open and grazing floors: no false occlusion (MAE_open <= 0.01). Crease, corner, contact and
// stairs: RMSE at most half the no-AO baseline's. The rest: valid output (finite, in [0, 1], sky
// exactly 1); their figures are in the printed table.
INSTANTIATE_TEST_SUITE_P(
    Scenes, GroundTruth,
    ::testing::Values(SceneCase{"open_floor", 0.01, -1}, SceneCase{"grazing_floor", 0.01, -1},
                      SceneCase{"crease", -1, 0.5}, SceneCase{"box_corner", -1, 0.5},
                      SceneCase{"contact", -1, 0.5}, SceneCase{"stairs", -1, 0.5},
                      SceneCase{"pillars_wall", -1, -1}, SceneCase{"foreground_wall", -1, -1},
                      SceneCase{"terrain_rocks", -1, -1}, SceneCase{"coarse_terrain", -1, -1},
                      SceneCase{"screen_edge", -1, -1}, SceneCase{"far_field", -1, -1},
                      SceneCase{"near_plane", -1, -1},
                      // Fine detail, measured 0.28, 0.59, 0.47, 0.52 and 0.75 of no AO's RMSE:
                      // the bounds catch a change that loses the small-scale occlusion.
                      SceneCase{"fine_fins", -1, 0.35}, SceneCase{"fine_grille", -1, 0.65},
                      SceneCase{"fine_gears", -1, 0.55}, SceneCase{"fine_panel", -1, 0.6},
                      SceneCase{"fine_legs", -1, 0.85}),
    [](const auto& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace ssao::testing
