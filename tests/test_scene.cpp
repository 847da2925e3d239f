// The ground-truth scene renderer: scene JSON parsing, the G-buffer against the exact caster of
// the test support, the reference AO against closed forms, determinism, the terrain layers, the
// EXR it writes and every committed scene (`ssao scene` end to end: cli/test_scene.cpp).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "analytic_scene.hpp"
#include "bytes.hpp"
#include "scene/scene.hpp"
#include "ssao/effect.hpp"
#include "ssao/error.hpp"
#include "ssao/exr_io.hpp"
#include "temp_dir.hpp"

namespace ssao {
namespace {

namespace fs = std::filesystem;
using testing::readBytes;
using testing::TempDir;

const fs::path kScenes = fs::path(SSAO_DATA_DIR) / "scenes";

// A scene JSON with the given primitives (a JSON array's contents) and camera fields.
std::string sceneJson(const std::string& primitives,
                      const std::string& camera =
                          "\"position\": [0, 3, 5], \"target\": [0, 0.5, "
                          "0], \"fov_x_deg\": 60",
                      const std::string& extra = "\"ao_distance\": 1.0") {
  return "{\"camera\": {" + camera + "}, " + extra + ", \"primitives\": [" + primitives + "]}";
}

std::string parseError(const std::string& text) {
  try {
    parseScene(text);
  } catch (const Error& e) {
    return e.what();
  }
  return "(no error)";
}

// --- parsing ------------------------------------------------------------------------------

TEST(SceneParse, LargestValuesInRangeAreAccepted) {
  const Scene scene = parseScene(sceneJson(
      R"({"type": "plane", "id": 16777215, "point": [0, -1e6, 0], "normal": [0, 1, 0]},
         {"type": "sphere", "center": [0, 1, 0], "radius": 1e6})",
      "\"position\": [0, 3, 5], \"target\": [0, 0, 0], \"fov_x_deg\": 60", "\"ao_distance\": 1e6"));
  EXPECT_EQ(scene.planes.at(0).id, 16777215);
  EXPECT_EQ(scene.ao_distance, 1e6f);
}

TEST(SceneParse, ErrorsNameTheKey) {
  const std::string floor = R"({"type": "plane", "point": [0, 0, 0], "normal": [0, 1, 0]})";
  struct Case {
    std::string text, expected;
  };
  const std::vector<Case> cases = {
      {"{", "not valid JSON"},
      {"[]", "a scene must be a JSON object"},
      {R"({"ao_distance": 1, "primitives": []})", "\"camera\" is required"},
      {sceneJson(floor, "\"position\": [0, 3, 5], \"target\": [0, 0, 0]"),
       "camera: \"fov_x_deg\" is required"},
      {sceneJson(floor, "\"position\": [0, 3], \"target\": [0, 0, 0], \"fov_x_deg\": 60"),
       "camera: \"position\" must be 3 numbers"},
      {sceneJson(floor, "\"position\": [0, 3, 0], \"target\": [0, 0, 0], \"fov_x_deg\": 60"),
       "camera: \"up\" must not be parallel"},
      {sceneJson(floor, "\"position\": [0, 3, 5], \"target\": [0, 0, 0], \"fov_x_deg\": 200"),
       "camera: \"fov_x_deg\" must be"},
      {sceneJson(floor,
                 "\"position\": [0, 3, 5], \"target\": [0, 0, 0], \"fov_x_deg\": 60, "
                 "\"width\": 0"),
       "camera: \"width\" must be an integer"},
      {sceneJson(floor,
                 "\"position\": [0, 3, 5], \"target\": [0, 0, 0], \"fov_x_deg\": 60, "
                 "\"near\": 2, \"far\": 1"),
       "camera: \"far\" must be"},
      {sceneJson(floor, "\"position\": [0, 3, 5], \"target\": [0, 0, 0], \"fov_x_deg\": 60",
                 "\"no_distance\": 1"),
       "\"ao_distance\" is required"},
      {sceneJson(floor, "\"position\": [0, 3, 5], \"target\": [0, 0, 0], \"fov_x_deg\": 60",
                 "\"ao_distance\": -1"),
       "\"ao_distance\" must be a number in (0, 1e6]"},
      {R"({"camera": {"position": [0, 3, 5], "target": [0, 0, 0], "fov_x_deg": 60},
           "ao_distance": 1})",
       "\"primitives\" is required"},
      {sceneJson(floor + R"(, {"type": "box", "center": [0, 1, 0]})"),
       "primitives[1] (box): \"size\" is required"},
      {sceneJson(R"({"type": "box", "center": [0, 1, 0], "size": [1, 0, 1]})"),
       "primitives[0] (box): \"size\" must be 3 numbers in (0, 1e6]"},
      {sceneJson(R"({"type": "sphere", "center": [0, 1, 0], "radius": 0})"),
       "primitives[0] (sphere): \"radius\" must be a number in (0, 1e6]"},
      {sceneJson(R"({"type": "plane", "point": [0, 0, 0], "normal": [0, 0, 0]})"),
       "primitives[0] (plane): \"normal\" must not be zero"},
      {sceneJson(R"({"type": "plane", "point": [0, 0, 0], "normal": [0, 1, 0],
                     "size": [1, 1], "tangent": [0, 2, 0]})"),
       "primitives[0] (plane): \"tangent\" must not be along \"normal\""},
      {sceneJson(R"({"type": "plane", "id": -1, "point": [0, 0, 0], "normal": [0, 1, 0]})"),
       "primitives[0] (plane): \"id\" must be an integer"},
      {sceneJson(R"({"type": "plane", "id": 1.5, "point": [0, 0, 0], "normal": [0, 1, 0]})"),
       "primitives[0] (plane): \"id\" must be an integer"},
      {sceneJson(R"({"type": "cone"})"), "primitives[0]: \"type\" must be"},
      {sceneJson(R"({"center": [0, 0, 0]})"), "primitives[0]: \"type\" is required"},
      {sceneJson(R"(3)"), "primitives[0] must be an object"},
      {sceneJson(R"({"type": "terrain", "origin": [0, 0, 0], "size": [10, 10],
                     "tessellation": 16, "truth_tessellation": 8})"),
       "primitives[0] (terrain): \"truth_tessellation\" must be"},
      {sceneJson(R"({"type": "terrain", "origin": [0, 0, 0], "size": [10, 10],
                     "tessellation": 0})"),
       "primitives[0] (terrain): \"tessellation\" must be"},
      {sceneJson(R"({"type": "terrain", "origin": [0, 0, 0], "size": [10, 10],
                     "height": {"sines": [{"amplitude": 1, "wavelength": 0}]}})"),
       "primitives[0] (terrain): height.sines[0]: \"wavelength\" must be a number in (0, 1e6]"},
      {sceneJson(R"({"type": "terrain", "origin": [0, 0, 0], "size": [10, 10],
                     "height": {"sines": [{"wavelength": 3}]}})"),
       "height.sines[0]: \"amplitude\" is required"},
      // Finite but far out of range: the message gives the range.
      {sceneJson(floor, "\"position\": [0, 3, 5], \"target\": [0, 0, 0], \"fov_x_deg\": 60",
                 "\"ao_distance\": 1e308"),
       "\"ao_distance\" must be a number in (0, 1e6]"},
      {sceneJson(floor, "\"position\": [0, 3, 1e300], \"target\": [0, 0, 0], \"fov_x_deg\": 60"),
       "camera: \"position\" must be 3 numbers in [-1e6, 1e6]"},
      {sceneJson(R"({"type": "sphere", "center": [0, 1, 0], "radius": 2e6})"),
       "primitives[0] (sphere): \"radius\" must be a number in (0, 1e6]"},
      {sceneJson(R"({"type": "box", "center": [0, 1, 0], "size": [1, 1e300, 1]})"),
       "primitives[0] (box): \"size\" must be 3 numbers in (0, 1e6]"},
      {sceneJson(R"({"type": "plane", "point": [0, 0, 0], "normal": [0, 1e7, 0]})"),
       "primitives[0] (plane): \"normal\" must be 3 numbers in [-1e6, 1e6]"},
      {sceneJson(R"({"type": "terrain", "origin": [0, 0, 0], "size": [10, 1e9],
                     "height": {"sines": [{"amplitude": 1, "wavelength": 3}]}})"),
       "primitives[0] (terrain): \"size\" must be 2 numbers in (0, 1e6]"},
      {sceneJson(R"({"type": "terrain", "origin": [0, 0, 0], "size": [10, 10],
                     "height": {"sines": [{"amplitude": -1e200, "wavelength": 3}]}})"),
       "height.sines[0]: \"amplitude\" must be a number in [-1e6, 1e6]"},
      {sceneJson(R"({"type": "terrain", "origin": [0, 0, 0], "size": [10, 10],
                     "height": {"sines": [{"amplitude": 1, "wavelength": 3, "phase_deg": 1e300}]}})"),
       "height.sines[0]: \"phase_deg\" must be a number in [-1e6, 1e6]"},
      // Positive as doubles, 0 as the floats kept: no empty sphere, no division by zero.
      {sceneJson(R"({"type": "sphere", "center": [0, 0, 0], "radius": 1e-50})"),
       "primitives[0] (sphere): \"radius\" must be a number in (0, 1e6]"},
      {sceneJson(R"({"type": "terrain", "origin": [0, 0, 0], "size": [10, 10],
                     "height": {"sines": [{"amplitude": 1, "wavelength": 1e-50}]}})"),
       "height.sines[0]: \"wavelength\" must be a number in (0, 1e6]"},
      {sceneJson(floor, "\"position\": [0, 3, 5], \"target\": [0, 0, 0], \"fov_x_deg\": 60",
                 "\"ao_distance\": 1e-50"),
       "\"ao_distance\" must be a number in (0, 1e6]"},
  };
  for (const Case& c : cases) {
    const std::string message = parseError(c.text);
    EXPECT_NE(message.find(c.expected), std::string::npos)
        << "scene: " << c.text << "\nmessage: " << message << "\nexpected: " << c.expected;
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  }
}

