// End-to-end tests of the `ssao` command line, run as a subprocess in a fresh directory per
// test (CliTest, tests/support/cli_fixture.hpp): --preset and --set, every method through
// `ssao render`, and what its report says of them.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "cli_fixture.hpp"
#include "ssao/method.hpp"
#include "ssao/settings.hpp"

namespace ssao {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using namespace ssao::testing;

class CliSettings : public CliTest {};

// --- settings -----------------------------------------------------------------------------

TEST_F(CliSettings, BadSetOrPresetIsUsageError) {
  struct Case {
    std::vector<std::string> args;
    std::string mention;
  };
  const std::vector<Case> cases = {
      {{"--set", "Radius=-1"}, "Radius"},
      {{"--set", "NoSuchField=1"}, "NoSuchField"},
      {{"--set", "Radius"}, "Radius"},
      {{"--set", "r_ssao_quality=9"}, "r_ssao_quality"},
      {{"--set", "BlurTapCount=0"}, "BlurTapCount"},
      {{"--preset", "ultra"}, "ultra"},
  };
  for (const Case& c : cases) {
    std::vector<std::string> args = {"render",     kBlenderExr.string(), "-o",
                                     p("out.exr"), "--report",           p("r.json")};
    args.insert(args.end(), c.args.begin(), c.args.end());
    SCOPED_TRACE(c.args.front() + " " + c.args.back());
    expectError(ssao(args), 2, c.mention, {"out.exr", "r.json"});
  }
  EXPECT_TRUE(listing().empty());
}

// The method picks its settings instance and its sampling, as in the library and the bench:
// every row of the method table through the CLI, and its report.
TEST_F(CliSettings, EveryMethodRendersWithItsInstanceAndSampling) {
  for (const Method& m : methods()) {
    const std::string report_path = p(std::string("r_") + m.name + ".json");
    const RunResult r = ssao({"render", kBlenderExr.string(), "-o", p("out.exr"), "--set",
                              "r_ssao_method=" + std::to_string(m.id), "--report", report_path});
    expectSuccess(r);
    const json report = readJson(report_path);
    EXPECT_EQ(report["preset"], m.name);
    EXPECT_EQ(report["method"]["name"], m.spec_name);
    EXPECT_EQ(report["settings"]["BlurTapCount"].get<double>(), m.settings->BlurTapCount);
    std::vector<std::string> passes;
    for (const auto& k : report["kernels"]) passes.push_back(k["name"]);
    const bool horizon = m.algorithm == Algorithm::Horizon;
    EXPECT_EQ(std::count(passes.begin(), passes.end(), horizon ? "gtao" : "raycast"), 1) << m.name;
    if (horizon) {
      EXPECT_EQ(report["horizon_search"]["slice_count"], kGtaoQualities[1].slice_count);
      EXPECT_FALSE(report.contains("ray_march"));
    } else {
      EXPECT_EQ(report["ray_march"]["ray_count"], m.rays.ray_count);
      EXPECT_EQ(report.contains("detail_ray_march"), m.detail.ray_count > 0) << m.name;
    }
  }
}

// r_ssao_ray_count / r_ssao_step_count (beyond the specification) override the method's
// counts in the report's ray_march; 0 keeps them.
TEST_F(CliSettings, RayAndStepCountOverridesShowInTheReport) {
  auto rayMarch = [&](const std::vector<std::string>& sets) {
    std::vector<std::string> args = {"render",     kBlenderExr.string(), "-o",
                                     p("out.exr"), "--report",           p("r.json")};
    args.insert(args.end(), sets.begin(), sets.end());
    expectSuccess(ssao(args));
    return readJson(path("r.json"));
  };
  const RayMarch& method = methodFor(ConfigVars{}.r_ssao_method).rays;
  const json own = rayMarch({});
  EXPECT_EQ(own["ray_march"]["ray_count"], method.ray_count);
  EXPECT_EQ(own["config_vars"]["r_ssao_ray_count"], 0);
  const json four = rayMarch({"--set", "r_ssao_ray_count=4"});
  EXPECT_EQ(four["ray_march"]["ray_count"], 4);
  EXPECT_EQ(four["ray_march"]["step_count"], own["ray_march"]["step_count"]);
  EXPECT_EQ(four["config_vars"]["r_ssao_ray_count"], 4);
  const json steps = rayMarch({"--set", "r_ssao_step_count=12", "--set", "r_ssao_ray_count=0"});
  EXPECT_EQ(steps["ray_march"]["ray_count"], method.ray_count);
  EXPECT_EQ(steps["ray_march"]["step_count"], 12);
  EXPECT_EQ(own["ray_march"]["near_step_count"], method.near_step_count);
  const json no_near = rayMarch({"--set", "r_ssao_near_step_count=-1"});
  EXPECT_EQ(no_near["ray_march"]["near_step_count"], 0);
  EXPECT_EQ(no_near["config_vars"]["r_ssao_near_step_count"], -1);
  // The first look: on by default where the rays are many enough, off on request or with the
  // optimized pattern's four.
  EXPECT_EQ(own["ray_march"]["first_look"], true);
  EXPECT_EQ(own["config_vars"]["r_ssao_first_look"], 1);
  const json no_look = rayMarch({"--set", "r_ssao_first_look=0"});
  EXPECT_EQ(no_look["ray_march"]["first_look"], false);
  EXPECT_EQ(no_look["config_vars"]["r_ssao_first_look"], 0);
  EXPECT_EQ(rayMarch({"--set", "r_optimized_ssao=1"})["ray_march"]["first_look"], false);
  expectError(ssao({"render", kBlenderExr.string(), "-o", p("bad_look.exr"), "--set",
                    "r_ssao_first_look=x"}),
              2, "r_ssao_first_look", {"bad_look.exr"});
  expectError(ssao({"render", kBlenderExr.string(), "-o", p("bad_near.exr"), "--set",
                    "r_ssao_near_step_count=" + std::to_string(kMaxNearStepCount + 1)}),
              2, "r_ssao_near_step_count", {"bad_near.exr"});
  expectError(ssao({"render", kBlenderExr.string(), "-o", p("bad.exr"), "--set",
                    "r_ssao_ray_count=" + std::to_string(kMaxRayCount + 1)}),
              2, "r_ssao_ray_count", {"bad.exr"});
}

TEST_F(CliSettings, SetsApplyOnTopOfPreset) {
  const RunResult r = ssao({"render", kBlenderExr.string(), "-o", p("out.exr"), "--set", "Radius=2",
                            "--set", "BlurPassCount=0", "--preset", "hq", "--report", p("r.json")});
  expectSuccess(r);
  ASSERT_TRUE(fs::exists(path("r.json")));
  const json report = readJson(path("r.json"));
  EXPECT_EQ(report["preset"], "hq");
  const json& settings = report["settings"];
  ASSERT_TRUE(settings.is_object());
  EXPECT_EQ(settings["Radius"], 2.0);
  EXPECT_EQ(settings["BlurPassCount"], 0.0);
  EXPECT_EQ(settings["DetailPathEnable"], 1.0);
  for (const SettingsFieldValue& field : settingsFields(kHQSSAOSettings)) {
    if (field.name == "Radius" || field.name == "BlurPassCount") continue;
    ASSERT_TRUE(settings.contains(field.name)) << field.name;
    EXPECT_EQ(settings[field.name].get<double>(), field.value) << field.name;
  }
}

}  // namespace
}  // namespace ssao
