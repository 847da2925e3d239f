#pragma once
#include <embree3/rtcore.h>

#include <glm/glm.hpp>
#include <mutex>
#include <string>
#include <vector>

#include "scene/scene.hpp"

// Embree scenes built from an ssao::Scene, with the two queries the renderer needs.
namespace ssao::scene {

// One Embree device; Embree's errors become ssao::Error.
class EmbreeDevice {
 public:
  explicit EmbreeDevice(int threads);  // threads for building; 0 = all
  ~EmbreeDevice();
  EmbreeDevice(const EmbreeDevice&) = delete;
  EmbreeDevice& operator=(const EmbreeDevice&) = delete;

  RTCDevice get() const { return device_; }
  // Throws ssao::Error if Embree reported an error since the last check.
  void check(const std::string& what);

 private:
  static void onError(void* self, RTCError code, const char* message);
  RTCDevice device_ = nullptr;
  std::mutex mutex_;
  std::string error_;
};

// Which of the scene's primitives a RayScene holds.
enum class TerrainLevel { None, Coarse, Fine };
struct RaySceneContent {
  bool others = true;  // planes, boxes, spheres and meshes
  TerrainLevel terrain = TerrainLevel::Coarse;
};

struct RayHit {
  float t = 0.0f;
  glm::vec3 normal{0.0f};  // unit geometric normal, on either side of the surface
  // What the G-buffer shows: a mesh's vertex normals interpolated, on the side of `normal`;
  // else `normal`.
  glm::vec3 shading_normal{0.0f};
  int id = -1;  // the primitive's id
};

class RayScene {
 public:
  RayScene(EmbreeDevice& device, const Scene& scene, const RaySceneContent& content);
  ~RayScene();
  RayScene(const RayScene&) = delete;
  RayScene& operator=(const RayScene&) = delete;

  // Nearest hit with t in [tnear, tfar] along org + t dir (dir need not be unit).
  bool intersect(RTCIntersectContext* context, const glm::vec3& org, const glm::vec3& dir,
                 float tnear, float tfar, RayHit* hit) const;
  // Whether anything lies on org + t dir for t in [0, tfar].
  bool occluded(RTCIntersectContext* context, const glm::vec3& org, const glm::vec3& dir,
                float tfar) const;

  int occludedCount(RTCIntersectContext* context, const glm::vec3& org, const glm::vec3* dirs,
                    int count, float tfar) const;

  struct InfinitePlane {
    glm::dvec3 point, normal;
    int id;
  };

 private:
  // The triangles and vertex normals of a mesh that has them (empty: the facets' normals).
  struct Shading {
    std::vector<glm::uvec3> triangles;
    std::vector<glm::vec3> normals;
  };
  void attach(RTCGeometry geometry, int id, Shading shading = {});
  bool planeBlocks(const glm::vec3& org, const glm::vec3& dir, float tfar) const;
  RTCDevice device_;
  RTCScene scene_ = nullptr;
  std::vector<int> ids_;          // primitive id by Embree geometry id
  std::vector<Shading> shading_;  // by Embree geometry id
  std::vector<InfinitePlane> planes_;
};

}  // namespace ssao::scene