TEST(SceneParse, LoadSceneNamesTheFile) {
  TempDir dir;
  try {
    loadScene((dir / "missing.json").string());
    FAIL() << "no error for a missing file";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("missing.json"), std::string::npos) << e.what();
  }
  std::ofstream(dir / "bad.json") << sceneJson(R"({"type": "sphere", "center": [0, 1, 0]})");
  try {
    loadScene((dir / "bad.json").string());
    FAIL() << "no error for a sphere without a radius";
  } catch (const Error& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("bad.json"), std::string::npos) << message;
    EXPECT_NE(message.find("primitives[0] (sphere): \"radius\" is required"), std::string::npos)
        << message;
  }
}

TEST(SceneParse, ReadsEveryFieldAndIgnoresUnknownKeys) {
  const Scene scene = parseScene(sceneJson(
      R"({"type": "plane", "id": 7, "point": [0, 0, 0], "normal": [0, 2, 0], "colour": "red"},
         {"type": "plane", "point": [0, 0, -3], "normal": [0, 0, 1], "size": [4, 2]},
         {"type": "box", "id": 3, "center": [1, 0.5, 0], "size": [1, 1, 2],
          "rotation_deg": [0, 30, 0]},
         {"type": "sphere", "center": [-1, 1, 0], "radius": 0.5},
         {"type": "terrain", "origin": [0, -1, 0], "size": [20, 10], "tessellation": 8,
          "height": {"sines": [{"amplitude": 0.5, "wavelength": 4, "direction_deg": 90,
                                "phase_deg": 90}]}})",
      R"("position": [0, 3, 5], "target": [0, 0.5, 0], "fov_x_deg": 50, "near": 0.1,
         "far": 300, "width": 320, "height": 200, "lens": "ignored")",
      R"("ao_distance": 0.75, "comment": "ignored too")"));
  EXPECT_EQ(scene.width, 320);
  EXPECT_EQ(scene.height, 200);
  EXPECT_FLOAT_EQ(scene.ao_distance, 0.75f);
  EXPECT_FLOAT_EQ(scene.camera.fov_x_deg, 50.0f);
  EXPECT_FLOAT_EQ(scene.camera.near_clip, 0.1f);
  EXPECT_FLOAT_EQ(scene.camera.far_clip, 300.0f);
  // The camera is the test support's lookAt (Y-up, looking down -Z).
  const Camera expected = testing::lookAt({0, 3, 5}, {0, 0.5f, 0}, 50.0f);
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r)
      EXPECT_NEAR(scene.camera.cam_to_world[c][r], expected.cam_to_world[c][r], 1e-6f);

  ASSERT_EQ(scene.planes.size(), 2u);
  EXPECT_EQ(scene.planes[0].id, 7);
  EXPECT_TRUE(scene.planes[0].infinite());
  EXPECT_FLOAT_EQ(scene.planes[0].normal.y, 1.0f);  // normalised
  EXPECT_EQ(scene.planes[1].id, 1);                 // default: the index in "primitives"
  EXPECT_FALSE(scene.planes[1].infinite());
  ASSERT_EQ(scene.boxes.size(), 1u);
  EXPECT_EQ(scene.boxes[0].id, 3);
  EXPECT_FLOAT_EQ(scene.boxes[0].rotation_deg.y, 30.0f);
  ASSERT_EQ(scene.spheres.size(), 1u);
  EXPECT_EQ(scene.spheres[0].id, 3);
  ASSERT_EQ(scene.terrains.size(), 1u);
  const SceneTerrain& t = scene.terrains[0];
  EXPECT_EQ(t.tessellation, 8);
  EXPECT_EQ(t.truth_tessellation, 512);  // default: max(512, 8 x tessellation)
  // Direction 90 degrees: the wave runs along +Z; a phase of 90 degrees puts a crest at z = 0.
  EXPECT_NEAR(terrainHeight(t, 3.0f, 0.0f), -0.5f, 1e-6f);
  EXPECT_NEAR(terrainHeight(t, 0.0f, 2.0f), -1.5f, 1e-6f);

  // cam_to_world rows instead of position/target.
  const Scene rows = parseScene(
      sceneJson(R"({"type": "plane", "point": [0, 0, 0], "normal": [0, 1, 0]})",
                R"("cam_to_world": [[1, 0, 0, 1], [0, 1, 0, 2], [0, 0, 1, 3], [0, 0, 0, 1]],
         "fov_x_deg": 40)"));
  EXPECT_FLOAT_EQ(rows.camera.cam_to_world[3][0], 1.0f);
  EXPECT_FLOAT_EQ(rows.camera.cam_to_world[3][1], 2.0f);
  EXPECT_FLOAT_EQ(rows.camera.cam_to_world[3][2], 3.0f);
  EXPECT_EQ(rows.width, 640);
  EXPECT_EQ(rows.height, 360);
}

