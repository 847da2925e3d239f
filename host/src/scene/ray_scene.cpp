#include "ray_scene.hpp"

#include <cmath>

#include "meshes.hpp"
#include "ssao/error.hpp"

namespace ssao::scene {
namespace {

// Ray parameter where org + t dir meets the plane, in double: exact enough at any distance
// the far clip allows, where a huge tessellated quad would lose depth precision.
bool planeT(const RayScene::InfinitePlane& plane, const glm::vec3& org, const glm::vec3& dir,
            double* t) {
  const double denom = glm::dot(plane.normal, glm::dvec3(dir));
  if (denom == 0.0) return false;
  *t = glm::dot(plane.point - glm::dvec3(org), plane.normal) / denom;
  return true;
}

RTCGeometry meshGeometry(RTCDevice device, const std::vector<glm::vec3>& mesh_vertices,
                         const std::vector<glm::uvec3>& mesh_triangles) {
  RTCGeometry geometry = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
  auto* vertices = static_cast<float*>(rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_VERTEX, 0,
                                                               RTC_FORMAT_FLOAT3, 3 * sizeof(float),
                                                               mesh_vertices.size()));
  auto* indices = static_cast<unsigned*>(
      rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                              3 * sizeof(unsigned), mesh_triangles.size()));
  if (vertices == nullptr || indices == nullptr) {
    rtcReleaseGeometry(geometry);
    return nullptr;
  }
  for (size_t i = 0; i < mesh_vertices.size(); ++i)
    for (int k = 0; k < 3; ++k) vertices[3 * i + k] = mesh_vertices[i][k];
  for (size_t i = 0; i < mesh_triangles.size(); ++i)
    for (int k = 0; k < 3; ++k) indices[3 * i + k] = mesh_triangles[i][k];
  return geometry;
}

RTCGeometry meshGeometry(RTCDevice device, const Mesh& mesh) {
  return meshGeometry(device, mesh.vertices, mesh.triangles);
}

}  // namespace

EmbreeDevice::EmbreeDevice(int threads) {
  const std::string config = threads > 0 ? "threads=" + std::to_string(threads) : "";
  device_ = rtcNewDevice(config.c_str());
  if (device_ == nullptr)
    throw Error("cannot create the Embree device (error " +
                std::to_string(static_cast<int>(rtcGetDeviceError(nullptr))) + ")");
  rtcSetDeviceErrorFunction(device_, &EmbreeDevice::onError, this);
}

EmbreeDevice::~EmbreeDevice() {
  rtcReleaseDevice(device_);
}

void EmbreeDevice::onError(void* self, RTCError code, const char* message) {
  auto* device = static_cast<EmbreeDevice*>(self);
  std::lock_guard<std::mutex> lock(device->mutex_);
  if (device->error_.empty())
    device->error_ = std::string(message != nullptr ? message : "unknown error") + " (error " +
                     std::to_string(static_cast<int>(code)) + ")";
}

void EmbreeDevice::check(const std::string& what) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (error_.empty()) return;
  const std::string message = error_;
  error_.clear();
  throw Error("Embree failed " + what + ": " + message);
}

RayScene::RayScene(EmbreeDevice& device, const Scene& scene, const RaySceneContent& content)
    : device_(device.get()) {
  scene_ = rtcNewScene(device_);
  // Robust traversal is watertight: no primary ray slips between two triangles of a box or of
  // the terrain and reports the sky behind them.
  rtcSetSceneFlags(scene_, RTC_SCENE_FLAG_ROBUST);
  rtcSetSceneBuildQuality(scene_, RTC_BUILD_QUALITY_HIGH);

  if (content.others) {
    for (const ScenePlane& plane : scene.planes) {
      if (!plane.infinite()) {
        attach(meshGeometry(device_, rectangleMesh(plane)), plane.id);
        continue;
      }
      // Kept out of Embree: an unbounded primitive would sit at the top of every BVH
      // traversal, and the test is a dot product.
      planes_.push_back(InfinitePlane{glm::dvec3(plane.point),
                                      glm::normalize(glm::dvec3(plane.normal)), plane.id});
    }
    for (const SceneBox& box : scene.boxes) attach(meshGeometry(device_, boxMesh(box)), box.id);
    for (const SceneMesh& m : scene.meshes)
      attach(meshGeometry(device_, m.vertices, m.triangles), m.id,
             m.normals.empty() ? Shading{} : Shading{m.triangles, m.normals});
    for (const SceneSphere& sphere : scene.spheres) {
      // Embree's sphere points are exact spheres, not tessellations.
      RTCGeometry geometry = rtcNewGeometry(device_, RTC_GEOMETRY_TYPE_SPHERE_POINT);
      auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(
          geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT4, 4 * sizeof(float), 1));
      if (v != nullptr) {
        v[0] = sphere.center.x, v[1] = sphere.center.y, v[2] = sphere.center.z;
        v[3] = sphere.radius;
      }
      attach(geometry, sphere.id);
    }
  }
  if (content.terrain != TerrainLevel::None) {
    for (const SceneTerrain& terrain : scene.terrains) {
      const int n = content.terrain == TerrainLevel::Coarse ? terrain.tessellation
                                                            : terrain.truth_tessellation;
      attach(meshGeometry(device_, terrainMesh(terrain, n)), terrain.id);
    }
  }
  rtcCommitScene(scene_);
  device.check("to build the scene");
}

