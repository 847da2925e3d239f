#include <gtest/gtest.h>

#include <set>

#include "frame/params.hpp"
#include "ssao/error.hpp"
#include "ssao/method.hpp"
#include "ssao/settings.hpp"
#include "ssao/vars.hpp"

namespace ssao {
namespace {

TEST(Settings, HasTheSpecificationsSeventeenFields) {
  const auto fields = settingsFields(kDefaultSSAOSettings);
  const std::set<std::string> names = {"Radius",
                                       "DepthRange",
                                       "Brightness",
                                       "Contrast",
                                       "BlurDepthSensitivity",
                                       "BlurStrength",
                                       "RadiusExpandStart",
                                       "RadiusExpandCoef",
                                       "DetailPathEnable",
                                       "DetailStrength",
                                       "DetailRadius",
                                       "DetailDepthRange",
                                       "DetailRadiusExpandStart",
                                       "DetailRadiusExpandCoef",
                                       "DetailFadeOut",
                                       "BlurTapCount",
                                       "BlurPassCount"};
  ASSERT_EQ(fields.size(), 17u);
  for (const auto& f : fields) EXPECT_TRUE(names.count(f.name)) << f.name;
}

TEST(Settings, InstancesAreValid) {
  EXPECT_NO_THROW(validate(kDefaultSSAOSettings));
  EXPECT_NO_THROW(validate(kHQSSAOSettings));
  EXPECT_NO_THROW(validate(neutralSSAOSettings(2.5f)));
  EXPECT_EQ(kDefaultSSAOSettings.DetailPathEnable, 0);
  EXPECT_EQ(kHQSSAOSettings.DetailPathEnable, 1);
}

TEST(Settings, NeutralSettingsAreThePhysicalOnes) {
  const SSAOSettings s = neutralSSAOSettings(0.75f);
  EXPECT_EQ(s.Radius, 0.75f);
  EXPECT_EQ(s.Brightness, 1.0f);
  EXPECT_EQ(s.Contrast, 1.0f);
  EXPECT_EQ(s.DepthRange, 1.0f);
  EXPECT_EQ(s.RadiusExpandCoef, 0.0f);
  EXPECT_EQ(s.BlurPassCount, 0);
}

TEST(Settings, WithBlurOfTakesTheInstancesBlurAndNothingElse) {
  const SSAOSettings neutral = neutralSSAOSettings(0.75f, kHQSSAOSettings);
  const SSAOSettings s = withBlurOf(neutral, kHQSSAOSettings);
  EXPECT_EQ(s.BlurPassCount, kHQSSAOSettings.BlurPassCount);
  EXPECT_EQ(s.BlurTapCount, kHQSSAOSettings.BlurTapCount);
  EXPECT_EQ(s.BlurDepthSensitivity, kHQSSAOSettings.BlurDepthSensitivity);
  SSAOSettings rest = s;
  rest.BlurPassCount = neutral.BlurPassCount;
  rest.BlurTapCount = neutral.BlurTapCount;
  rest.BlurDepthSensitivity = neutral.BlurDepthSensitivity;
  const auto got = settingsFields(rest), want = settingsFields(neutral);
  ASSERT_EQ(got.size(), want.size());
  for (size_t i = 0; i < got.size(); ++i) {
    EXPECT_EQ(got[i].name, want[i].name);
    EXPECT_EQ(got[i].value, want[i].value) << got[i].name;
  }
}

void expectRejected(const std::string& name, const std::string& value) {
  SSAOSettings s = kDefaultSSAOSettings;
  try {
    setSettingsField(s, name, value);
    FAIL() << name << "=" << value << " was accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(name), std::string::npos) << e.what();
  }
}

TEST(Settings, RejectsNonsenseNamingTheField) {
  expectRejected("Radius", "-1");
  expectRejected("Radius", "0");
  expectRejected("Radius", "nan");
  expectRejected("Radius", "inf");
  expectRejected("Radius", "1.0x");
  expectRejected("BlurTapCount", "0");
  expectRejected("BlurTapCount", std::to_string(kMaxBlurTapCount + 1));
  expectRejected("BlurTapCount", "2.5");
  expectRejected("BlurPassCount", "-1");
  expectRejected("BlurStrength", "1.5");
  expectRejected("DetailPathEnable", "2");
  expectRejected("Contrast", "0");
  // Positive as doubles, 0 as the floats kept.
  expectRejected("Radius", "1e-50");
  expectRejected("Contrast", "1e-50");
}

TEST(Settings, ValidateNamesTheBadField) {
  SSAOSettings s = kDefaultSSAOSettings;
  s.DepthRange = -3.0f;
  try {
    validate(s);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("DepthRange"), std::string::npos);
  }
}

TEST(Settings, SetsByName) {
  SSAOSettings s = kDefaultSSAOSettings;
  EXPECT_TRUE(setSettingsField(s, "Radius", "2.5"));
  EXPECT_TRUE(setSettingsField(s, "BlurTapCount", "7"));
  EXPECT_FALSE(setSettingsField(s, "radius", "1"));  // names are case-sensitive, as specified
  EXPECT_EQ(s.Radius, 2.5f);
  EXPECT_EQ(s.BlurTapCount, 7);
}

TEST(ConfigVars, DefaultsAndNames) {
  const ConfigVars v;
  EXPECT_EQ(v.r_ssao_method, SSM_DEFAULT);
  const auto values = configVarValues(v);
  // The specification's five, r_gtao_quality, the ray, step and near step count overrides and
  // the first look.
  ASSERT_EQ(values.size(), 10u);
  EXPECT_EQ(values[0].name, "r_ssao_method");
  EXPECT_EQ(values[5].name, "r_gtao_quality");
  EXPECT_EQ(values[6].name, "r_ssao_ray_count");
  EXPECT_EQ(values[7].name, "r_ssao_step_count");
  EXPECT_EQ(values[8].name, "r_ssao_near_step_count");
  EXPECT_EQ(values[9].name, "r_ssao_first_look");
  EXPECT_EQ(v.r_ssao_near_step_count, 0);
  EXPECT_EQ(v.r_ssao_first_look, 1);
  EXPECT_EQ(v.r_ssao_ray_count, 0);
  EXPECT_EQ(v.r_ssao_step_count, 0);
  EXPECT_EQ(SSM_DEFAULT, 1);
  EXPECT_EQ(SSM_HQ, 2);
  EXPECT_EQ(SSM_GTAO, 3);
}

TEST(ConfigVars, UnknownAndBadValues) {
  ConfigVars v;
  EXPECT_FALSE(setConfigVar(v, "r_no_such_var", "1"));
  EXPECT_THROW(setConfigVar(v, "r_ssao_method", "x"), Error);
  EXPECT_THROW(setConfigVar(v, "r_ssao_method", std::to_string(methods().back().id + 1)), Error);
  EXPECT_THROW(setConfigVar(v, "r_ssao_quality", "5"), Error);
  EXPECT_THROW(setConfigVar(v, "r_half_scale_ssao", "yes"), Error);
  // The specification's switches: "set to non-zero value" enables, whatever the value.
  EXPECT_TRUE(setConfigVar(v, "r_half_scale_ssao", "-1"));
  EXPECT_TRUE(setConfigVar(v, "r_optimized_ssao", "7"));
  EXPECT_TRUE(setConfigVar(v, "r_double_depth_ssao", "1"));
  EXPECT_EQ(v.r_half_scale_ssao, 1);
  EXPECT_EQ(v.r_optimized_ssao, 1);
  EXPECT_EQ(v.r_double_depth_ssao, 1);
  v = ConfigVars{};
  EXPECT_THROW(setConfigVar(v, "r_ssao_method", "0"), Error);
  EXPECT_EQ(v.r_ssao_method, SSM_DEFAULT);  // a rejected value leaves the variable as it was
  EXPECT_TRUE(setConfigVar(v, "r_ssao_method", "2"));
  EXPECT_EQ(v.r_ssao_method, SSM_HQ);
}

TEST(ConfigVars, QualityLevelsApplyTheirRowAndLaterSetsOverride) {
  ConfigVars v;
  EXPECT_EQ(v.r_ssao_quality, 3);  // "high" is the default, and matches the other defaults
  for (int level = 0; level < 5; ++level) {
    ASSERT_TRUE(setConfigVar(v, "r_ssao_quality", std::to_string(level)));
    EXPECT_EQ(v.r_ssao_method, kQualityLevels[level].r_ssao_method) << level;
    EXPECT_EQ(v.r_half_scale_ssao, kQualityLevels[level].r_half_scale_ssao) << level;
    EXPECT_EQ(v.r_optimized_ssao, kQualityLevels[level].r_optimized_ssao) << level;
  }
  ASSERT_TRUE(setConfigVar(v, "r_ssao_quality", "1"));  // low: half scale + optimized
  EXPECT_EQ(v.r_half_scale_ssao, 1);
  ASSERT_TRUE(setConfigVar(v, "r_half_scale_ssao", "0"));  // an explicit set afterwards wins
  EXPECT_EQ(v.r_half_scale_ssao, 0);
  EXPECT_EQ(v.r_optimized_ssao, 1);
  EXPECT_EQ(v.r_ssao_quality, 1);
}

TEST(Method, TheTableDefinesTheVariablesRangeAndThePresets) {
  ASSERT_GE(methods().size(), 2u);
  for (size_t i = 0; i < methods().size(); ++i) {
    const Method& m = methods()[i];
    EXPECT_EQ(m.id, methods().front().id + static_cast<int>(i)) << "ids are consecutive";
    EXPECT_EQ(&methodFor(m.id), &m);
    EXPECT_EQ(methodNamed(m.name), &m);
    EXPECT_NE(presetNames().find(m.name), std::string::npos);
    ConfigVars v;
    EXPECT_TRUE(setConfigVar(v, "r_ssao_method", std::to_string(m.id))) << m.name;
    EXPECT_EQ(&settingsFor(v), m.settings);
    EXPECT_NO_THROW(validate(*m.settings));
    if (m.algorithm == Algorithm::RayCast)
      EXPECT_NO_THROW(validate(rayMarchFor(v))) << m.name;
    else
      EXPECT_NO_THROW(validate(horizonSearchFor(v))) << m.name;
  }
  EXPECT_EQ(methodFor(SSM_DEFAULT).settings, &kDefaultSSAOSettings);
  EXPECT_EQ(methodFor(SSM_HQ).settings, &kHQSSAOSettings);
  EXPECT_THROW(methodFor(methods().back().id + 1), Error);
  EXPECT_EQ(methodNamed("no such method"), nullptr);
}

TEST(Method, ConfigureTakesTheInstanceOfTheMethodUnlessAPresetIsNamed) {
  // r_ssao_method picks the instance, wherever it comes in the list.
  EffectConfig c = configure("", {{"BlurPassCount", "0"}, {"r_ssao_method", "2"}});
  EXPECT_EQ(c.preset, "hq");
  EXPECT_EQ(c.vars.r_ssao_method, SSM_HQ);
  EXPECT_EQ(c.settings.DetailPathEnable, kHQSSAOSettings.DetailPathEnable);
  EXPECT_EQ(c.settings.BlurPassCount, 0);  // fields apply after the instance
  c = configure("default", {{"r_ssao_method", "2"}});
  EXPECT_EQ(c.preset, "default");
  EXPECT_EQ(c.settings.DetailPathEnable, 0);
  EXPECT_THROW(configure("ultra", {}), Error);
  EXPECT_THROW(configure("", {{"NoSuchName", "1"}}), Error);
}

TEST(Method, OptimizedHalvesTheRaysAndTilesTheRandomization) {
  ConfigVars v;
  const RayMarch full = rayMarchFor(v);
  v.r_optimized_ssao = 1;
  const RayMarch opt = rayMarchFor(v);
  EXPECT_EQ(opt.ray_count, full.ray_count / 2);
  EXPECT_TRUE(opt.tiled);
  EXPECT_FALSE(full.tiled);
}

TEST(Method, RayAndStepCountOverridesReplaceTheMethodsCounts) {
  ConfigVars v;
  const RayMarch own = rayMarchFor(v);
  ASSERT_TRUE(setConfigVar(v, "r_ssao_ray_count", "4"));
  ASSERT_TRUE(setConfigVar(v, "r_ssao_step_count", "12"));
  EXPECT_EQ(rayMarchFor(v).ray_count, 4);
  EXPECT_EQ(rayMarchFor(v).step_count, 12);
  EXPECT_EQ(rayMarchFor(v).thickness_scale, own.thickness_scale);
  v.r_optimized_ssao = 1;  // still halves the rays
  EXPECT_EQ(rayMarchFor(v).ray_count, 2);
  v.r_ssao_method = SSM_HQ;  // the detail path keeps its own counts
  EXPECT_EQ(detailRayMarchFor(v).ray_count, methodFor(SSM_HQ).detail.ray_count / 2);
  v.r_ssao_method = SSM_GTAO;  // no rays to override
  v.r_optimized_ssao = 0;
  EXPECT_EQ(rayMarchFor(v).ray_count, 0);

  EXPECT_THROW(setConfigVar(v, "r_ssao_ray_count", std::to_string(kMaxRayCount + 1)), Error);
  EXPECT_THROW(setConfigVar(v, "r_ssao_step_count", "-1"), Error);
  ConfigVars direct;  // set without setConfigVar: rayMarchFor checks the range itself
  direct.r_ssao_step_count = kMaxStepCount + 1;
  EXPECT_THROW(rayMarchFor(direct), Error);
}

// r_ssao_near_step_count: 0 keeps the method's near steps (none at half scale), -1 takes them
// away, 1..kMaxNearStepCount replaces the count.
TEST(Method, NearStepCountOverride) {
  ConfigVars v;
  const int own = methodFor(SSM_DEFAULT).rays.near_step_count;
  ASSERT_GT(own, 1);
  EXPECT_EQ(rayMarchFor(v).near_step_count, own);
  v.r_half_scale_ssao = 1;
  EXPECT_EQ(rayMarchFor(v).near_step_count, 0);
  ASSERT_TRUE(setConfigVar(v, "r_ssao_near_step_count", "3"));
  EXPECT_EQ(rayMarchFor(v).near_step_count, 3);  // an override holds at half scale too
  ASSERT_TRUE(setConfigVar(v, "r_ssao_near_step_count", "-1"));
  EXPECT_EQ(rayMarchFor(v).near_step_count, 0);
  v.r_optimized_ssao = 1;  // halves the rays, keeps the steps
  v.r_ssao_near_step_count = 0;
  v.r_half_scale_ssao = 0;
  EXPECT_EQ(rayMarchFor(v).near_step_count, own);
  ConfigVars hq;
  hq.r_ssao_method = SSM_HQ;
  EXPECT_GT(rayMarchFor(hq).near_step_count, 0);
  EXPECT_EQ(detailRayMarchFor(hq).near_step_count, 0);  // the detail path never has them

  EXPECT_THROW(setConfigVar(v, "r_ssao_near_step_count", "-2"), Error);
  EXPECT_THROW(setConfigVar(v, "r_ssao_near_step_count", std::to_string(kMaxNearStepCount + 1)),
               Error);
  ConfigVars direct;
  direct.r_ssao_near_step_count = kMaxNearStepCount + 1;
  EXPECT_THROW(rayMarchFor(direct), Error);
  RayMarch bad = rayMarchFor(ConfigVars{});
  bad.near_reach = 0.0f;
  EXPECT_THROW(validate(bad), Error);
}

TEST(Method, CosineDirectionsAreUnitAndCosineDistributed) {
  const auto dirs = cosineDirections(64);
  double mean_cos = 0.0;
  for (const auto& d : dirs) {
    EXPECT_NEAR(glm::length(glm::vec3(d)), 1.0f, 1e-5f);
    EXPECT_GT(d.z, 0.0f);
    mean_cos += d.z / dirs.size();
  }
  // For p(w) = cos/pi the mean of cos(theta) is 2/3.
  EXPECT_NEAR(mean_cos, 2.0 / 3.0, 0.01);
}

}  // namespace
}  // namespace ssao