// --- rendering ----------------------------------------------------------------------------

SceneRender render(const Scene& scene, int width, int height, int spp, unsigned seed = 1,
                   int threads = 0) {
  SceneRenderOptions options;
  options.width = width;
  options.height = height;
  options.spp = spp;
  options.seed = seed;
  options.threads = threads;
  return renderScene(scene, options);
}

TEST(SceneRender, OpenFloorIsUnoccluded) {
  const Scene scene = loadScene((kScenes / "open_floor.json").string());
  const SceneRender r = render(scene, 160, 90, 64);
  double sum = 0.0;
  float lowest = 1.0f;
  for (size_t i = 0; i < r.ao.size(); ++i) {
    ASSERT_FALSE(isSky(r.depth[i])) << "the open floor fills the view";
    sum += r.ao[i];
    lowest = std::min(lowest, r.ao[i]);
  }
  EXPECT_GE(sum / r.ao.size(), 0.999);
  EXPECT_GE(lowest, 0.99f);
}

TEST(SceneRender, GrazingFloorIsUnoccluded) {
  const Scene scene = loadScene((kScenes / "grazing_floor.json").string());
  const SceneRender r = render(scene, 160, 90, 64);
  int floor = 0;
  for (size_t i = 0; i < r.ao.size(); ++i) {
    if (isSky(r.depth[i])) {
      EXPECT_EQ(r.ao[i], 1.0f);
      continue;
    }
    ++floor;
    EXPECT_GE(r.ao[i], 0.99f) << "pixel " << i << " at depth " << r.depth[i];
  }
  EXPECT_GT(floor, 160 * 30);
}

