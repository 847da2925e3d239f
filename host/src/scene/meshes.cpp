#include "meshes.hpp"

#include <cmath>

namespace ssao::scene {

glm::mat3 eulerXYZ(const glm::vec3& degrees) {
  const glm::vec3 a = glm::radians(degrees);
  const float cx = std::cos(a.x), sx = std::sin(a.x);
  const float cy = std::cos(a.y), sy = std::sin(a.y);
  const float cz = std::cos(a.z), sz = std::sin(a.z);
  // glm matrices are built column by column.
  const glm::mat3 rx(1, 0, 0, 0, cx, sx, 0, -sx, cx);
  const glm::mat3 ry(cy, 0, -sy, 0, 1, 0, sy, 0, cy);
  const glm::mat3 rz(cz, sz, 0, -sz, cz, 0, 0, 0, 1);
  return rz * ry * rx;
}

Mesh rectangleMesh(const ScenePlane& plane) {
  const glm::vec3 u = plane.tangent * (0.5f * plane.size.x);
  const glm::vec3 v = glm::cross(plane.tangent, plane.normal) * (0.5f * plane.size.y);
  Mesh mesh;
  mesh.vertices = {plane.point - u - v, plane.point + u - v, plane.point + u + v,
                   plane.point - u + v};
  mesh.triangles = {{0, 1, 2}, {0, 2, 3}};
  return mesh;
}

Mesh boxMesh(const SceneBox& box) {
  const glm::mat3 rotation = eulerXYZ(box.rotation_deg);
  const glm::vec3 half = 0.5f * box.size;
  Mesh mesh;
  // Corner i has its x, y, z at +half where bit 0, 1, 2 of i is set.
  for (int i = 0; i < 8; ++i) {
    const glm::vec3 corner((i & 1) ? half.x : -half.x, (i & 2) ? half.y : -half.y,
                           (i & 4) ? half.z : -half.z);
    mesh.vertices.push_back(box.center + rotation * corner);
  }
  mesh.triangles = {{0, 2, 3}, {0, 3, 1},   // -z
                    {4, 5, 7}, {4, 7, 6},   // +z
                    {0, 1, 5}, {0, 5, 4},   // -y
                    {2, 6, 7}, {2, 7, 3},   // +y
                    {0, 4, 6}, {0, 6, 2},   // -x
                    {1, 3, 7}, {1, 7, 5}};  // +x
  return mesh;
}

Mesh terrainMesh(const SceneTerrain& terrain, int n) {
  Mesh mesh;
  const unsigned side = static_cast<unsigned>(n) + 1;
  mesh.vertices.reserve(size_t(side) * side);
  for (int j = 0; j <= n; ++j) {
    for (int i = 0; i <= n; ++i) {
      // From the integer index rather than accumulated, so rounding does not drift.
      const float x = terrain.origin.x + terrain.size.x * (static_cast<float>(i) / n - 0.5f);
      const float z = terrain.origin.z + terrain.size.y * (static_cast<float>(j) / n - 0.5f);
      mesh.vertices.emplace_back(x, terrainHeight(terrain, x, z), z);
    }
  }
  mesh.triangles.reserve(size_t(n) * n * 2);
  for (unsigned j = 0; j < static_cast<unsigned>(n); ++j) {
    for (unsigned i = 0; i < static_cast<unsigned>(n); ++i) {
      const unsigned a = j * side + i, b = a + 1, c = a + side + 1, d = a + side;
      mesh.triangles.emplace_back(a, b, c);
      mesh.triangles.emplace_back(a, c, d);
    }
  }
  return mesh;
}

}  // namespace ssao::scene
