#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "bytes.hpp"
#include "ssao/camera.hpp"
#include "ssao/camera_source.hpp"
#include "ssao/error.hpp"
#include "temp_dir.hpp"

namespace ssao {
namespace {

namespace fs = std::filesystem;

// A camera turned 90 degrees about +Y (it looks down world -X) and moved to (1, 2, 3).
constexpr const char* kTurnedCamera = R"({
  "fov_x_deg": 50.0,
  "cam_to_world": [[0, 0, 1, 1], [0, 1, 0, 2], [-1, 0, 0, 3], [0, 0, 0, 1]],
  "near": 0.1, "far": 200
})";

std::string withMatrix(const std::string& rows) {
  return R"({"fov_x_deg": 60, "cam_to_world": )" + rows + "}";
}

constexpr const char* kIdentityRows = "[[1,0,0,0],[0,1,0,0],[0,0,1,0],[0,0,0,1]]";

std::string errorOf(const std::string& json) {
  try {
    cameraFromJson(json);
  } catch (const Error& e) {
    return e.what();
  }
  return "(no error)";
}

void expectNear(const glm::vec3& a, const glm::vec3& b, float tolerance = 1e-5f) {
  EXPECT_NEAR(a.x, b.x, tolerance);
  EXPECT_NEAR(a.y, b.y, tolerance);
  EXPECT_NEAR(a.z, b.z, tolerance);
}

void expectNear(const glm::mat4& a, const glm::mat4& b, float tolerance = 1e-4f) {
  for (int c = 0; c < 4; ++c) {
    for (int r = 0; r < 4; ++r) EXPECT_NEAR(a[c][r], b[c][r], tolerance) << c << "," << r;
  }
}

TEST(CameraJson, ReadsRowsOfTheMatrix) {
  const Camera camera = cameraFromJson(kTurnedCamera);
  EXPECT_EQ(camera.projection, Camera::Projection::Perspective);
  EXPECT_FLOAT_EQ(camera.fov_x_deg, 50.0f);
  EXPECT_FLOAT_EQ(camera.near_clip, 0.1f);
  EXPECT_FLOAT_EQ(camera.far_clip, 200.0f);
  // The last column of the rows is the camera position; forward (-Z) maps to world -X.
  expectNear(glm::vec3(camera.cam_to_world * glm::vec4(0, 0, 0, 1)), {1, 2, 3});
  expectNear(glm::vec3(camera.cam_to_world * glm::vec4(0, 0, -1, 0)), {-1, 0, 0});
  expectNear(glm::vec3(camera.cam_to_world * glm::vec4(0, 1, 0, 0)), {0, 1, 0});
}

TEST(CameraJson, OptionalFieldsDefaultAndUnknownKeysAreIgnored) {
  const Camera camera =
      cameraFromJson(R"({"fov_x_deg": 40, "cam_to_world": )" + std::string(kIdentityRows) +
                     R"(, "lens_mm": 35, "comment": {"any": [1]}})");
  EXPECT_FLOAT_EQ(camera.fov_x_deg, 40.0f);
  EXPECT_FLOAT_EQ(camera.near_clip, Camera{}.near_clip);
  EXPECT_FLOAT_EQ(camera.far_clip, Camera{}.far_clip);
}

TEST(CameraJson, AcceptsNearlyOrthonormalRotation) {
  const std::string rows = "[[1.0002,0,0,0],[0,0.9999,0.0003,0],[0,0,1,0],[0,0,0,1]]";
  EXPECT_NO_THROW(cameraFromJson(withMatrix(rows)));
}

