#pragma once
#include <glm/glm.hpp>
#include <vector>

#include "scene/scene.hpp"

// Triangle meshes for the primitives Embree does not hold exactly: finite planes, boxes and
// terrain grids. (Infinite planes and spheres are exact: see ray_scene.cpp.)
namespace ssao::scene {

struct Mesh {
  std::vector<glm::vec3> vertices;
  std::vector<glm::uvec3> triangles;
  std::vector<glm::vec3> normals;  // per vertex, or empty: the facets' normals
};

Mesh rectangleMesh(const ScenePlane& plane);
Mesh boxMesh(const SceneBox& box);
// The terrain as a grid of n x n quads, two triangles each, vertices on the smooth surface.
Mesh terrainMesh(const SceneTerrain& terrain, int n);

// Rotation by Euler angles in degrees, about X first, then Y, then Z.
glm::mat3 eulerXYZ(const glm::vec3& degrees);

}  // namespace ssao::scene