// Cosine-weighted visibility within R of a point on a floor at distance x from an infinite
// wall standing on it (the 90 degree crease), a = x / R:
//   AO(a) = 1 - (acos(a) - a sqrt(1 - a^2)) / pi  for a < 1, and 1 beyond
// (with Malley's method, a ray is blocked iff its disk point's component towards the wall
// exceeds a; the blocked fraction is that disk segment's area over pi).
double creaseVisibility(double a) {
  if (a >= 1.0) return 1.0;
  return 1.0 - (std::acos(a) - a * std::sqrt(1.0 - a * a)) / M_PI;
}

TEST(SceneRender, CreaseMatchesTheAnalyticVisibility) {
  const Scene scene = loadScene((kScenes / "crease.json").string());
  ASSERT_FLOAT_EQ(scene.ao_distance, 1.0f);
  const int w = 320, h = 180;
  const SceneRender r = render(scene, w, h, 256);
  constexpr int kBins = 12;  // a in [0, 1.2) by 0.1
  std::vector<double> sum(kBins, 0.0), truth(kBins, 0.0), variance(kBins, 0.0), n(kBins, 0.0);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const size_t i = size_t(y) * w + x;
      if (r.object_id[i] != 0.0f) continue;  // the floor
      const glm::vec3 p = testing::worldPosition(r.camera, w, h, x, y, r.depth[i]);
      const double a = p.x / scene.ao_distance;
      const int bin = static_cast<int>(std::floor(a * 10.0));
      if (bin < 0 || bin >= kBins) continue;
      sum[bin] += r.ao[i];
      truth[bin] += creaseVisibility(a);
      variance[bin] += double(r.ao_stderr[i]) * r.ao_stderr[i];
      n[bin] += 1.0;
    }
  }
  for (int b = 0; b < kBins; ++b) {
    ASSERT_GT(n[b], 100) << "bin " << b;
    const double got = sum[b] / n[b], want = truth[b] / n[b];
    // The binomial standard error bounds the stratified estimate's; the floor of 0.005 covers
    // the per-pixel discretisation to 1/spp.
    const double sigma = std::sqrt(variance[b]) / n[b];
    EXPECT_NEAR(got, want, 4.0 * sigma + 0.005)
        << "a in [" << b / 10.0 << ", " << (b + 1) / 10.0 << "), n = " << n[b];
  }
  // Close to the wall a quarter-disk and more is blocked.
  EXPECT_LT(sum[0] / n[0], 0.6);
}