TEST(CameraJson, RoundTripsPerspective) {
  Camera camera = cameraFromJson(kTurnedCamera);
  camera.fov_x_deg = 39.6f;
  camera.near_clip = 0.05f;
  const std::string text = cameraToJson(camera);
  const Camera back = cameraFromJson(text);
  EXPECT_EQ(back.projection, camera.projection);
  EXPECT_EQ(back.fov_x_deg, camera.fov_x_deg);
  EXPECT_EQ(back.near_clip, camera.near_clip);
  EXPECT_EQ(back.far_clip, camera.far_clip);
  EXPECT_EQ(back.cam_to_world, camera.cam_to_world);
  // Numbers are written in their shortest exact form.
  EXPECT_NE(text.find("0.05,"), std::string::npos) << text;
  EXPECT_NE(text.find("39.6,"), std::string::npos) << text;
}

TEST(CameraJson, RoundTripsOrthographic) {
  const Camera camera =
      cameraFromJson(withMatrix(kIdentityRows)
                         .insert(1, R"("projection": "orthographic", "ortho_width": 12.5, )"));
  EXPECT_EQ(camera.projection, Camera::Projection::Orthographic);
  EXPECT_FLOAT_EQ(camera.ortho_width, 12.5f);
  const Camera back = cameraFromJson(cameraToJson(camera));
  EXPECT_EQ(back.projection, Camera::Projection::Orthographic);
  EXPECT_EQ(back.ortho_width, 12.5f);
  EXPECT_EQ(back.cam_to_world, camera.cam_to_world);
}

TEST(CameraJson, OrthographicNeedsNoFov) {
  const Camera camera = cameraFromJson(R"({"projection": "orthographic", "ortho_width": 3,
                                           "cam_to_world": )" +
                                       std::string(kIdentityRows) + "}");
  EXPECT_FLOAT_EQ(camera.ortho_width, 3.0f);
}

