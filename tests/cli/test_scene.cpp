// `ssao scene` end to end: the built binary run as a subprocess in a fresh directory per test
// (CliTest, tests/support/cli_fixture.hpp), the EXR and camera it writes and the options and
// files it refuses.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "cli_fixture.hpp"
#include "ssao/camera.hpp"
#include "ssao/exr_io.hpp"

namespace ssao {
namespace {

namespace fs = std::filesystem;
using namespace ssao::testing;

const fs::path kScenes = kDataDir / "scenes";

class SceneCli : public CliTest {
 protected:
  // Runs `ssao scene ARGS...`, output captured in the test's directory.
  RunResult runCli(const std::vector<std::string>& args) const {
    std::vector<std::string> all = {"scene"};
    all.insert(all.end(), args.begin(), args.end());
    return ssao(all);
  }
};

TEST_F(SceneCli, WritesTheExrAndTheCameraBesideIt) {
  const std::string exr = p("floor.exr");
  const RunResult r = runCli({(kScenes / "contact.json").string(), "-o", exr, "--width", "40",
                              "--height", "24", "--spp", "4", "--seed", "3"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("40x24, 4 spp"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("Mrays/s"), std::string::npos) << r.out;
  EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << r.out;
  EXPECT_EQ(r.err, "");
  const Camera camera = cameraFromJson(readBytes(path("floor.json")));
  EXPECT_FLOAT_EQ(camera.fov_x_deg, 55.0f);
  const ExrChannels image = readExrChannels(exr, {"Z", "AO.Y", "terrain.Z"});
  EXPECT_EQ(image.width, 40);
  EXPECT_EQ(image.height, 24);
  for (const auto& entry : fs::directory_iterator(dir())) {
    EXPECT_EQ(entry.path().string().find(".partial"), std::string::npos) << entry.path();
  }
}

TEST_F(SceneCli, RefusesBadOptionsAndOverwritingTheScene) {
  const std::string scene = p("s.json");
  fs::copy_file(kScenes / "open_floor.json", scene);
  const std::string before = readBytes(scene);
  const std::string out = p("out.exr");

  // The camera JSON of s.exr would be s.json, the scene itself.
  RunResult r = runCli({scene, "-o", p("s.exr"), "--spp", "1"});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("scene file"), std::string::npos) << r.err;
  r = runCli({scene, "-o", scene});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("refusing to write over the scene file"), std::string::npos) << r.err;
  EXPECT_EQ(readBytes(scene), before);
  EXPECT_FALSE(fs::exists(path("s.exr")));

  for (const std::vector<std::string>& args : {std::vector<std::string>{scene},
                                               {"-o", out},
                                               {scene, "-o", out, "--spp", "0"},
                                               {scene, "-o", out, "--width", "abc"},
                                               {scene, "-o", out, "--seed", "-1"},
                                               {scene, "-o", out, "--frobnicate"},
                                               {scene, "-o", out, "--threads"}}) {
    r = runCli(args);
    EXPECT_EQ(r.exit_code, 2) << args.back() << ": " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  }
  // A finite number far out of range: the message gives the range.
  std::string text = before;
  const size_t at = text.find("\"ao_distance\"");
  ASSERT_NE(at, std::string::npos);
  text.replace(at, text.find_first_of(",}", at) - at, "\"ao_distance\": 1e308");
  std::ofstream(p("far.json")) << text;
  r = runCli({p("far.json"), "-o", out});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err,
            "ssao: scene '" + p("far.json") + "': \"ao_distance\" must be a number in (0, 1e6]\n");
  r = runCli({p("nope.json"), "-o", out});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("nope.json"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out));
}

// A scene with a mesh file beside it: rendered; a missing mesh is a one-line error naming it;
// an output that would replace the mesh is refused before anything is written.
TEST_F(SceneCli, MeshPrimitivesAreReadBesideTheScene) {
  writeBytes(path("tri.obj"), "v -1 0 -1\nv 1 0 -1\nv 0 0 1\nf 1 2 3\n");
  const std::string scene = p("s.json");
  writeBytes(scene, R"({"camera": {"position": [0, 2, 3], "target": [0, 0, 0], "fov_x_deg": 50},
    "ao_distance": 1, "primitives": [{"type": "mesh", "id": 3, "center": [0, 0, 0],
    "file": "tri.obj"}]})");
  RunResult r =
      runCli({scene, "-o", p("out.exr"), "--width", "32", "--height", "24", "--spp", "2"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const ExrChannels image = readExrChannels(p("out.exr"), {"id"});
  EXPECT_NE(std::find(image.values[0].begin(), image.values[0].end(), 3.0f), image.values[0].end())
      << "the mesh is in view";

  const std::string mesh = readBytes(path("tri.obj"));
  r = runCli({scene, "-o", p("tri.obj"), "--spp", "1"});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("refusing to write over the mesh file"), std::string::npos) << r.err;
  EXPECT_EQ(readBytes(path("tri.obj")), mesh);

  fs::remove(path("tri.obj"));
  r = runCli({scene, "-o", p("again.exr"), "--spp", "1"});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("tri.obj': no such file"), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_FALSE(fs::exists(path("again.exr")));
}

}  // namespace
}  // namespace ssao