TEST(SceneRender, PlaneAndSphereMatchTheAnalyticGBuffer) {
  const Scene scene =
      parseScene(sceneJson(R"({"type": "plane", "point": [0, 0, 0], "normal": [0, 1, 0]},
                              {"type": "sphere", "center": [0, 1, 0], "radius": 1})"));
  const int w = 240, h = 135;
  const SceneRender r = render(scene, w, h, 1);
  testing::AnalyticScene analytic;
  analytic.planes.push_back({{0, 0, 0}, {0, 1, 0}});
  analytic.spheres.push_back({{0, 1, 0}, 1.0f});
  const GBuffer g = testing::renderGBuffer(analytic, r.camera, w, h);

  int sphere_pixels = 0;
  for (size_t i = 0; i < r.depth.size(); ++i) {
    ASSERT_FALSE(isSky(g.depth[i]));
    EXPECT_NEAR(r.depth[i], g.depth[i], 1e-3f * g.depth[i]) << "pixel " << i;
    const glm::vec3 n(r.nx[i], r.ny[i], r.nz[i]);
    EXPECT_NEAR(glm::length(n - g.normals[i]), 0.0f, 1e-3f) << "pixel " << i;
    sphere_pixels += r.object_id[i] == 1.0f;
  }
  EXPECT_GT(sphere_pixels, 1000);
}

// A top-down orthographic view, 4 units wide: image x is world x, image up is world -z.
std::string topDownCamera() {
  return R"("position": [0, 5, 0], "target": [0, 0, 0], "up": [0, 0, -1],
            "projection": "orthographic", "ortho_width": 4)";
}

glm::vec2 topDownWorld(int x, int y, int size) {
  return {(2.0f * (x + 0.5f) / size - 1.0f) * 2.0f, -(1.0f - 2.0f * (y + 0.5f) / size) * 2.0f};
}