TEST(CameraJson, ErrorsNameTheField) {
  const std::string id = kIdentityRows;
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"{not json", "not valid JSON"},
      {"[1, 2]", "must be an object"},
      {R"({"cam_to_world": )" + id + "}", R"("fov_x_deg" is required)"},
      {R"({"fov_x_deg": 0, "cam_to_world": )" + id + "}",
       R"("fov_x_deg" must be a number in (0, 180))"},
      {R"({"fov_x_deg": 180, "cam_to_world": )" + id + "}", R"("fov_x_deg" must be a number)"},
      {R"({"fov_x_deg": "60", "cam_to_world": )" + id + "}", R"("fov_x_deg" must be a number)"},
      {R"({"fov_x_deg": true, "cam_to_world": )" + id + "}", R"("fov_x_deg" must be a number)"},
      {R"({"fov_x_deg": 60})", R"("cam_to_world" is required)"},
      {withMatrix("[[1,0,0,0],[0,1,0,0],[0,0,1,0]]"), R"("cam_to_world" must be 4 rows of 4)"},
      {withMatrix("[[1,0,0],[0,1,0],[0,0,1],[0,0,0]]"), R"("cam_to_world" must be 4 rows of 4)"},
      {withMatrix(R"([[1,0,0,0],[0,1,0,0],[0,0,1,"x"],[0,0,0,1]])"), R"("cam_to_world" must)"},
      {withMatrix("7"), R"("cam_to_world" must be 4 rows of 4)"},
      {withMatrix("[[2,0,0,0],[0,2,0,0],[0,0,2,0],[0,0,0,1]]"), "orthonormal"},
      {withMatrix("[[1,0.5,0,0],[0,1,0,0],[0,0,1,0],[0,0,0,1]]"), "orthonormal"},
      {withMatrix("[[1,0,0,0],[0,1,0,0],[0,0,-1,0],[0,0,0,1]]"), "reflection"},
      {withMatrix("[[1,0,0,0],[0,1,0,0],[0,0,1,0],[0,0,1,1]]"), "last row"},
      {R"({"fov_x_deg": 60, "near": -1, "cam_to_world": )" + id + "}", R"("near" must be)"},
      {R"({"fov_x_deg": 60, "near": 5, "far": 1, "cam_to_world": )" + id + "}", R"("far" must)"},
      {R"({"fov_x_deg": 60, "projection": "fisheye", "cam_to_world": )" + id + "}",
       R"("projection" must be "perspective" or "orthographic")"},
      {R"({"projection": "orthographic", "cam_to_world": )" + id + "}",
       R"("ortho_width" is required)"},
      {R"({"projection": "orthographic", "ortho_width": 0, "cam_to_world": )" + id + "}",
       R"("ortho_width" must be a number > 0)"},
      // Out of range: beyond a double (the parser's) or a float (what is used).
      {R"({"fov_x_deg": 1e999, "cam_to_world": )" + id + "}",
       R"("fov_x_deg" is out of range (1e999)"},
      {R"({"fov_x_deg": 60, "near": 1e39, "cam_to_world": )" + id + "}",
       R"("near" is out of range (1e+39; the largest is 3.4e38))"},
      {R"({"fov_x_deg": 60, "far": -1e999, "cam_to_world": )" + id + "}",
       R"("far" is out of range (-1e999)"},
      {withMatrix("[[1,0,0,0],[0,1,0,0],[0,0,1,1e400],[0,0,0,1]]"),
       R"("cam_to_world[2][3]" is out of range (1e400)"},
      {withMatrix("[[1,0,0,0],[0,1,0,0],[0,0,1,-1e39],[0,0,0,1]]"),
       R"("cam_to_world[2][3]" is out of range)"},
      {R"({"fov_x_deg": 60, "extra": {"deep": [0, 1e999]}, "cam_to_world": )" + id + "}",
       R"("extra.deep[1]" is out of range)"},
      {R"({"fov_x_deg": 60, "cam_to_world": [[1,0,0,0],[0,1,0,0] x)", R"(at "cam_to_world[2]")"},
      // In range as doubles, not as the floats kept (180, 0, 0 and far = near).
      {R"({"fov_x_deg": 179.99999999, "cam_to_world": )" + id + "}",
       R"("fov_x_deg" must be a number in (0, 180))"},
      {R"({"projection": "orthographic", "ortho_width": 1e-50, "cam_to_world": )" + id + "}",
       R"("ortho_width" must be a number > 0)"},
      {R"({"fov_x_deg": 60, "near": 1e-50, "cam_to_world": )" + id + "}", R"("near" must be)"},
      {R"({"fov_x_deg": 60, "near": 1, "far": 1.00000001, "cam_to_world": )" + id + "}",
       R"("far" must be a number greater than "near")"},
  };
  for (const auto& [json, expected] : cases) {
    SCOPED_TRACE(json);
    const std::string message = errorOf(json);
    EXPECT_EQ(message.rfind("camera JSON: ", 0), 0u) << message;
    EXPECT_NE(message.find(expected), std::string::npos) << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  }
}

TEST(CameraMath, WorldToCameraRotationInvertsTheCameraRotation) {
  const Camera camera = cameraFromJson(kTurnedCamera);
  const glm::mat3 world_to_camera = worldToCameraRotation(camera);
  expectNear(world_to_camera * glm::vec3(-1, 0, 0), {0, 0, -1});
  expectNear(world_to_camera * glm::vec3(0, 0, -1), {1, 0, 0});  // camera right is world -Z
  const glm::vec3 v(0.3f, -0.5f, 0.8f);
  expectNear(world_to_camera * (glm::mat3(camera.cam_to_world) * v), v);
}

TEST(CameraMath, ScreenScalePerspective) {
  Camera camera;
  camera.fov_x_deg = 90.0f;
  const glm::vec2 scale = screenScale(camera, 200, 100);
  EXPECT_NEAR(scale.x, 1.0f, 1e-6f);
  EXPECT_NEAR(scale.y, 0.5f, 1e-6f);
  camera.fov_x_deg = 60.0f;
  const glm::vec2 tall = screenScale(camera, 100, 300);
  EXPECT_NEAR(tall.x, std::tan(glm::radians(30.0f)), 1e-6f);
  EXPECT_NEAR(tall.y, 3.0f * std::tan(glm::radians(30.0f)), 1e-5f);
}

