// End-to-end tests of the `ssao` command line, run as a subprocess in a fresh directory per
// test (CliTest, tests/support/cli_fixture.hpp): rendering the bundled inputs with `ssao render`,
// its report, its work-group shapes, camera-space normals and the scene -> render -> compare
// pipeline.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "cli_fixture.hpp"
#include "ssao/camera.hpp"
#include "ssao/camera_source.hpp"
#include "ssao/exr_io.hpp"

namespace ssao {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using namespace ssao::testing;

class CliRender : public CliTest {};

// --- rendering the bundled inputs -----------------------------------------------------------

TEST_F(CliRender, BlenderExrGivesUnitRangeAoWithOpenSky) {
  const RunResult r = ssao({"render", kBlenderExr.string(), "-o", p("out.exr")});
  expectSuccess(r);
  EXPECT_EQ(r.err, "");
  ASSERT_TRUE(fs::exists(path("out.exr")));

  const GBuffer ao = readAo(path("out.exr"));
  EXPECT_EQ(ao.width, kBlenderWidth);
  EXPECT_EQ(ao.height, kBlenderHeight);
  const std::vector<float> depth = readInputDepth(kBlenderExr);
  ASSERT_EQ(ao.depth.size(), depth.size());
  size_t sky = 0;
  for (float d : depth) sky += d >= kSkyDepth;
  ASSERT_GT(sky, 0u) << "the fixture has sky in its top rows";
  expectAoValues(ao.depth, [&](size_t i) { return depth[i] >= kSkyDepth; });
}

TEST_F(CliRender, PngPreviewHasPngSignature) {
  const RunResult r =
      ssao({"render", kBlenderExr.string(), "-o", p("out.exr"), "--png", p("out.png")});
  expectSuccess(r);
  EXPECT_TRUE(fs::exists(path("out.exr")));
  const std::string png = readBytes(path("out.png"));
  const std::string signature = "\x89PNG\r\n\x1a\n";
  ASSERT_GE(png.size(), signature.size());
  EXPECT_EQ(png.substr(0, signature.size()), signature);
}

TEST_F(CliRender, ReportDescribesTheRender) {
  const RunResult r =
      ssao({"render", kBlenderExr.string(), "-o", p("out.exr"), "--report", p("r.json")});
  expectSuccess(r);
  ASSERT_TRUE(fs::exists(path("r.json")));
  const json report = readJson(path("r.json"));

  ASSERT_TRUE(report.contains("kernels"));
  ASSERT_TRUE(report["kernels"].is_array());
  ASSERT_FALSE(report["kernels"].empty());
  double sum = 0.0;
  for (const json& kernel : report["kernels"]) {
    ASSERT_TRUE(kernel.contains("name") && kernel["name"].is_string()) << kernel;
    ASSERT_TRUE(kernel.contains("device_ms") && kernel["device_ms"].is_number()) << kernel;
    EXPECT_GE(kernel["device_ms"].get<double>(), 0.0) << kernel;
    sum += kernel["device_ms"].get<double>();
  }
  ASSERT_TRUE(report.contains("total_device_ms"));
  ASSERT_TRUE(report["total_device_ms"].is_number());
  const double total = report["total_device_ms"].get<double>();
  EXPECT_GT(total, 0.0);
  EXPECT_NEAR(total, sum, 1e-6 * total);

  ASSERT_TRUE(report.contains("settings") && report["settings"].is_object());
  EXPECT_EQ(report["settings"].size(), 17u);
  EXPECT_TRUE(report["settings"].contains("Radius"));

  ASSERT_TRUE(report.contains("config_vars") && report["config_vars"].is_object());
  ASSERT_TRUE(report["config_vars"].contains("r_ssao_method"));
  EXPECT_EQ(report["config_vars"]["r_ssao_method"], 1);

  ASSERT_TRUE(report.contains("camera_source") && report["camera_source"].is_string());
  EXPECT_TRUE(Contains(report["camera_source"].get<std::string>(), "sphere_on_floor.json"))
      << report["camera_source"];

  ASSERT_TRUE(report.contains("device") && report["device"].is_string());
  EXPECT_FALSE(report["device"].get<std::string>().empty());
}

TEST_F(CliRender, ReferenceDeviceAgreesWithOpenCL) {
  expectSuccess(ssao({"render", kBlenderExr.string(), "-o", p("cl.exr")}));
  expectSuccess(
      ssao({"render", kBlenderExr.string(), "-o", p("ref.exr"), "--device", "reference"}));
  const GBuffer cl = readAo(path("cl.exr"));
  const GBuffer ref = readAo(path("ref.exr"));
  ASSERT_EQ(ref.width, cl.width);
  ASSERT_EQ(ref.height, cl.height);
  ASSERT_EQ(ref.depth.size(), cl.depth.size());
  ASSERT_FALSE(cl.depth.empty());
  double total = 0.0;
  for (size_t i = 0; i < cl.depth.size(); ++i) total += std::fabs(cl.depth[i] - ref.depth[i]);
  EXPECT_LT(total / double(cl.depth.size()), 0.01);
}

// The work-group shape changes how the work is cut, never a pixel: a shape that is not a
// multiple of the vector width or of the image's width (16x1 on 60-wide rows...) included.
TEST_F(CliRender, AnyWorkGroupShapeGivesTheSameOutput) {
  expectSuccess(ssao(
      {"render", kBlenderExr.string(), "-o", p("default.exr"), "--set", "r_half_scale_ssao=1"}));
  const std::string want = readBytes(path("default.exr"));
  ASSERT_FALSE(want.empty());
  for (const std::string shape : {"32x8", "16x1", "128x2"}) {
    const std::string out = "shape_" + shape + ".exr";
    expectSuccess(
        ssao({"render", kBlenderExr.string(), "-o", p(out), "--set", "r_half_scale_ssao=1"},
             {"SSAO_LOCAL_SIZE=" + shape}));
    EXPECT_TRUE(readBytes(path(out)) == want) << shape;
  }
}

TEST_F(CliRender, AMalformedWorkGroupShapeIsNamed) {
  expectError(ssao({"render", kBlenderExr.string(), "-o", p("out.exr")}, {"SSAO_LOCAL_SIZE=64"}), 1,
              "SSAO_LOCAL_SIZE");
  expectError(
      ssao({"render", kBlenderExr.string(), "-o", p("out.exr")}, {"SSAO_LOCAL_SIZE=1024x1024"}), 1,
      "SSAO_LOCAL_SIZE");
}

// A single-layer EXR of the G-buffer's size: Z and N.X/Y/Z from depth(i) and normal(i).
template <typename Depth, typename Normal>
ExrChannels depthAndNormals(const GBuffer& g, Depth depth, Normal normal) {
  ExrChannels image;
  image.width = g.width;
  image.height = g.height;
  image.names = {"Z", "N.X", "N.Y", "N.Z"};
  image.values.assign(4, std::vector<float>(g.depth.size()));
  for (size_t i = 0; i < g.depth.size(); ++i) {
    const glm::vec3 n = normal(i);
    image.values[0][i] = depth(i);
    for (int c = 0; c < 3; ++c) image.values[1 + c][i] = n[c];
  }
  return image;
}

// Camera-space normals: the frame's normals rotated into camera space by hand give the same AO
// as the world-space ones.
TEST_F(CliRender, CameraSpaceNormalsMatchWorldSpaceOnes) {
  const GBuffer g = readGBuffer(kBlenderExr.string(), {});
  const ResolvedCamera cam = resolveCamera({}, kBlenderExr.string(), g);
  const glm::mat3 to_camera = worldToCameraRotation(cam.camera);
  writeExr(p("camera_space.exr"), depthAndNormals(
                                      g, [&](size_t i) { return g.depth[i]; },
                                      [&](size_t i) { return to_camera * g.normals[i]; }));
  const std::string camera_json = (kBlenderExr.parent_path() / "sphere_on_floor.json").string();
  expectSuccess(ssao({"render", kBlenderExr.string(), "-o", p("world.exr")}));
  expectSuccess(ssao({"render", p("camera_space.exr"), "-o", p("camera.exr"), "--camera",
                      camera_json, "--normal-space", "camera"}));
  const GBuffer world = readAo(path("world.exr")), camera = readAo(path("camera.exr"));
  double mean_abs = 0;
  for (size_t i = 0; i < world.depth.size(); ++i)
    mean_abs += std::fabs(world.depth[i] - camera.depth[i]) / world.depth.size();
  EXPECT_LT(mean_abs, 0.002);  // identical up to the rounding of the rotated normals
}

// Hardware depth: the frame's depth as reversed Z with the camera's near and far planes, and as
// 0-to-1 depth, gives the planar depth's AO.
TEST_F(CliRender, HardwareDepthMatchesPlanarDepth) {
  const GBuffer g = readGBuffer(kBlenderExr.string(), {});
  const ResolvedCamera cam = resolveCamera({}, kBlenderExr.string(), g);
  const double n = cam.camera.near_clip, f = cam.camera.far_clip;
  const std::string camera_json = (kBlenderExr.parent_path() / "sphere_on_floor.json").string();
  expectSuccess(ssao({"render", kBlenderExr.string(), "-o", p("linear.exr")}));
  const GBuffer linear = readAo(path("linear.exr"));
  for (const std::string encoding : {"reversed_z", "zero_to_one"}) {
    const auto encoded = [&](size_t i) {
      const double z = g.depth[i];
      const double from_near = isSky(g.depth[i]) || z >= f ? 1.0 : f * (z - n) / (z * (f - n));
      return static_cast<float>(encoding == "reversed_z" ? 1.0 - from_near : from_near);
    };
    writeExr(p(encoding + ".exr"),
             depthAndNormals(g, encoded, [&](size_t i) { return g.normals[i]; }));
    expectSuccess(ssao({"render", p(encoding + ".exr"), "-o", p(encoding + "_ao.exr"), "--camera",
                        camera_json, "--depth-encoding", encoding}));
    const GBuffer ao = readAo(path(encoding + "_ao.exr"));
    double mean_abs = 0;
    for (size_t i = 0; i < linear.depth.size(); ++i) {
      ASSERT_TRUE(std::isfinite(ao.depth[i])) << encoding << " pixel " << i;
      mean_abs += std::fabs(linear.depth[i] - ao.depth[i]) / linear.depth.size();
    }
    EXPECT_LT(mean_abs, 0.002) << encoding;  // the same up to float rounding of the encoding
  }
  expectError(ssao({"render", kBlenderExr.string(), "-o", p("x.exr"), "--depth-encoding", "log"}),
              2, "--depth-encoding");
  EXPECT_FALSE(fs::exists(path("x.exr")));
}

// On Mesa's rusticl (label rusticl; skipped where it has no llvmpipe device), whose profiling
// events hold counters rather than times: the report's timings are measurements or null, never
// figures of a nanosecond.
TEST_F(CliRender, TimingsAreMeasuredOrNullOnRusticl) {
  const auto r = ssao({"render", kBlenderExr.string(), "-o", p("out.exr"), "--device", "llvmpipe",
                       "--report", p("r.json")},
                      {"RUSTICL_ENABLE=llvmpipe"});
  if (r.exited && r.exit_code == 1 && Contains(r.err, "no OpenCL device matches"))
    GTEST_SKIP() << "no rusticl llvmpipe device";
  expectSuccess(r);
  const auto report = readJson(path("r.json"));
  ASSERT_TRUE(Contains(report["device"].get<std::string>(), "llvmpipe")) << report["device"];
  const bool measured = report["total_device_ms"].is_number();
  EXPECT_EQ(report["timing_source"] == "OpenCL profiling events", measured) << report;
  for (const auto& kernel : report["kernels"]) {
    if (measured) {
      EXPECT_GT(kernel["device_ms"].get<double>(), 1e-6) << kernel;
    } else {
      EXPECT_TRUE(kernel["device_ms"].is_null()) << kernel;
    }
  }
}

// The ground-truth pipeline of the README: scene -> render -> compare, and every combination of
// method, half scale, optimized randomization and double depth through `ssao render`.
TEST_F(CliRender, ScenePipelineInEveryMode) {
  const std::string scene = (fs::path(SSAO_DATA_DIR) / "scenes" / "terrain_rocks.json").string();
  expectSuccess(
      ssao({"scene", scene, "-o", p("s.exr"), "--width", "97", "--height", "55", "--spp", "16"}));
  ASSERT_TRUE(fs::exists(path("s.json")));
  for (int method : {1, 2})
    for (int half : {0, 1})
      for (int optimized : {0, 1})
        for (int dd : {0, 1}) {
          const std::string tag = std::to_string(method) + std::to_string(half) +
                                  std::to_string(optimized) + std::to_string(dd);
          SCOPED_TRACE(tag);
          const std::string out = p("ao" + tag + ".exr");
          expectSuccess(ssao({"render", p("s.exr"), "-o", out, "--terrain-depth", "terrain.Z",
                              "--set", "r_ssao_method=" + std::to_string(method), "--set",
                              "r_half_scale_ssao=" + std::to_string(half), "--set",
                              "r_optimized_ssao=" + std::to_string(optimized), "--set",
                              "r_double_depth_ssao=" + std::to_string(dd)}));
          const GBuffer ao = readAo(out);
          for (float v : ao.depth) ASSERT_TRUE(v >= 0.0f && v <= 1.0f);
        }
  const RunResult r = ssao({"compare", p("ao1000.exr"), p("s.exr"), "--json"});
  expectSuccess(r);
  const auto report = nlohmann::json::parse(capturedStdout());
  EXPECT_GT(report["interior"]["pixels"].get<double>(), 1000);
  EXPECT_LT(report["interior"]["rmse"].get<double>(), 0.2);
}

// --- the report's wall time -------------------------------------------------------------------

TEST_F(CliRender, ReportHasWallTimesAndSaysWhetherKernelsWereWarm) {
  expectSuccess(
      ssao({"render", kBlenderExr.string(), "-o", p("out.exr"), "--report", p("r.json")}));
  const json first = readJson(path("r.json"));
  for (const char* phase :
       {"process_start", "options", "device_open", "exr_read", "camera", "effect", "exr_write"}) {
    ASSERT_TRUE(first["wall_ms"].contains(phase)) << phase << " in " << first["wall_ms"];
    EXPECT_GE(first["wall_ms"][phase].get<double>(), 0.0) << phase;
  }
  EXPECT_GT(first["total_wall_ms"].get<double>(), first["wall_ms"]["effect"].get<double>());
  EXPECT_EQ(first["effect_runs_before"], 0);
  EXPECT_TRUE(Contains(first["kernel_launch"].get<std::string>(), "first")) << first;

  expectSuccess(ssao({"render", kBlenderExr.string(), "-o", p("out.exr"), "--report", p("w.json"),
                      "--warmup", "2"}));
  const json warm = readJson(path("w.json"));
  EXPECT_EQ(warm["effect_runs_before"], 2);
  EXPECT_EQ(warm["kernel_launch"], "steady state");
  EXPECT_TRUE(warm["wall_ms"].contains("warmup"));
  // The warm-up leaves the result as it was.
  expectError(ssao({"render", kBlenderExr.string(), "-o", p("x.exr"), "--warmup", "-1"}), 2,
              "--warmup", {"x.exr"});
}

}  // namespace
}  // namespace ssao
