#pragma once
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <glm/glm.hpp>

#include "ssao/camera.hpp"

// Shared by the fuzz targets. Beyond crashes and sanitizer reports, a value the library
// accepted that breaks what it promises its callers is a finding too: abort() makes libFuzzer
// save the input.
namespace ssao::fuzz {

inline void require(bool ok, const char* what) {
  if (ok) return;
  std::fprintf(stderr, "broken invariant: %s\n", what);
  std::abort();
}

// Runs what must succeed on an accepted input; any exception is a finding.
template <typename F>
void mustSucceed(const char* what, F&& f) {
  try {
    f();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s threw: %s\n", what, e.what());
    std::abort();
  }
}

inline bool finite(const glm::mat4& m) {
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
      if (!std::isfinite(m[i][j])) return false;
  return true;
}

// What every camera the library hands out guarantees the kernels, as the floats they get.
inline void checkCamera(const Camera& c) {
  if (c.projection == Camera::Projection::Perspective)
    require(c.fov_x_deg > 0.0f && c.fov_x_deg < 180.0f, "fov_x_deg in (0, 180)");
  else
    require(c.ortho_width > 0.0f && std::isfinite(c.ortho_width), "ortho_width > 0");
  require(c.near_clip > 0.0f && c.far_clip > c.near_clip && std::isfinite(c.far_clip),
          "0 < near < far");
  require(finite(c.cam_to_world), "finite cam_to_world");
  const glm::vec2 scale = screenScale(c, 16, 9);
  require(scale.x > 0.0f && scale.y > 0.0f && std::isfinite(scale.x) && std::isfinite(scale.y),
          "positive, finite screen scale");
}

}  // namespace ssao::fuzz