TEST(CameraMath, ScreenScaleOrthographic) {
  Camera camera;
  camera.projection = Camera::Projection::Orthographic;
  camera.ortho_width = 4.0f;
  const glm::vec2 scale = screenScale(camera, 200, 100);
  EXPECT_FLOAT_EQ(scale.x, 2.0f);
  EXPECT_FLOAT_EQ(scale.y, 1.0f);
  EXPECT_THROW(screenScale(camera, 0, 100), Error);
}

// --- resolveCamera -----------------------------------------------------------------------

class ResolveCamera : public ::testing::Test {
 protected:
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  void write(const std::string& name, const std::string& text) const {
    testing::writeBytes(path(name), text);
  }
  static std::string cameraWithFov(float fov) {
    return R"({"fov_x_deg": )" + std::to_string(fov) + R"(, "cam_to_world": )" + kIdentityRows +
           "}";
  }
  std::string errorOf(const CameraOptions& options, const std::string& input,
                      const GBuffer& gbuffer) const {
    try {
      resolveCamera(options, input, gbuffer);
    } catch (const Error& e) {
      return e.what();
    }
    return "(no error)";
  }

  testing::TempDir dir_;
};

TEST_F(ResolveCamera, CameraOptionComesFirst) {
  write("given.json", cameraWithFov(20));
  write("scene.json", cameraWithFov(30));
  GBuffer gbuffer;
  gbuffer.note = cameraWithFov(40);
  CameraOptions options;
  options.camera_file = path("given.json");
  options.fov_x = 50.0f;
  const ResolvedCamera resolved = resolveCamera(options, path("scene.exr"), gbuffer);
  EXPECT_FLOAT_EQ(resolved.camera.fov_x_deg, 20.0f);
  EXPECT_EQ(resolved.source, "--camera " + path("given.json"));
  EXPECT_TRUE(resolved.has_rotation);
}

TEST_F(ResolveCamera, FovOptionBeatsFilesAndGivesNoRotation) {
  write("scene.json", cameraWithFov(30));
  CameraOptions options;
  options.fov_x = 50.0f;
  const ResolvedCamera resolved = resolveCamera(options, path("scene.exr"), GBuffer{});
  EXPECT_FLOAT_EQ(resolved.camera.fov_x_deg, 50.0f);
  EXPECT_EQ(resolved.camera.projection, Camera::Projection::Perspective);
  EXPECT_EQ(resolved.camera.cam_to_world, glm::mat4(1.0f));
  EXPECT_EQ(resolved.source, "--fov-x");
  EXPECT_FALSE(resolved.has_rotation);
}

TEST_F(ResolveCamera, FovOptionOutOfRange) {
  CameraOptions options;
  options.fov_x = 180.0f;
  EXPECT_NE(errorOf(options, path("scene.exr"), GBuffer{}).find("--fov-x"), std::string::npos);
}

TEST_F(ResolveCamera, MissingCameraFileIsNamed) {
  CameraOptions options;
  options.camera_file = path("absent.json");
  const std::string message = errorOf(options, path("scene.exr"), GBuffer{});
  EXPECT_NE(message.find("absent.json"), std::string::npos) << message;
}

TEST_F(ResolveCamera, BesideJsonBeforeBesideCameraJsonBeforeNote) {
  GBuffer gbuffer;
  gbuffer.note = cameraWithFov(40);
  write("scene.camera.json", cameraWithFov(35));
  ResolvedCamera resolved = resolveCamera({}, path("scene.exr"), gbuffer);
  EXPECT_FLOAT_EQ(resolved.camera.fov_x_deg, 35.0f);
  EXPECT_EQ(resolved.source, path("scene.camera.json"));

  write("scene.json", cameraWithFov(30));
  resolved = resolveCamera({}, path("scene.exr"), gbuffer);
  EXPECT_FLOAT_EQ(resolved.camera.fov_x_deg, 30.0f);
  EXPECT_EQ(resolved.source, path("scene.json"));
  EXPECT_EQ(resolved.file, path("scene.json"));
  EXPECT_EQ(cameraFileFor({}, path("scene.exr")), path("scene.json"));
  EXPECT_TRUE(resolved.has_rotation);
}

