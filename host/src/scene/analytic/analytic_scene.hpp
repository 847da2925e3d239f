#pragma once
#include <glm/glm.hpp>
#include <vector>

#include "ssao/camera.hpp"
#include "ssao/gbuffer.hpp"

// Tiny analytic G-buffers for the tests and the bench: planes (optionally clipped to a
// half-space) and spheres, ray cast exactly per pixel centre. Not a renderer: just enough
// geometry to know the right answer.
namespace ssao::testing {

struct Plane {
  glm::vec3 point;
  glm::vec3 normal;
  glm::vec4 keep{0.0f};  // keep points with dot(keep.xyz, p) + keep.w >= 0; zero = keep all
};

struct Sphere {
  glm::vec3 centre;
  float radius;
};

struct AnalyticScene {
  std::vector<Plane> planes;
  std::vector<Sphere> spheres;
};

// Camera at `eye` looking at `target`, +Y up (Blender convention: looks down -Z).
Camera lookAt(const glm::vec3& eye, const glm::vec3& target, float fov_x_deg);

// Depth (planar; 1e10 where nothing is hit, Cycles' sky) and world-space normals facing the
// camera.
GBuffer renderGBuffer(const AnalyticScene& scene, const Camera& camera, int width, int height);

// World position seen at pixel centre (x, y) with planar depth d.
glm::vec3 worldPosition(const Camera& camera, int width, int height, int x, int y, float d);

}  // namespace ssao::testing
