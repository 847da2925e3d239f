// The effect against Blender Cycles' AO pass on the committed fixtures (data/blender/): an
// independent renderer's ground truth. Neutral settings with Radius = the fixture's AO distance,
// the Default method at full resolution.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "effect_runner.hpp"
#include "ssao/camera.hpp"
#include "ssao/exr_io.hpp"

namespace ssao::testing {
namespace {

struct Errors {
  double rmse, baseline_rmse;  // baseline: no AO at all (AO = 1 everywhere)
  size_t pixels;
};

// Neutral settings with Radius = R, on top of the method's settings instance (the Detail* fields
// of HQ stay as they are: the detail path is what SSM_HQ adds).
Errors compareWithCycles(const std::string& name, const ConfigVars& vars = {}) {
  const std::string base = std::string(SSAO_DATA_DIR) + "/blender/" + name;
  std::ifstream json_file(base + ".json");
  std::stringstream text;
  text << json_file.rdbuf();
  const Camera cam = cameraFromJson(text.str());
  const float radius = nlohmann::json::parse(text.str()).at("ao_distance").get<float>();

  const GBuffer g = readGBuffer(base + ".exr", {});
  ChannelRequest ao_channel;
  ao_channel.depth = "ViewLayer.AO.R";  // read the AO pass through the depth slot
  const std::vector<float> cycles = readGBuffer(base + ".exr", ao_channel).depth;

  const SSAOSettings settings = neutralSSAOSettings(radius, settingsFor(vars));
  const auto ao = runEffect(g, cam, settings, vars);
  double se = 0, se_base = 0;
  size_t n = 0;
  for (size_t i = 0; i < ao.size(); ++i) {
    EXPECT_TRUE(ao[i] >= 0.0f && ao[i] <= 1.0f);
    if (isSky(g.depth[i])) {
      EXPECT_EQ(ao[i], 1.0f);  // sky (Cycles writes 0 there: not compared)
      continue;
    }
    se += (ao[i] - cycles[i]) * (ao[i] - cycles[i]);
    se_base += (1.0 - cycles[i]) * (1.0 - cycles[i]);
    ++n;
  }
  return {std::sqrt(se / n), std::sqrt(se_base / n), n};
}

struct Fixture {
  const char* name;
  // RMSE must stay below this fraction of the no-AO baseline's. Measured (unblurred, Default
  // method): sphere_on_floor 0.0708 / 0.1436 = 0.49, crease_box 0.0490 / 0.1611 = 0.30,
  // pillars_wall 0.0952 / 0.1842 = 0.52: thin pillars before a wall are the halo case, where a
  // depth buffer cannot tell a thin occluder from a thick one.
  double max_fraction_of_baseline;
};

class CyclesFixture : public ::testing::TestWithParam<Fixture> {};

TEST_P(CyclesFixture, BeatsNoAOByAClearMargin) {
  const Fixture f = GetParam();
  const Errors e = compareWithCycles(f.name);
  std::printf("%s: RMSE %.4f vs no-AO %.4f over %zu pixels\n", f.name, e.rmse, e.baseline_rmse,
              e.pixels);
  ASSERT_GT(e.pixels, 10000u);
  EXPECT_LT(e.rmse, f.max_fraction_of_baseline * e.baseline_rmse);
}

TEST_P(CyclesFixture, HQIsMoreAccurateThanDefault) {
  const Fixture f = GetParam();
  ConfigVars hq;
  hq.r_ssao_method = SSM_HQ;
  const Errors e_default = compareWithCycles(f.name), e_hq = compareWithCycles(f.name, hq);
  std::printf("%s: RMSE Default %.4f, HQ %.4f\n", f.name, e_default.rmse, e_hq.rmse);
  EXPECT_LT(e_hq.rmse, e_default.rmse);
}

INSTANTIATE_TEST_SUITE_P(Blender, CyclesFixture,
                         ::testing::Values(Fixture{"sphere_on_floor", 0.5},
                                           Fixture{"crease_box", 0.5},
                                           Fixture{"pillars_wall", 0.6}),
                         [](const auto& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace ssao::testing