TEST_F(ResolveCamera, BesideNameForOtherExtensions) {
  write("scene.data.json", cameraWithFov(31));
  write("upper.json", cameraWithFov(32));
  EXPECT_FLOAT_EQ(resolveCamera({}, path("scene.data"), GBuffer{}).camera.fov_x_deg, 31.0f);
  EXPECT_FLOAT_EQ(resolveCamera({}, path("upper.EXR"), GBuffer{}).camera.fov_x_deg, 32.0f);
}

TEST_F(ResolveCamera, InvalidBesideFileIsAnErrorNotSkipped) {
  write("scene.json", R"({"fov_x_deg": 500, "cam_to_world": )" + std::string(kIdentityRows) + "}");
  GBuffer gbuffer;
  gbuffer.note = cameraWithFov(40);
  const std::string message = errorOf({}, path("scene.exr"), gbuffer);
  EXPECT_NE(message.find(path("scene.json")), std::string::npos) << message;
  EXPECT_NE(message.find("\"fov_x_deg\""), std::string::npos) << message;
}

// A number out of range names the file (or the Note of which EXR) and the key.
TEST_F(ResolveCamera, OutOfRangeNumbersNameTheFileAndTheKey) {
  const std::string bad =
      R"({"fov_x_deg": 1e999, "cam_to_world": )" + std::string(kIdentityRows) + "}";
  write("scene.json", bad);
  std::string message = errorOf({}, path("scene.exr"), GBuffer{});
  EXPECT_EQ(message, "camera file '" + path("scene.json") +
                         "': \"fov_x_deg\" is out of range (1e999; the largest is 1.8e308)");
  fs::remove(path("scene.json"));
  GBuffer gbuffer;
  gbuffer.note = bad;
  message = errorOf({}, path("scene.exr"), gbuffer);
  EXPECT_EQ(message, "EXR Note attribute of '" + path("scene.exr") +
                         "': \"fov_x_deg\" is out of range (1e999; the largest is 1.8e308)");
  gbuffer.note = R"({"fov_x_deg": 1e999})";  // no camera matrix: not meant as the camera
  EXPECT_EQ(errorOf({}, path("scene.exr"), gbuffer).rfind("no camera", 0), 0u);
}

TEST_F(ResolveCamera, NoteIsUsedWhenNoFileIsBeside) {
  GBuffer gbuffer;
  gbuffer.note = cameraWithFov(40);
  const ResolvedCamera resolved = resolveCamera({}, path("scene.exr"), gbuffer);
  EXPECT_FLOAT_EQ(resolved.camera.fov_x_deg, 40.0f);
  EXPECT_EQ(resolved.source, "EXR Note attribute");
  EXPECT_EQ(resolved.file, "");
  EXPECT_TRUE(resolved.has_rotation);
}

TEST_F(ResolveCamera, NoCameraAtAll) {
  GBuffer gbuffer;
  gbuffer.note = "rendered on a Tuesday";  // not camera JSON: skipped
  EXPECT_EQ(errorOf({}, path("scene.exr"), gbuffer),
            "no camera: pass --camera FILE.json or --fov-x DEG, or put scene.json beside the "
            "input");
}

// The OpenEXR attributes of a Blender-convention camera: OpenEXR camera space looks down +Z.
glm::mat4 exrWorldToCamera(const glm::mat4& cam_to_world) {
  glm::mat4 flip(1.0f);
  flip[2][2] = -1.0f;
  return flip * glm::inverse(cam_to_world);
}