RayScene::~RayScene() {
  rtcReleaseScene(scene_);
}

bool RayScene::planeBlocks(const glm::vec3& org, const glm::vec3& dir, float tfar) const {
  for (const InfinitePlane& plane : planes_) {
    // t = num / denom in [0, tfar], without the division.
    const double num = glm::dot(plane.point - glm::dvec3(org), plane.normal);
    const double denom = glm::dot(plane.normal, glm::dvec3(dir));
    if (denom > 0.0 ? (num >= 0.0 && num <= tfar * denom)
                    : (denom < 0.0 && num <= 0.0 && num >= tfar * denom))
      return true;
  }
  return false;
}

void RayScene::attach(RTCGeometry geometry, int id, Shading shading) {
  if (geometry == nullptr) return;  // the device error is reported by the caller's check
  rtcCommitGeometry(geometry);
  const unsigned geom_id = rtcAttachGeometry(scene_, geometry);
  rtcReleaseGeometry(geometry);
  if (geom_id >= ids_.size()) ids_.resize(geom_id + 1, -1);
  ids_[geom_id] = id;
  if (!shading.normals.empty()) {
    if (geom_id >= shading_.size()) shading_.resize(geom_id + 1);
    shading_[geom_id] = std::move(shading);
  }
}

bool RayScene::intersect(RTCIntersectContext* context, const glm::vec3& org, const glm::vec3& dir,
                         float tnear, float tfar, RayHit* hit) const {
  RTCRayHit rh;
  rh.ray.org_x = org.x, rh.ray.org_y = org.y, rh.ray.org_z = org.z;
  rh.ray.dir_x = dir.x, rh.ray.dir_y = dir.y, rh.ray.dir_z = dir.z;
  rh.ray.tnear = tnear;
  rh.ray.tfar = tfar;
  rh.ray.time = 0.0f;
  rh.ray.mask = ~0u;
  rh.ray.id = 0;
  rh.ray.flags = 0;
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  if (!ids_.empty()) rtcIntersect1(scene_, context, &rh);
  bool found = rh.hit.geomID != RTC_INVALID_GEOMETRY_ID;
  if (found) {
    hit->t = rh.ray.tfar;
    hit->normal = glm::normalize(glm::vec3(rh.hit.Ng_x, rh.hit.Ng_y, rh.hit.Ng_z));
    hit->shading_normal = hit->normal;
    hit->id = rh.hit.geomID < ids_.size() ? ids_[rh.hit.geomID] : -1;
    if (rh.hit.geomID < shading_.size() && !shading_[rh.hit.geomID].normals.empty()) {
      const Shading& s = shading_[rh.hit.geomID];
      const glm::uvec3& tri = s.triangles[rh.hit.primID];
      const float u = rh.hit.u, v = rh.hit.v;
      const glm::vec3 n =
          (1.0f - u - v) * s.normals[tri.x] + u * s.normals[tri.y] + v * s.normals[tri.z];
      // A file's normals may face either way, or cancel out: the facet's side decides.
      if (glm::length(n) > 1e-6f)
        hit->shading_normal = glm::normalize(glm::dot(n, hit->normal) < 0.0f ? -n : n);
    }
  }
  for (const InfinitePlane& plane : planes_) {
    double t;
    if (!planeT(plane, org, dir, &t) || t < tnear || t > (found ? hit->t : tfar)) continue;
    found = true;
    hit->t = static_cast<float>(t);
    hit->normal = glm::vec3(plane.normal);
    hit->shading_normal = hit->normal;
    hit->id = plane.id;
  }
  return found;
}

int RayScene::occludedCount(RTCIntersectContext* context, const glm::vec3& org,
                            const glm::vec3* dirs, int count, float tfar) const {
  int blocked = 0;
  // Packets of 16: rays from one origin traverse the BVH together, about twice as fast here
  // as one rtcOccluded1 call per ray.
  for (int start = 0; start < count; start += 16) {
    RTCRay16 rays;
    int valid[16];
    for (int k = 0; k < 16; ++k) {
      valid[k] = start + k < count ? -1 : 0;
      const glm::vec3 d = valid[k] != 0 ? dirs[start + k] : glm::vec3(0.0f, 0.0f, 1.0f);
      rays.org_x[k] = org.x, rays.org_y[k] = org.y, rays.org_z[k] = org.z;
      rays.dir_x[k] = d.x, rays.dir_y[k] = d.y, rays.dir_z[k] = d.z;
      rays.tnear[k] = 0.0f;
      rays.tfar[k] = tfar;
      rays.time[k] = 0.0f;
      rays.mask[k] = ~0u;
      rays.id[k] = 0;
      rays.flags[k] = 0;
    }
    bool any_left = false;
    for (int k = 0; k < 16; ++k) {
      if (valid[k] == 0) continue;
      if (planeBlocks(org, dirs[start + k], tfar)) {
        valid[k] = 0;
        ++blocked;
      }
      any_left |= valid[k] != 0;
    }
    if (ids_.empty() || !any_left) continue;
    rtcOccluded16(valid, scene_, context, &rays);
    for (int k = 0; k < 16; ++k) blocked += valid[k] != 0 && rays.tfar[k] < 0.0f;
  }
  return blocked;
}

}  // namespace ssao::scene
