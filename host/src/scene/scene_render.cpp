// The ground-truth renderer: one primary ray per pixel centre for the G-buffer, cosine-weighted
// visibility rays within the AO distance for the reference AO.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

#include "ray_scene.hpp"
#include "sampling.hpp"
#include "scene/scene.hpp"
#include "ssao/effect.hpp"
#include "ssao/error.hpp"

namespace ssao {
namespace {

using scene::RayHit;
using scene::RayScene;
using scene::RaySceneContent;
using scene::TerrainLevel;

constexpr int kMaxSpp = 1 << 20;
// The AO ray origin is lifted off the surface by this much relative to the magnitudes in the
// hit point's computation: well above float rounding of the hit (a few ulps), well below any
// feature the AO distance resolves.
constexpr float kOriginOffset = 1e-5f;

struct Layers {
  std::unique_ptr<RayScene> visible;  // what the G-buffer sees: coarse terrain
  std::unique_ptr<RayScene> terrain;  // coarse terrain alone (null without terrain)
  std::unique_ptr<RayScene> truth;    // fine terrain (null without terrain: `visible` is it)
  const RayScene& truthScene() const { return truth ? *truth : *visible; }
};

// Scenes may be built in code rather than parsed: the values the renderer divides by or sizes
// buffers with are checked again here.
void checkScene(const Scene& scene) {
  if (!(scene.ao_distance > 0.0f && std::isfinite(scene.ao_distance)))
    throw Error("scene: ao_distance must be a number > 0");
  if (scene.width < 1 || scene.height < 1 || scene.width > kMaxImageSide ||
      scene.height > kMaxImageSide)
    throw Error("scene: width and height must be in [1, " + std::to_string(kMaxImageSide) + "]");
  for (const SceneTerrain& terrain : scene.terrains) {
    if (terrain.tessellation < 1 || terrain.truth_tessellation < 1)
      throw Error("scene: terrain tessellations must be >= 1");
  }
}

// Resolves 0 (the scene's) and a single given side (keeps the scene's aspect ratio).
void resolveSize(const Scene& scene, const SceneRenderOptions& o, int* width, int* height) {
  if (o.width < 0 || o.height < 0 || o.width > kMaxImageSide || o.height > kMaxImageSide)
    throw Error("render size must be in [1, " + std::to_string(kMaxImageSide) + "]");
  *width = o.width, *height = o.height;
  if (*width == 0 && *height == 0) {
    *width = scene.width, *height = scene.height;
  } else if (*width == 0) {
    *width =
        static_cast<int>(std::max(1L, std::lround(double(*height) * scene.width / scene.height)));
  } else if (*height == 0) {
    *height =
        static_cast<int>(std::max(1L, std::lround(double(*width) * scene.height / scene.width)));
  }
  if (*width > kMaxImageSide || *height > kMaxImageSide)
    throw Error("render size must be in [1, " + std::to_string(kMaxImageSide) + "]");
}

// Prints a bar on stderr; the terminal sees \r updates and one final newline.
class ProgressBar {
 public:
  explicit ProgressBar(bool enabled) : enabled_(enabled) {}
  void show(int done, int total) {
    if (!enabled_) return;
    constexpr int kWidth = 40;
    const int filled = total > 0 ? done * kWidth / total : kWidth;
    std::fprintf(stderr, "\rscene [%-*.*s] %3d%%", kWidth, filled,
                 "########################################", total > 0 ? 100 * done / total : 100);
    if (done == total) std::fputc('\n', stderr);
    std::fflush(stderr);
  }

 private:
  bool enabled_;
};

class Renderer {
 public:
  Renderer(const Scene& scene, const Layers& layers, int width, int height,
           const SceneRenderOptions& options, SceneRender* out)
      : scene_(scene),
        layers_(layers),
        width_(width),
        height_(height),
        options_(options),
        out_(out),
        scale_(screenScale(scene.camera, width, height)),
        rotation_(scene.camera.cam_to_world),
        eye_(scene.camera.cam_to_world[3]) {}

