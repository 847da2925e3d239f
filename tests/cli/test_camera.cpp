// End-to-end tests of the `ssao` command line, run as a subprocess in a fresh directory per
// test (CliTest, tests/support/cli_fixture.hpp): where `ssao render` takes the camera from
// (the JSON beside the input, --camera, --fov-x, the EXR's Note) and what it says when there
// is none or it is out of range.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "cli_fixture.hpp"
#include "ssao/exr_io.hpp"

namespace ssao {
namespace {

namespace fs = std::filesystem;
using namespace ssao::testing;

class CliCamera : public CliTest {};

// --- camera -------------------------------------------------------------------------------

TEST_F(CliCamera, DepthOnlyWithFovRenders) {
  const RunResult r = ssao({"render", kDepthOnlyExr.string(), "-o", p("out.exr"), "--fov-x", "60"});
  expectSuccess(r);
  ASSERT_TRUE(fs::exists(path("out.exr")));
  const GBuffer ao = readAo(path("out.exr"));
  const std::vector<float> depth = readInputDepth(kDepthOnlyExr);
  ASSERT_EQ(ao.depth.size(), depth.size());
  expectAoValues(ao.depth, [&](size_t i) { return depth[i] >= kSkyDepth; });
}

TEST_F(CliCamera, DepthOnlyWithoutCameraFails) {
  copyIn(kDepthOnlyExr, "depth.exr");
  const RunResult r = ssao({"render", p("depth.exr"), "-o", p("out.exr")});
  expectError(r, 1, "camera");
}

TEST_F(CliCamera, WorldNormalsWithoutCameraRotationFail) {
  const RunResult r = ssao({"render", kBlenderExr.string(), "-o", p("out.exr"), "--fov-x", "60"});
  expectError(r, 1, "normals");
}

TEST_F(CliCamera, FovWithNoNormalsRenders) {
  const RunResult r =
      ssao({"render", kBlenderExr.string(), "-o", p("out.exr"), "--fov-x", "60", "--no-normals"});
  expectSuccess(r);
  EXPECT_TRUE(fs::exists(path("out.exr")));
}

// A number out of range in the camera JSON beside the input, given with --camera, or in the
// EXR's Note, or in a scene: one line naming the file and the key, not the parser's own text.
TEST_F(CliCamera, OutOfRangeNumbersNameTheFileAndTheKey) {
  copyIn(kBlenderExr, "in.exr");
  std::string camera = readBytes(kBlenderJson);
  const size_t far = camera.find("\"far\": ");
  ASSERT_NE(far, std::string::npos);
  camera.replace(far, camera.find_first_of(",}", far) - far, "\"far\": 1e999");
  writeBytes(path("in.json"), camera);
  RunResult r = ssao({"render", p("in.exr"), "-o", p("out.exr")});
  expectError(r, 1, "camera file '" + p("in.json") + "': \"far\" is out of range (1e999");
  r = ssao({"render", kBlenderExr.string(), "--camera", p("in.json"), "-o", p("out.exr")});
  expectError(r, 1, "camera file '" + p("in.json") + "': \"far\" is out of range (1e999");

  writeSingleChannelExr(p("note.exr"), 4, 4, std::vector<float>(16, 2.0f), "Z", camera);
  r = ssao({"render", p("note.exr"), "-o", p("out.exr")});
  expectError(r, 1, "EXR Note attribute of '" + p("note.exr") + "': \"far\" is out of range");

  writeBytes(path("scene.json"), R"({"camera": {"position": [0, 1, 5], "target": [0, 0, 0],
      "fov_x_deg": 50}, "ao_distance": 1, "primitives": [{"type": "sphere", "center": [0, 0, 0],
      "radius": 1e999}]})");
  r = ssao({"scene", p("scene.json"), "-o", p("out.exr")});
  expectError(r, 1, "scene '" + p("scene.json") + "': \"primitives[0].radius\" is out of range");
}

}  // namespace
}  // namespace ssao
