// parseScene on arbitrary bytes: a scene or ssao::Error, and what it accepts holds the sizes,
// directions and camera the renderer relies on.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_check.hpp"
#include "ssao/effect.hpp"
#include "ssao/error.hpp"
#include "scene/scene.hpp"

namespace {

using ssao::fuzz::require;

bool finite(const glm::vec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}
bool unit(const glm::vec3& v) {
  return finite(v) && std::fabs(glm::length(v) - 1.0f) < 1e-3f;
}
bool positive(float v) {
  return v > 0.0f && std::isfinite(v);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace ssao;
  Scene scene;
  try {
    scene = parseScene(std::string(reinterpret_cast<const char*>(data), size));
  } catch (const Error&) {
    return 0;
  }
  fuzz::checkCamera(scene.camera);
  require(scene.width >= 1 && scene.width <= kMaxImageSide && scene.height >= 1 &&
              scene.height <= kMaxImageSide,
          "image size in [1, kMaxImageSide]");
  require(positive(scene.ao_distance), "ao_distance > 0");
  for (const ScenePlane& p : scene.planes) {
    require(finite(p.point) && unit(p.normal) && unit(p.tangent),
            "plane point, unit normal, tangent");
    require((p.size.x == 0.0f && p.size.y == 0.0f) || (positive(p.size.x) && positive(p.size.y)),
            "plane size: none (infinite) or > 0");
  }
  for (const SceneBox& b : scene.boxes)
    require(finite(b.center) && finite(b.rotation_deg) && positive(b.size.x) &&
                positive(b.size.y) && positive(b.size.z),
            "box center, rotation, size > 0");
  for (const SceneSphere& s : scene.spheres)
    require(finite(s.center) && positive(s.radius), "sphere center, radius > 0");
  for (const SceneTerrain& t : scene.terrains) {
    require(finite(t.origin) && positive(t.size.x) && positive(t.size.y),
            "terrain origin, size > 0");
    require(t.tessellation >= 1 && t.truth_tessellation >= t.tessellation, "terrain tessellation");
    for (const TerrainWave& w : t.waves)
      require(std::isfinite(w.amplitude) && positive(w.wavelength), "terrain wave: wavelength > 0");
    require(std::isfinite(terrainHeight(t, t.origin.x + 0.5f * t.size.x, t.origin.z)),
            "finite terrain height");
  }
  return 0;
}