  // Renders rows taken from a shared counter until none is left; returns the rays cast.
  uint64_t work() {
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    Scratch scratch;
    uint64_t rays = 0;
    for (int y; (y = next_row_.fetch_add(1)) < height_;) {
      for (int x = 0; x < width_; ++x) rays += pixel(&context, x, y, scratch);
      std::lock_guard<std::mutex> lock(mutex_);
      ++rows_done_;
      changed_.notify_one();
    }
    return rays;
  }

  // Blocks until every row is done, showing progress meanwhile.
  void waitShowingProgress(ProgressBar& bar) {
    std::unique_lock<std::mutex> lock(mutex_);
    int shown_percent = -1;
    for (;;) {
      const int percent = rows_done_ * 100 / height_;
      if (percent != shown_percent) bar.show(rows_done_, height_);
      shown_percent = percent;
      if (rows_done_ == height_) return;
      changed_.wait_for(lock, std::chrono::milliseconds(200));
    }
  }

 private:
  // Per-thread buffers, reused from pixel to pixel.
  struct Scratch {
    std::vector<glm::vec2> points;
    std::vector<uint32_t> permutation;
    std::vector<glm::vec3> directions;
  };

  // Camera-space primary ray through the pixel centre, scaled so that t is planar depth.
  void primaryRay(int x, int y, glm::vec3* org, glm::vec3* dir) const {
    const float sx = (2.0f * (x + 0.5f) / width_ - 1.0f) * scale_.x;
    const float sy = (1.0f - 2.0f * (y + 0.5f) / height_) * scale_.y;
    if (scene_.camera.projection == Camera::Projection::Orthographic) {
      *org = eye_ + rotation_ * glm::vec3(sx, sy, 0.0f);
      *dir = rotation_ * glm::vec3(0.0f, 0.0f, -1.0f);
    } else {
      *org = eye_;
      *dir = rotation_ * glm::vec3(sx, sy, -1.0f);
    }
  }

  // Fills pixel (x, y) of every buffer; returns the rays cast.
  uint64_t pixel(RTCIntersectContext* context, int x, int y, Scratch& scratch) {
    const size_t i = size_t(y) * width_ + x;
    glm::vec3 org, dir;
    primaryRay(x, y, &org, &dir);
    const float tnear = scene_.camera.near_clip, tfar = scene_.camera.far_clip;
    uint64_t rays = 1;

    RayHit hit;
    const bool found = layers_.visible->intersect(context, org, dir, tnear, tfar, &hit);
    if (found) {
      // Facing the camera: both normals flip with the facet.
      const glm::vec3 n =
          glm::dot(hit.normal, dir) > 0.0f ? -hit.shading_normal : hit.shading_normal;
      out_->depth[i] = hit.t;
      out_->nx[i] = n.x, out_->ny[i] = n.y, out_->nz[i] = n.z;
      out_->object_id[i] = static_cast<float>(hit.id);
    }
    if (layers_.terrain) {
      ++rays;
      RayHit terrain_hit;
      if (layers_.terrain->intersect(context, org, dir, tnear, tfar, &terrain_hit))
        out_->terrain_depth[i] = terrain_hit.t;
    }
    // The reference AO is that of the scene the G-buffer stands for: with terrain, the point
    // and facet normal where the same ray meets the finely tessellated surface.
    RayHit truth_hit = hit;
    bool truth_found = found;
    if (layers_.truth) {
      ++rays;
      truth_found = layers_.truth->intersect(context, org, dir, tnear, tfar, &truth_hit);
    }
    if (!truth_found) return rays;

    const glm::vec3 n =
        glm::dot(truth_hit.normal, dir) > 0.0f ? -truth_hit.normal : truth_hit.normal;
    const glm::vec3 p = org + truth_hit.t * dir;
    const float magnitude =
        std::max(glm::length(p), glm::length(org)) + truth_hit.t * glm::length(dir);
    const glm::vec3 origin = p + n * (kOriginOffset * (1.0f + magnitude));
    glm::vec3 t, b;
    scene::tangentFrame(n, &t, &b);

    scene::Pcg32 rng(i, options_.seed);
    scene::stratifiedPoints(rng, options_.spp, scratch.points, scratch.permutation);
    scratch.directions.resize(options_.spp);
    for (int k = 0; k < options_.spp; ++k) {
      const glm::vec3 local = scene::cosineHemisphere(scratch.points[k]);
      scratch.directions[k] = local.x * t + local.y * b + local.z * n;
    }
    const int blocked = layers_.truthScene().occludedCount(
        context, origin, scratch.directions.data(), options_.spp, scene_.ao_distance);
    const int open = options_.spp - blocked;
    const float ao = static_cast<float>(open) / options_.spp;
    out_->ao[i] = ao;
    out_->ao_stderr[i] = std::sqrt(ao * (1.0f - ao) / options_.spp);
    return rays + options_.spp;
  }

