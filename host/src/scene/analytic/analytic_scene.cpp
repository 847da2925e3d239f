#include "analytic_scene.hpp"

#include <cmath>
#include <limits>

namespace ssao::testing {

Camera lookAt(const glm::vec3& eye, const glm::vec3& target, float fov_x_deg) {
  const glm::vec3 back = glm::normalize(eye - target);  // camera +Z
  glm::vec3 up_hint(0, 1, 0);
  if (std::fabs(glm::dot(up_hint, back)) > 0.999f) up_hint = glm::vec3(0, 0, 1);
  const glm::vec3 right = glm::normalize(glm::cross(up_hint, back));
  const glm::vec3 up = glm::cross(back, right);
  Camera c;
  c.fov_x_deg = fov_x_deg;
  c.cam_to_world =
      glm::mat4(glm::vec4(right, 0), glm::vec4(up, 0), glm::vec4(back, 0), glm::vec4(eye, 1));
  return c;
}

namespace {

glm::vec3 viewRay(const Camera& c, int width, int height, float px, float py) {
  const glm::vec2 scale = screenScale(c, width, height);
  const glm::vec2 ndc(2.0f * px / width - 1.0f, 1.0f - 2.0f * py / height);
  return {ndc.x * scale.x, ndc.y * scale.y, -1.0f};  // planar depth 1 along the axis
}

}  // namespace

glm::vec3 worldPosition(const Camera& c, int width, int height, int x, int y, float d) {
  const glm::vec3 v = viewRay(c, width, height, x + 0.5f, y + 0.5f) * d;
  return glm::vec3(c.cam_to_world * glm::vec4(v, 1.0f));
}

GBuffer renderGBuffer(const AnalyticScene& scene, const Camera& c, int width, int height) {
  GBuffer g;
  g.width = width;
  g.height = height;
  g.depth.assign(static_cast<size_t>(width) * height, 1e10f);
  g.normals.assign(g.depth.size(), glm::vec3(0.0f));
  const glm::vec3 eye(c.cam_to_world[3]);
  const glm::mat3 rot(c.cam_to_world);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      // Ray parameter t is planar depth because the view ray has z = -1.
      const glm::vec3 dir = rot * viewRay(c, width, height, x + 0.5f, y + 0.5f);
      float best = std::numeric_limits<float>::infinity();
      glm::vec3 normal(0.0f);
      for (const Plane& p : scene.planes) {
        const float denom = glm::dot(p.normal, dir);
        if (std::fabs(denom) < 1e-12f) continue;
        const float t = glm::dot(p.point - eye, p.normal) / denom;
        const glm::vec3 hit = eye + dir * t;
        if (t <= 0.0f || t >= best) continue;
        if (glm::dot(glm::vec3(p.keep), hit) + p.keep.w < 0.0f) continue;
        best = t;
        normal = denom < 0.0f ? p.normal : -p.normal;
      }
      for (const Sphere& s : scene.spheres) {
        const glm::vec3 oc = eye - s.centre;
        const float a = glm::dot(dir, dir), b = glm::dot(oc, dir);
        const float disc = b * b - a * (glm::dot(oc, oc) - s.radius * s.radius);
        if (disc < 0.0f) continue;
        const float t = (-b - std::sqrt(disc)) / a;
        if (t <= 0.0f || t >= best) continue;
        best = t;
        normal = glm::normalize(eye + dir * t - s.centre);
      }
      if (std::isfinite(best)) {
        g.depth[y * width + x] = best;
        g.normals[y * width + x] = normal;
      }
    }
  }
  return g;
}

}  // namespace ssao::testing