TEST(SceneRender, BoxesAreRotatedAboutXThenYThenZ) {
  constexpr int kSize = 64;
  // A unit cube turned 45 degrees about Y is a diamond |x| + |z| < 0.707 seen from above.
  const Scene diamond = parseScene(sceneJson(
      R"({"type": "plane", "id": 0, "point": [0, 0, 0], "normal": [0, 1, 0]},
         {"type": "box", "id": 1, "center": [0, 0.5, 0], "size": [1, 1, 1],
          "rotation_deg": [0, 45, 0]})",
      topDownCamera()));
  const SceneRender r = render(diamond, kSize, kSize, 1);
  for (int y = 0; y < kSize; ++y) {
    for (int x = 0; x < kSize; ++x) {
      const size_t i = size_t(y) * kSize + x;
      const glm::vec2 p = topDownWorld(x, y, kSize);
      const float l1 = std::fabs(p.x) + std::fabs(p.y);
      if (l1 < 0.68f) {
        EXPECT_NEAR(r.depth[i], 4.0f, 1e-5f) << p.x << ", " << p.y;
      } else if (l1 > 0.74f) {
        EXPECT_NEAR(r.depth[i], 5.0f, 1e-5f) << p.x << ", " << p.y;
      }
    }
  }
  // A rod along X turned 90 degrees about X (no change) and then about Z stands upright; the
  // other order would lay it along Z.
  const Scene rod = parseScene(sceneJson(
      R"({"type": "plane", "id": 0, "point": [0, 0, 0], "normal": [0, 1, 0]},
         {"type": "box", "id": 1, "center": [0, 1, 0], "size": [2, 0.2, 0.2],
          "rotation_deg": [90, 0, 90]})",
      topDownCamera()));
  const SceneRender s = render(rod, kSize, kSize, 1);
  const size_t centre = size_t(kSize / 2) * kSize + kSize / 2;
  EXPECT_NEAR(s.depth[centre], 3.0f, 1e-5f);
  EXPECT_NEAR(s.depth[centre + 10 * kSize], 5.0f, 1e-5f);  // 0.6 units along +z: floor
  EXPECT_NEAR(s.ny[centre], 1.0f, 1e-5f);
}

TEST(SceneRender, IsDeterministicForASeed) {
  const Scene scene = loadScene((kScenes / "contact.json").string());
  const SceneRender a = render(scene, 96, 54, 16, 7, 1);
  const SceneRender b = render(scene, 96, 54, 16, 7, 2);  // the thread count does not matter
  const SceneRender c = render(scene, 96, 54, 16, 8, 2);
  EXPECT_EQ(a.ao, b.ao);
  EXPECT_EQ(a.depth, b.depth);
  EXPECT_NE(a.ao, c.ao);
  EXPECT_EQ(a.depth, c.depth);  // the seed only moves the AO rays
}

TEST(SceneRender, NonSquareSampleCountsAreUnbiased) {
  // Latin hypercube sampling for spp that is not a square: the crease at a = 0.5 still reads
  // its closed form.
  const Scene scene = loadScene((kScenes / "crease.json").string());
  const SceneRender r = render(scene, 160, 90, 250);
  double sum = 0.0, truth = 0.0, variance = 0.0, n = 0.0;
  for (int y = 0; y < r.height; ++y) {
    for (int x = 0; x < r.width; ++x) {
      const size_t i = size_t(y) * r.width + x;
      if (r.object_id[i] != 0.0f) continue;
      const glm::vec3 p = testing::worldPosition(r.camera, r.width, r.height, x, y, r.depth[i]);
      if (p.x < 0.3f || p.x > 0.7f) continue;
      sum += r.ao[i], truth += creaseVisibility(p.x), n += 1.0;
      variance += double(r.ao_stderr[i]) * r.ao_stderr[i];
    }
  }
  ASSERT_GT(n, 100);
  EXPECT_NEAR(sum / n, truth / n, 4.0 * std::sqrt(variance) / n + 0.005);
}

TEST(SceneRender, SizeOptionsKeepTheAspectRatio) {
  const Scene scene = loadScene((kScenes / "open_floor.json").string());
  const SceneRender r = render(scene, 64, 0, 1);
  EXPECT_EQ(r.width, 64);
  EXPECT_EQ(r.height, 36);
  EXPECT_THROW(render(scene, 64, 36, 0), Error);
}

TEST(SceneRender, TerrainDepthIsTheCoarseTerrainAlone) {
  const Scene scene = loadScene((kScenes / "terrain_rocks.json").string());
  ASSERT_EQ(scene.terrains.size(), 1u);
  const float terrain_id = static_cast<float>(scene.terrains[0].id);
  const SceneRender r = render(scene, 160, 90, 4);
  int terrain = 0, rocks = 0, sky = 0;
  for (size_t i = 0; i < r.depth.size(); ++i) {
    if (isSky(r.depth[i])) {
      EXPECT_EQ(r.terrain_depth[i], kSceneSkyDepth) << "pixel " << i;
      ++sky;
    } else if (r.object_id[i] == terrain_id) {
      EXPECT_NEAR(r.terrain_depth[i], r.depth[i], 1e-6f * r.depth[i]) << "pixel " << i;
      ++terrain;
    } else {
      EXPECT_GE(r.terrain_depth[i], r.depth[i]) << "a rock hides the terrain behind it";
      ++rocks;
    }
  }
  EXPECT_GT(terrain, 1000);
  EXPECT_GT(rocks, 50);
  EXPECT_GT(sky, 50);

  // Scenes without terrain have none.
  const SceneRender floor = render(loadScene((kScenes / "open_floor.json").string()), 32, 18, 1);
  for (float d : floor.terrain_depth) EXPECT_EQ(d, kSceneSkyDepth);
}