// RenderMan NDC of a centred perspective camera, scaled by k to show that only ratios count.
glm::mat4 perspectiveNdc(float fov_x_deg, float aspect, float k) {
  const float t = std::tan(glm::radians(fov_x_deg) * 0.5f);
  glm::mat4 m(0.0f);  // m[column][row]
  m[0][0] = k * 0.5f / t;
  m[2][0] = k * 0.5f;
  m[1][1] = -k * 0.5f / (t * aspect);
  m[2][1] = k * 0.5f;
  m[2][2] = k;
  m[2][3] = k;
  return m;
}

TEST_F(ResolveCamera, OpenExrAttributesPerspective) {
  const Camera expected = cameraFromJson(kTurnedCamera);
  GBuffer gbuffer;
  gbuffer.note = "not JSON";
  gbuffer.world_to_camera = exrWorldToCamera(expected.cam_to_world);
  gbuffer.world_to_ndc = perspectiveNdc(50.0f, 0.75f, 3.0f) * *gbuffer.world_to_camera;

  // A world point on the right edge of the image at 10 units in front of the camera.
  const glm::vec3 edge(1.0f - 10.0f, 2.0f, 3.0f - 10.0f * std::tan(glm::radians(25.0f)));
  const glm::vec4 ndc = *gbuffer.world_to_ndc * glm::vec4(edge, 1.0f);
  ASSERT_NEAR(ndc.x / ndc.w, 1.0f, 1e-5f);
  ASSERT_NEAR(ndc.y / ndc.w, 0.5f, 1e-5f);

  const ResolvedCamera resolved = resolveCamera({}, path("scene.exr"), gbuffer);
  EXPECT_EQ(resolved.camera.projection, Camera::Projection::Perspective);
  EXPECT_NEAR(resolved.camera.fov_x_deg, 50.0f, 1e-3f);
  expectNear(resolved.camera.cam_to_world, expected.cam_to_world);
  EXPECT_TRUE(resolved.has_rotation);
  EXPECT_NE(resolved.source.find("worldToCamera"), std::string::npos);
}

TEST_F(ResolveCamera, OpenExrAttributesOrthographic) {
  GBuffer gbuffer;
  gbuffer.world_to_camera = exrWorldToCamera(glm::mat4(1.0f));
  glm::mat4 ndc(0.0f);
  ndc[0][0] = 1.0f / 8.0f;  // x / width + 0.5
  ndc[3][0] = 0.5f;
  ndc[1][1] = -1.0f / 6.0f;
  ndc[3][1] = 0.5f;
  ndc[3][3] = 1.0f;
  gbuffer.world_to_ndc = ndc * *gbuffer.world_to_camera;
  const ResolvedCamera resolved = resolveCamera({}, path("scene.exr"), gbuffer);
  EXPECT_EQ(resolved.camera.projection, Camera::Projection::Orthographic);
  EXPECT_NEAR(resolved.camera.ortho_width, 8.0f, 1e-4f);
}

TEST_F(ResolveCamera, WorldToCameraAloneNeedsFov) {
  GBuffer gbuffer;
  gbuffer.world_to_camera = exrWorldToCamera(glm::mat4(1.0f));
  const std::string message = errorOf({}, path("scene.exr"), gbuffer);
  EXPECT_NE(message.find("worldToNDC"), std::string::npos) << message;
  EXPECT_NE(message.find("--fov-x"), std::string::npos) << message;
}

TEST_F(ResolveCamera, ScaledWorldToCameraIsRejected) {
  GBuffer gbuffer;
  gbuffer.world_to_camera = glm::mat4(2.0f);
  gbuffer.world_to_ndc = perspectiveNdc(50.0f, 1.0f, 1.0f);
  const std::string message = errorOf({}, path("scene.exr"), gbuffer);
  EXPECT_NE(message.find("worldToCamera"), std::string::npos) << message;
}

}  // namespace
}  // namespace ssao
