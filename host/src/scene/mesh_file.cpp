#include "scene/mesh_file.hpp"

#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <assimp/Importer.hpp>
#include <cmath>
#include <filesystem>
#include <system_error>

#include "ssao/error.hpp"

namespace ssao::scene {
namespace {

bool finite(const aiVector3D& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

}  // namespace

Mesh readMeshFile(const std::string& path) {
  const auto fail = [&](const std::string& what) -> Error {
    return Error("mesh '" + path + "': " + what);
  };
  std::error_code error;
  const auto status = std::filesystem::status(path, error);
  if (error || !std::filesystem::exists(status)) throw fail("no such file");
  if (!std::filesystem::is_regular_file(status)) throw fail("not a regular file");
  const auto bytes = std::filesystem::file_size(path, error);
  if (error) throw fail("cannot read its size");
  if (bytes > kMaxMeshFileBytes)
    throw fail(std::to_string(bytes) + " bytes; at most " + std::to_string(kMaxMeshFileBytes) +
               " are read");

  Assimp::Importer importer;
  // Points and lines have no surface: dropped, not turned into degenerate triangles.
  importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE,
                              aiPrimitiveType_POINT | aiPrimitiveType_LINE);
  const aiScene* file =
      importer.ReadFile(path, aiProcess_Triangulate | aiProcess_JoinIdenticalVertices |
                                  aiProcess_SortByPType | aiProcess_PreTransformVertices);
  if (file == nullptr) throw fail(importer.GetErrorString());

  Mesh mesh;
  bool every_part_has_normals = true;
  size_t triangles = 0;
  for (unsigned m = 0; m < file->mNumMeshes; ++m) {
    const aiMesh& part = *file->mMeshes[m];
    every_part_has_normals = every_part_has_normals && part.HasNormals();
    triangles += part.mNumFaces;
  }
  if (triangles > kMaxMeshTriangles)
    throw fail(std::to_string(triangles) + " triangles; at most " +
               std::to_string(kMaxMeshTriangles) + " are allowed");
  for (unsigned m = 0; m < file->mNumMeshes; ++m) {
    const aiMesh& part = *file->mMeshes[m];
    const unsigned base = static_cast<unsigned>(mesh.vertices.size());
    for (unsigned v = 0; v < part.mNumVertices; ++v) {
      const aiVector3D& p = part.mVertices[v];
      if (!finite(p)) throw fail("a vertex is not finite");
      mesh.vertices.emplace_back(p.x, p.y, p.z);
      if (every_part_has_normals) {
        const aiVector3D& n = part.mNormals[v];
        const glm::vec3 normal(n.x, n.y, n.z);
        // A zero or broken normal falls back to the facet's (see RayScene::intersect).
        mesh.normals.push_back(finite(n) && glm::length(normal) > 0.0f ? glm::normalize(normal)
                                                                       : glm::vec3(0.0f));
      }
    }
    for (unsigned f = 0; f < part.mNumFaces; ++f) {
      const aiFace& face = part.mFaces[f];
      if (face.mNumIndices != 3) continue;
      mesh.triangles.emplace_back(base + face.mIndices[0], base + face.mIndices[1],
                                  base + face.mIndices[2]);
    }
  }
  if (mesh.triangles.empty()) throw fail("no triangles");
  return mesh;
}

}  // namespace ssao::scene
