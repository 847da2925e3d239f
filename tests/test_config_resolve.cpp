// The config variables resolved once (ssao::resolved, ssao/vars.hpp): a variable set by hand
// renders the same frame as the same value set by name (setConfigVar, --set), for every
// variable of the table and every value in its range.
#include <gtest/gtest.h>

#include <cstring>
#include <string>
#include <variant>
#include <vector>

#include "frame/plan.hpp"
#include "ssao/effect.hpp"
#include "ssao/error.hpp"
#include "ssao/method.hpp"
#include "ssao/vars.hpp"
#include "test_inputs.hpp"

namespace ssao {
namespace {

using testing::randomNormals;
using testing::structuredRandomDepth;

constexpr int kW = 24, kH = 16;

struct Buffers {
  std::vector<float> depth = structuredRandomDepth(kW, kH, 11);
  std::vector<float> terrain = structuredRandomDepth(kW, kH, 12);
  std::vector<glm::vec3> normals = randomNormals(kW, kH, 13);
  FrameInput frame() const {
    FrameInput f;
    f.width = kW;
    f.height = kH;
    f.depth = depth.data();
    f.terrain_depth = terrain.data();  // for r_double_depth_ssao; unread without it
    f.normals = normals.data();
    f.seed = 5;
    return f;
  }
};

// The passes of a frame with their parameters, as bytes (the parameter structs hold 4-byte
// fields only, no padding).
std::vector<std::string> passList(const FrameInput& frame, const SSAOSettings& settings,
                                  const ConfigVars& vars) {
  const FramePlan plan = planFrame(frame, settings, vars, kW, kH);
  std::vector<Pass> passes = plan.render;
  const std::vector<Pass> blur = planBlur(plan, settings, settings.BlurPassCount);
  passes.insert(passes.end(), blur.begin(), blur.end());
  std::vector<std::string> out = {plan.off ? "off" : "on"};
  for (const Pass& p : passes)
    out.push_back(p.name + std::string(":") +
                  std::visit(
                      [](const auto& op) {
                        return std::string(reinterpret_cast<const char*>(&op.params),
                                           sizeof(op.params));
                      },
                      p.op));
  return out;
}

std::vector<float> referenceAo(const FrameInput& frame, const SSAOSettings& settings,
                               const ConfigVars& vars) {
  auto effect = makeReferenceEffect(kW, kH);
  effect->RenderSSAOEffect(frame, settings, vars);
  effect->BlurSSAO(settings);
  return effect->ao();
}

bool sameBits(const std::vector<float>& a, const std::vector<float>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(float)) == 0;
}

TEST(ConfigResolve, EveryVariableSetByHandRendersAsSetByName) {
  const Buffers buffers;
  const FrameInput frame = buffers.frame();
  int cases = 0;
  for (const ConfigVarSpec& spec : configVarSpecs()) {
    for (int value = spec.min; value <= spec.max; ++value) {
      SCOPED_TRACE(std::string(spec.name) + "=" + std::to_string(value));
      ConfigVars by_hand;
      by_hand.*spec.member = value;
      const SSAOSettings& hand_settings = settingsFor(by_hand);
      // --set NAME=VALUE: the CLI's configure(), which takes the instance of the method.
      const EffectConfig by_name = configure("", {{spec.name, std::to_string(value)}});
      ASSERT_EQ(settingsFields(hand_settings).size(), settingsFields(by_name.settings).size());
      for (size_t i = 0; i < settingsFields(hand_settings).size(); ++i)
        EXPECT_EQ(settingsFields(hand_settings)[i].value, settingsFields(by_name.settings)[i].value)
            << settingsFields(hand_settings)[i].name;
      const std::vector<ConfigVarValue> hand_values = configVarValues(resolved(by_hand));
      const std::vector<ConfigVarValue> name_values = configVarValues(resolved(by_name.vars));
      for (size_t i = 0; i < hand_values.size(); ++i)
        EXPECT_EQ(hand_values[i].value, name_values[i].value) << hand_values[i].name;
      EXPECT_EQ(passList(frame, hand_settings, by_hand),
                passList(frame, by_name.settings, by_name.vars));
      EXPECT_TRUE(sameBits(referenceAo(frame, hand_settings, by_hand),
                           referenceAo(frame, by_name.settings, by_name.vars)));
      ++cases;
    }
  }
  EXPECT_GE(cases, 2 * static_cast<int>(configVarSpecs().size()));
}

TEST(ConfigResolve, TheSpecTableIsConfigVarValuesAndSetConfigVarsRanges) {
  const std::vector<ConfigVarValue> values = configVarValues(ConfigVars{});
  ASSERT_EQ(values.size(), configVarSpecs().size());
  for (size_t i = 0; i < values.size(); ++i) {
    const ConfigVarSpec& spec = configVarSpecs()[i];
    EXPECT_EQ(values[i].name, spec.name);
    ConfigVars v;
    EXPECT_TRUE(setConfigVar(v, spec.name, std::to_string(spec.max))) << spec.name;
    EXPECT_EQ(v.*spec.member, spec.max) << spec.name;
    if (spec.min != 0 || spec.max != 1) {  // booleans take any non-zero value
      EXPECT_THROW(setConfigVar(v, spec.name, std::to_string(spec.min - 1)), Error) << spec.name;
      EXPECT_THROW(setConfigVar(v, spec.name, std::to_string(spec.max + 1)), Error) << spec.name;
    }
  }
}

TEST(ConfigResolve, DefaultsAreTheDefaultLevelsRow) {
  const ConfigVars v;
  const QualityLevel& row = kQualityLevels[kQualityDefault];
  EXPECT_EQ(v.r_ssao_quality, kQualityDefault);
  EXPECT_EQ(v.r_ssao_method, row.r_ssao_method);
  EXPECT_EQ(v.r_half_scale_ssao, row.r_half_scale_ssao);
  EXPECT_EQ(v.r_optimized_ssao, row.r_optimized_ssao);
  const std::vector<ConfigVarValue> before = configVarValues(v);
  const std::vector<ConfigVarValue> after = configVarValues(resolved(v));
  for (size_t i = 0; i < before.size(); ++i) EXPECT_EQ(before[i].value, after[i].value);
}

TEST(ConfigResolve, AQualityLevelAssignedByHandAppliesItsRow) {
  const Buffers buffers;
  for (int level = 0; level < kQualityLevelCount; ++level) {
    ConfigVars v;
    v.r_half_scale_ssao = 1;  // the row overrides the three fields, however they were set
    v.r_ssao_method = SSM_GTAO;
    v.r_ssao_quality = level;
    const ConfigVars r = resolved(v);
    // The default level is the one whose row the fields already follow: no change of level.
    const QualityLevel row =
        level == kQualityDefault ? QualityLevel{"", SSM_GTAO, 1, 0} : kQualityLevels[level];
    EXPECT_EQ(r.r_ssao_method, row.r_ssao_method) << level;
    EXPECT_EQ(r.r_half_scale_ssao, row.r_half_scale_ssao) << level;
    EXPECT_EQ(r.r_optimized_ssao, row.r_optimized_ssao) << level;
    EXPECT_EQ(r.r_ssao_quality, level);
    const ConfigVars again = resolved(r);  // idempotent
    EXPECT_EQ(again.r_ssao_method, r.r_ssao_method);
    EXPECT_EQ(again.r_half_scale_ssao, r.r_half_scale_ssao);
    EXPECT_EQ(again.r_optimized_ssao, r.r_optimized_ssao);
    const FramePlan plan = planFrame(buffers.frame(), settingsFor(v), v, kW, kH);
    EXPECT_EQ(plan.off, level == kQualityOff) << level;
    if (level != kQualityOff) {
      EXPECT_EQ(plan.half_scale, row.r_half_scale_ssao != 0) << level;
    }
  }
  // The helpers of ssao/method.hpp read the resolved variables too.
  ConfigVars low;
  low.r_ssao_quality = 1;
  EXPECT_TRUE(rayMarchFor(low).tiled);
  ConfigVars ultra;
  ultra.r_ssao_quality = 4;
  EXPECT_EQ(&settingsFor(ultra), &kHQSSAOSettings);
  EXPECT_TRUE(usesDetailPath(ultra, kHQSSAOSettings));
}

TEST(ConfigResolve, LaterSetsOverrideTheRowAsOnTheCommandLine) {
  const Buffers buffers;
  const FrameInput frame = buffers.frame();
  // --set r_ssao_quality=1 --set r_half_scale_ssao=0: low, at full resolution.
  const EffectConfig cli = configure("", {{"r_ssao_quality", "1"}, {"r_half_scale_ssao", "0"}});
  EXPECT_EQ(resolved(cli.vars).r_half_scale_ssao, 0);
  EXPECT_EQ(resolved(cli.vars).r_optimized_ssao, 1);
  // By hand: resolve the level, then override.
  ConfigVars hand;
  hand.r_ssao_quality = 1;
  hand = resolved(hand);
  hand.r_half_scale_ssao = 0;
  EXPECT_EQ(passList(frame, cli.settings, cli.vars), passList(frame, cli.settings, hand));
  // A level assigned by hand, then a variable set by name: the level's row comes first.
  ConfigVars mixed;
  mixed.r_ssao_quality = 1;
  ASSERT_TRUE(setConfigVar(mixed, "r_half_scale_ssao", "0"));
  EXPECT_EQ(passList(frame, cli.settings, cli.vars), passList(frame, cli.settings, mixed));
  // --set r_half_scale_ssao=0 --set r_ssao_quality=1: the level's row wins.
  const EffectConfig before = configure("", {{"r_half_scale_ssao", "0"}, {"r_ssao_quality", "1"}});
  EXPECT_EQ(resolved(before.vars).r_half_scale_ssao, 1);
}

TEST(ConfigResolve, AQualityLevelOutsideTheTableIsRejected) {
  const Buffers buffers;
  ConfigVars v;
  v.r_ssao_quality = kQualityLevelCount;
  EXPECT_THROW(resolved(v), Error);
  EXPECT_THROW(planFrame(buffers.frame(), kDefaultSSAOSettings, v, kW, kH), Error);
  v.r_ssao_quality = -1;
  EXPECT_THROW(resolved(v), Error);
}

}  // namespace
}  // namespace ssao