TEST(SceneRender, TerrainAoIsThatOfTheFineSurface) {
  // Only the G-buffer sees the coarse mesh: the reference AO, cast against the fine one, is the
  // same whatever the coarse tessellation, while the depth is not.
  Scene coarse = loadScene((kScenes / "terrain_rocks.json").string());
  coarse.terrains[0].truth_tessellation = 128;
  Scene fine = coarse;
  fine.terrains[0].tessellation = 128;
  const SceneRender a = render(coarse, 96, 54, 16);
  const SceneRender b = render(fine, 96, 54, 16);
  EXPECT_EQ(a.ao, b.ao);
  EXPECT_NE(a.depth, b.depth);
}

// --- against Cycles -----------------------------------------------------------------------

// The Blender fixtures' scenes (Z-up, see data/blender/README.md) rebuilt from primitives, with
// the fixture's camera: the reference AO must agree with Cycles' AO pass, an independent path
// tracer, up to the noise of both (512 and 64 samples) and Cycles' tessellated sphere. The
// RMSE bound is mostly noise; the mean difference is the bias.
void expectCyclesAgreement(const std::string& name, Scene scene, double max_bias, double max_rmse) {
  SCOPED_TRACE(name);
  const fs::path dir = fs::path(SSAO_DATA_DIR) / "blender";
  scene.camera = cameraFromJson(readBytes(dir / (name + ".json")));
  scene.ao_distance = 1.0f;
  const ExrChannels cycles =
      readExrChannels((dir / (name + ".exr")).string(), {"ViewLayer.Depth.Z", "ViewLayer.AO.R"});
  SceneRenderOptions options;
  options.width = cycles.width;
  options.height = cycles.height;
  options.spp = 64;
  const SceneRender r = renderScene(scene, options);
  const std::vector<float>& depth = cycles["ViewLayer.Depth.Z"];
  const std::vector<float>& ao = cycles["ViewLayer.AO.R"];
  double sum = 0.0, sum_sq = 0.0, n = 0.0;
  int depth_mismatches = 0;
  for (size_t i = 0; i < ao.size(); ++i) {
    if (isSky(depth[i]) || isSky(r.depth[i])) {
      depth_mismatches += isSky(depth[i]) != isSky(r.depth[i]);
      continue;
    }
    depth_mismatches += std::fabs(depth[i] - r.depth[i]) > 0.01f * depth[i];
    const double d = double(r.ao[i]) - ao[i];
    sum += d, sum_sq += d * d, n += 1.0;
  }
  ASSERT_GT(n, 0.5 * ao.size());
  // Silhouette pixels of the tessellated sphere.
  EXPECT_LT(depth_mismatches, 0.002 * ao.size());
  EXPECT_LT(std::fabs(sum / n), max_bias);
  EXPECT_LT(std::sqrt(sum_sq / n), max_rmse);
}

TEST(SceneCycles, SphereOnFloorMatchesCyclesAo) {
  Scene scene;
  scene.planes.push_back({0, {0, 0, 0}, {0, 0, 1}, {40, 40}, {1, 0, 0}});
  scene.spheres.push_back({1, {0, 0, 1}, 1.0f});
  expectCyclesAgreement("sphere_on_floor", scene, 0.003, 0.025);  // measured 0.0007, 0.016
}

TEST(SceneCycles, CreaseBoxMatchesCyclesAo) {
  Scene scene;
  scene.planes.push_back({0, {0, 0, 0}, {0, 0, 1}, {40, 40}, {1, 0, 0}});
  scene.planes.push_back({1, {0, 3, 10}, {0, -1, 0}, {40, 20}, {1, 0, 0}});
  scene.boxes.push_back({2, {0.6f, 2.5f, 0.4f}, {1.2f, 1.0f, 0.8f}, {0, 0, 0}});
  expectCyclesAgreement("crease_box", scene, 0.003, 0.025);  // measured 0.00002, 0.011
}