  const Scene& scene_;
  const Layers& layers_;
  const int width_, height_;
  const SceneRenderOptions& options_;
  SceneRender* out_;
  const glm::vec2 scale_;
  const glm::mat3 rotation_;
  const glm::vec3 eye_;
  std::atomic<int> next_row_{0};
  std::mutex mutex_;
  std::condition_variable changed_;
  int rows_done_ = 0;
};

}  // namespace

SceneRender renderScene(const Scene& scene, const SceneRenderOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  if (options.spp < 1 || options.spp > kMaxSpp)
    throw Error("spp must be in [1, " + std::to_string(kMaxSpp) + "]");
  if (options.threads < 0) throw Error("threads must be >= 0");
  checkScene(scene);
  int width, height;
  resolveSize(scene, options, &width, &height);

  SceneRender out;
  out.width = width;
  out.height = height;
  out.camera = scene.camera;
  out.ao_distance = scene.ao_distance;
  out.spp = options.spp;
  out.seed = options.seed;
  const size_t n = size_t(width) * height;
  out.depth.assign(n, kSceneSkyDepth);
  out.terrain_depth.assign(n, kSceneSkyDepth);
  out.nx.assign(n, 0.0f);
  out.ny.assign(n, 0.0f);
  out.nz.assign(n, 0.0f);
  out.object_id.assign(n, -1.0f);
  out.ao.assign(n, 1.0f);
  out.ao_stderr.assign(n, 0.0f);

  scene::EmbreeDevice device(options.threads);
  Layers layers;
  layers.visible = std::make_unique<RayScene>(device, scene, RaySceneContent{});
  if (!scene.terrains.empty()) {
    layers.terrain =
        std::make_unique<RayScene>(device, scene, RaySceneContent{false, TerrainLevel::Coarse});
    layers.truth =
        std::make_unique<RayScene>(device, scene, RaySceneContent{true, TerrainLevel::Fine});
  }

  const auto trace_start = std::chrono::steady_clock::now();
  Renderer renderer(scene, layers, width, height, options, &out);
  const unsigned hardware = std::max(1u, std::thread::hardware_concurrency());
  const int thread_count =
      std::min(height, options.threads > 0 ? options.threads : static_cast<int>(hardware));
  std::vector<uint64_t> rays(thread_count, 0);
  std::vector<std::thread> threads;
  for (int k = 0; k < thread_count; ++k)
    threads.emplace_back([&renderer, &rays, k] { rays[k] = renderer.work(); });
  ProgressBar bar(options.progress);
  renderer.waitShowingProgress(bar);
  for (std::thread& t : threads) t.join();
  device.check("while tracing");

  const auto end = std::chrono::steady_clock::now();
  uint64_t total_rays = 0;
  for (uint64_t r : rays) total_rays += r;
  const double trace_seconds = std::chrono::duration<double>(end - trace_start).count();
  out.seconds = std::chrono::duration<double>(end - start).count();
  out.rays_per_second = trace_seconds > 0.0 ? total_rays / trace_seconds : 0.0;
  return out;
}

}  // namespace ssao
