// Mesh primitives in scenes (a file read through Open Asset Import Library): a cube mesh gives
// the box primitive's G-buffer and truth, placement follows scale, rotation and centre, vertex
// normals are interpolated into the G-buffer, and bad files are one-line errors naming them.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "bytes.hpp"
#include "scene/mesh_file.hpp"
#include "scene/scene.hpp"
#include "ssao/effect.hpp"
#include "ssao/error.hpp"
#include "temp_dir.hpp"

namespace ssao {
namespace {

namespace fs = std::filesystem;
using testing::TempDir;

// A unit cube centred on the origin, no normals; `faces` are written as OBJ quads.
constexpr const char* kCubeObj = R"(# unit cube
v -0.5 -0.5 -0.5
v  0.5 -0.5 -0.5
v -0.5  0.5 -0.5
v  0.5  0.5 -0.5
v -0.5 -0.5  0.5
v  0.5 -0.5  0.5
v -0.5  0.5  0.5
v  0.5  0.5  0.5
f 1 3 4 2
f 5 6 8 7
f 1 2 6 5
f 3 7 8 4
f 1 5 7 3
f 2 4 8 6
)";

std::string sceneWith(const std::string& primitive) {
  return R"({"camera": {"position": [2.5, 3, 4], "target": [0, 0.4, 0], "fov_x_deg": 50},
             "ao_distance": 1.0, "primitives": [
             {"type": "plane", "id": 0, "point": [0, 0, 0], "normal": [0, 1, 0]}, )" +
         primitive + "]}";
}

SceneRender render(const Scene& scene) {
  SceneRenderOptions options;
  options.width = 80;
  options.height = 60;
  options.spp = 64;
  options.seed = 5;
  return renderScene(scene, options);
}

TEST(SceneMesh, ACubeMeshPlacedAsABoxGivesTheBoxsTruth) {
  TempDir dir;
  testing::writeBytes(dir / "cube.obj", kCubeObj);
  const std::string placement = R"("center": [0.2, 0.5, -0.1], "rotation_deg": [0, 30, 10], )";
  const Scene box = parseScene(
      sceneWith(R"({"type": "box", "id": 1, )" + placement + R"("size": [1.5, 1, 0.8]})"));
  const Scene mesh = parseScene(sceneWith(R"({"type": "mesh", "id": 1, "file": "cube.obj", )" +
                                          placement + R"("scale": [1.5, 1, 0.8]})"),
                                dir.str());
  ASSERT_EQ(mesh.meshes.size(), 1u);
  EXPECT_EQ(mesh.meshes[0].triangles.size(), 12u);
  EXPECT_TRUE(mesh.meshes[0].normals.empty());
  const SceneRender a = render(box), b = render(mesh);
  size_t differ = 0, on_box = 0;
  double ao = 0.0;
  for (size_t i = 0; i < a.depth.size(); ++i) {
    on_box += a.object_id[i] == 1.0f;
    // The two triangulations meet along other diagonals: a pixel on an edge may hit the other
    // face, and its AO rays then start elsewhere.
    if (std::fabs(a.depth[i] - b.depth[i]) > 1e-4f * a.depth[i] ||
        a.object_id[i] != b.object_id[i] || std::fabs(a.ny[i] - b.ny[i]) > 1e-4f)
      ++differ;
    ao += std::fabs(a.ao[i] - b.ao[i]) / a.ao.size();
  }
  EXPECT_GT(on_box, a.depth.size() / 20) << "the box is in view";
  EXPECT_LE(differ, a.depth.size() / 200);
  EXPECT_LT(ao, 0.002);
}

TEST(SceneMesh, VertexNormalsAreInterpolatedIntoTheGBuffer) {
  TempDir dir;
  // A floor-sized quad at y = 0.5 whose vertex normals lean towards +x at one end and -x at
  // the other: the G-buffer's normal turns across it while the facet stays flat.
  testing::writeBytes(dir / "bent.obj", R"(v -1 0.5 -1
v 1 0.5 -1
v 1 0.5 1
v -1 0.5 1
vn -0.6 0.8 0
vn 0.6 0.8 0
f 1//1 4//1 3//2 2//2
)");
  testing::writeBytes(dir / "flat.obj",
                      "v -1 0.5 -1\nv 1 0.5 -1\nv 1 0.5 1\nv -1 0.5 1\nf 1 4 3 2\n");
  const auto rendered = [&](const char* file) {
    return render(parseScene(
        sceneWith(std::string(R"({"type": "mesh", "id": 1, "center": [0, 0, 0], "file": ")") +
                  file + "\"}"),
        dir.str()));
  };
  const SceneRender bent = rendered("bent.obj"), flat = rendered("flat.obj");
  float lowest_x = 1.0f, highest_x = -1.0f;
  for (size_t i = 0; i < bent.depth.size(); ++i) {
    if (bent.object_id[i] != 1.0f) continue;
    ASSERT_NEAR(bent.nx[i] * bent.nx[i] + bent.ny[i] * bent.ny[i] + bent.nz[i] * bent.nz[i], 1.0f,
                1e-4f);
    EXPECT_NEAR(flat.ny[i], 1.0f, 1e-5f) << "no vertex normals: the facet's";
    lowest_x = std::min(lowest_x, bent.nx[i]);
    highest_x = std::max(highest_x, bent.nx[i]);
  }
  EXPECT_LT(lowest_x, -0.3f);
  EXPECT_GT(highest_x, 0.3f);
}

TEST(SceneMesh, PlyFilesAndASceneFilesDirectoryWork) {
  TempDir dir;
  fs::create_directories(dir / "parts");
  testing::writeBytes(dir / "parts" / "tri.ply", R"(ply
format ascii 1.0
element vertex 3
property float x
property float y
property float z
element face 1
property list uchar int vertex_indices
end_header
0 0 0
1 0 0
0 1 0
3 0 1 2
)");
  testing::writeBytes(dir / "s.json", sceneWith(R"({"type": "mesh", "id": 7, "center": [0, 0.1, 0],
                                          "scale": 2, "file": "parts/tri.ply"})"));
  const Scene scene = loadScene((dir / "s.json").string());
  ASSERT_EQ(scene.meshes.size(), 1u);
  EXPECT_EQ(scene.meshes[0].id, 7);
  ASSERT_EQ(scene.meshes[0].vertices.size(), 3u);
  EXPECT_FLOAT_EQ(scene.meshes[0].vertices[1].x, 2.0f);
  EXPECT_FLOAT_EQ(scene.meshes[0].vertices[2].y, 2.1f);
}

TEST(SceneMesh, BadFilesAreOneLineErrorsNamingTheFile) {
  TempDir dir;
  testing::writeBytes(dir / "garbage.obj", "\x01\x02\x03 not a mesh \xff");
  testing::writeBytes(dir / "empty.obj", "# nothing\n");
  testing::writeBytes(dir / "lines.obj", "v 0 0 0\nv 1 0 0\nl 1 2\n");
  testing::writeBytes(dir / "far.obj", "v 0 0 0\nv 1 0 0\nv 0 1e7 0\nf 1 2 3\n");
  fs::create_directories(dir / "a_directory.obj");
  {
    // Sparse: over the size limit without writing it.
    std::ofstream big(dir / "big.obj", std::ios::binary);
    big.seekp(static_cast<std::streamoff>(scene::kMaxMeshFileBytes));
    big.put('\n');
  }
  for (const char* file : {"missing.obj", "garbage.obj", "empty.obj", "lines.obj", "far.obj",
                           "a_directory.obj", "big.obj"}) {
    SCOPED_TRACE(file);
    const std::string json =
        sceneWith(std::string(R"({"type": "mesh", "center": [0, 0, 0], "file": ")") + file + "\"}");
    try {
      parseScene(json, dir.str());
      ADD_FAILURE() << "accepted";
    } catch (const Error& e) {
      const std::string message = e.what();
      EXPECT_NE(message.find("primitives[1] (mesh)"), std::string::npos) << message;
      EXPECT_NE(message.find(file), std::string::npos) << message;
      EXPECT_EQ(message.find('\n'), std::string::npos) << message;
    }
  }
  EXPECT_THROW(parseScene(sceneWith(R"({"type": "mesh", "center": [0, 0, 0]})"), dir.str()), Error);
  EXPECT_THROW(parseScene(sceneWith(R"({"type": "mesh", "center": [0, 0, 0], "file": "x.obj",
                                       "scale": 0})"),
                          dir.str()),
               Error);
}

}  // namespace
}  // namespace ssao