// --- output -------------------------------------------------------------------------------

TEST(SceneExr, WritesEveryChannelAndTheCameraNote) {
  TempDir dir;
  const Scene scene = loadScene((kScenes / "contact.json").string());
  const SceneRender r = render(scene, 48, 27, 4);
  const std::string path = (dir / "contact.exr").string();
  writeSceneExr(path, r);

  const std::vector<std::string> names = {"Z",  "N.X",       "N.Y",  "N.Z",
                                          "id", "terrain.Z", "AO.Y", "AO.stderr"};
  const ExrChannels image = readExrChannels(path, names);
  EXPECT_EQ(image.width, 48);
  EXPECT_EQ(image.height, 27);
  EXPECT_EQ(image["Z"], r.depth);
  EXPECT_EQ(image["N.X"], r.nx);
  EXPECT_EQ(image["N.Y"], r.ny);
  EXPECT_EQ(image["N.Z"], r.nz);
  EXPECT_EQ(image["id"], r.object_id);
  EXPECT_EQ(image["terrain.Z"], r.terrain_depth);
  EXPECT_EQ(image["AO.Y"], r.ao);
  EXPECT_EQ(image["AO.stderr"], r.ao_stderr);

  // What `ssao render` reads: Z and N.X/Y/Z detected, the camera from the Note.
  const GBuffer g = readGBuffer(path, ChannelRequest{});
  EXPECT_EQ(g.depth_channel, "Z");
  ASSERT_FALSE(g.normals.empty());
  const Camera camera = cameraFromJson(g.note);
  for (int c = 0; c < 4; ++c)
    for (int row = 0; row < 4; ++row)
      EXPECT_FLOAT_EQ(camera.cam_to_world[c][row], r.camera.cam_to_world[c][row]);
  EXPECT_FLOAT_EQ(camera.fov_x_deg, r.camera.fov_x_deg);
  const nlohmann::json note = nlohmann::json::parse(g.note);
  EXPECT_EQ(note.at("ao_distance").get<double>(), 1.0);
  EXPECT_EQ(note.at("spp").get<int>(), 4);
}

TEST(SceneFiles, EveryCommittedSceneRenders) {
  int count = 0;
  for (const auto& entry : fs::directory_iterator(kScenes)) {
    if (entry.path().extension() != ".json") continue;
    ++count;
    const std::string name = entry.path().filename().string();
    SCOPED_TRACE(name);
    Scene scene;
    ASSERT_NO_THROW(scene = loadScene(entry.path().string()));
    EXPECT_EQ(scene.width, 640);
    EXPECT_EQ(scene.height, 360);
    const SceneRender r = render(scene, 64, 36, 16);
    int hits = 0;
    for (size_t i = 0; i < r.depth.size(); ++i) {
      ASSERT_TRUE(std::isfinite(r.depth[i]) && r.depth[i] > 0.0f) << "pixel " << i;
      ASSERT_TRUE(r.ao[i] >= 0.0f && r.ao[i] <= 1.0f) << "pixel " << i;
      ASSERT_TRUE(r.ao_stderr[i] >= 0.0f && r.ao_stderr[i] <= 0.5f) << "pixel " << i;
      ASSERT_TRUE(std::isfinite(r.terrain_depth[i])) << "pixel " << i;
      const glm::vec3 n(r.nx[i], r.ny[i], r.nz[i]);
      if (isSky(r.depth[i])) {
        ASSERT_EQ(r.object_id[i], -1.0f);
        ASSERT_EQ(glm::length(n), 0.0f);
        ASSERT_EQ(r.ao[i], 1.0f);
        continue;
      }
      ++hits;
      ASSERT_GE(r.object_id[i], 0.0f);
      ASSERT_NEAR(glm::length(n), 1.0f, 1e-5f) << "pixel " << i;
      ASSERT_GE(r.depth[i], scene.camera.near_clip);
      ASSERT_LE(r.depth[i], scene.camera.far_clip);
    }
    EXPECT_GT(hits, static_cast<int>(r.depth.size()) / 4);
  }
  EXPECT_GE(count, 22);
}

}  // namespace
}  // namespace ssao
