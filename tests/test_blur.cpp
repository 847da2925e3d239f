// BlurSSAO's promise: it smooths the ray-casting noise within a surface but does not carry
// occlusion across a depth discontinuity, nor across a turn of the surface that keeps its depth
// (the walls of a groove).
#include <gtest/gtest.h>

#include <cmath>

#include "analytic_scene.hpp"
#include "cl_test_env.hpp"
#include "effect_runner.hpp"
#include "opencl/kernels.hpp"
#include "test_inputs.hpp"

namespace ssao::testing {
namespace {

// Planar view-space normals (x, y, z planes) all facing the camera.
std::vector<float> facingNormals(int w, int h) {
  std::vector<float> n(3 * static_cast<size_t>(w) * h, 0.0f);
  std::fill(n.begin() + 2 * static_cast<size_t>(w) * h, n.end(), 1.0f);
  return n;
}

// The surface tiles of a frame without sky: every tile works (ints, as cl/tiles.cl writes them).
cl::Buffer surfaceEverywhere(Device& dev, const ScreenParams& s) {
  const SurfaceTilesParams p = surfaceTilesParams(s);
  std::vector<int> ones(static_cast<size_t>(p.tiles_x) * p.tiles_y, 1);
  return cl::Buffer(dev.state().context(), CL_MEM_READ_ONLY | CL_MEM_COPY_HOST_PTR,
                    ones.size() * sizeof(int), ones.data());
}

// A dark foreground square (depth 3, AO 0.2) before a fully lit wall (depth 10, AO 1).
TEST(Blur, DoesNotLeakAcrossADepthDiscontinuity) {
  const int w = 96, h = 64;
  const ScreenParams s = testScreen(w, h);
  std::vector<float> depth(w * h), ao(w * h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const bool fg = x >= 30 && x < 60 && y >= 20 && y < 44;
      depth[y * w + x] = fg ? 3.0f : 10.0f;
      ao[y * w + x] = fg ? 0.2f : 1.0f;
    }
  Device& dev = testDevice();
  Kernels kernels(dev);
  const size_t bytes = depth.size() * sizeof(float);
  std::vector<float> ray_depth = rayDepthOf(s, depth);  // what the blur reads (cl/ray_depth.cl)
  cl::Buffer d_depth(dev.state().context(), CL_MEM_READ_ONLY | CL_MEM_COPY_HOST_PTR,
                     ray_depth.size() * sizeof(float), ray_depth.data());
  cl::Buffer a(dev.state().context(), CL_MEM_READ_WRITE | CL_MEM_COPY_HOST_PTR, bytes, ao.data());
  cl::Buffer b(dev.state().context(), CL_MEM_READ_WRITE, bytes);
  std::vector<float> normals = facingNormals(w, h);
  cl::Buffer d_normals(dev.state().context(), CL_MEM_READ_ONLY | CL_MEM_COPY_HOST_PTR, 3 * bytes,
                       normals.data());
  const cl::Buffer tiles = surfaceEverywhere(dev, s);
  const BlurOp blur_h{blurParams(s, kDefaultSSAOSettings, true),
                      Image::Ao,
                      Image::RayDepth,
                      Image::Normals,
                      Image::SurfaceTiles,
                      Image::AoScratch};
  const BlurOp blur_v{blurParams(s, kDefaultSSAOSettings, false),
                      Image::AoScratch,
                      Image::RayDepth,
                      Image::Normals,
                      Image::SurfaceTiles,
                      Image::Ao};
  for (int pass = 0; pass < 4; ++pass) {
    kernels.run(blur_h, {&a, &d_depth, &d_normals, &tiles, &b});
    kernels.run(blur_v, {&b, &d_depth, &d_normals, &tiles, &a});
  }
  std::vector<float> out(w * h);
  dev.state().queue().enqueueReadBuffer(a, CL_TRUE, 0, bytes, out.data());
  for (int i = 0; i < w * h; ++i) {
    const float want = ao[i];  // each side is uniform: blurring within it changes nothing
    ASSERT_NEAR(out[i], want, 1e-5f) << "pixel " << i % w << "," << i / w;
  }
}

// A zigzag relief seen from the front: facets 4 columns wide that turn left (n.x = -0.8, AO 0.3)
// and right (n.x = 0.8, AO 1), all at the same depth. The depth weight alone averages the two;
// the normal weight keeps each facet's own occlusion, as it keeps the dark walls of fins and
// grooves.
TEST(Blur, KeepsTheOcclusionOfFacetsThatTurnTheNormal) {
  const int w = 64, h = 8;
  const ScreenParams s = testScreen(w, h);
  const size_t n = static_cast<size_t>(w) * h;
  std::vector<float> depth(n, 10.0f), ao(n), normals = facingNormals(w, h);
  auto dark_facet = [](int x) { return x % 8 < 4; };
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const size_t i = static_cast<size_t>(y) * w + x;
      ao[i] = dark_facet(x) ? 0.3f : 1.0f;
      normals[i] = dark_facet(x) ? -0.8f : 0.8f;
      normals[2 * n + i] = 0.6f;
    }
  Device& dev = testDevice();
  Kernels kernels(dev);
  auto upload = [&](std::vector<float>& v) {
    return cl::Buffer(dev.state().context(), CL_MEM_READ_WRITE | CL_MEM_COPY_HOST_PTR,
                      v.size() * sizeof(float), v.data());
  };
  std::vector<float> ray_depth = rayDepthOf(s, depth);  // what the blur reads (cl/ray_depth.cl)
  cl::Buffer d_depth = upload(ray_depth), d_ao = upload(ao), d_normals = upload(normals);
  cl::Buffer d_out(dev.state().context(), CL_MEM_READ_WRITE, n * sizeof(float));
  const cl::Buffer tiles = surfaceEverywhere(dev, s);
  auto darkFacetMean = [&](float normal_tolerance) {
    BlurParams p = blurParams(s, kDefaultSSAOSettings, true);
    p.normal_tolerance = normal_tolerance;
    kernels.run(BlurOp{p, Image::Ao, Image::RayDepth, Image::Normals, Image::SurfaceTiles,
                       Image::AoScratch},
                {&d_ao, &d_depth, &d_normals, &tiles, &d_out});
    std::vector<float> out(n);
    dev.state().queue().enqueueReadBuffer(d_out, CL_TRUE, 0, n * sizeof(float), out.data());
    double sum = 0;
    int count = 0;
    for (int y = 0; y < h; ++y)
      for (int x = 8; x < w - 8; ++x)
        if (dark_facet(x)) sum += out[static_cast<size_t>(y) * w + x], ++count;
    return sum / count;
  };
  // A tolerance of 2 takes any change of a unit normal's component: the depth weight alone.
  const double depth_only = darkFacetMean(2.0f);
  const double with_normals =
      darkFacetMean(blurParams(s, kDefaultSSAOSettings, true).normal_tolerance);
  EXPECT_GT(depth_only, 0.45) << "the depth weight alone averages the facets";
  EXPECT_NEAR(with_normals, 0.3, 1e-4);
}

// High-frequency energy: mean |difference| between horizontal neighbours. The AO's own
// variation across a crease is smooth, so this measures the per-pixel noise.
double roughness(const std::vector<float>& v, const std::vector<int>& idx) {
  double sum = 0;
  for (int i : idx) sum += std::fabs(v[i + 1] - v[i]);
  return sum / idx.size();
}

// Through the whole effect: a sphere far in front of a wall. The blur must lower the noise on
// the floor near the wall's crease, and must not darken the wall right beside the sphere's
// silhouette (where the unblurred wall is open).
TEST(Blur, SmoothsNoiseButKeepsSilhouettesThroughTheEffect) {
  const int w = 320, h = 180;
  AnalyticScene scene;
  scene.planes.push_back({{0, 0, -6}, {0, 0, 1}});     // wall
  scene.planes.push_back({{0, -1.5f, 0}, {0, 1, 0}});  // floor
  scene.spheres.push_back({{0, 0.5f, 0}, 0.8f});       // floats far before the wall
  const Camera cam = lookAt({0, 0.5f, 5}, {0, 0.2f, -6}, 60.0f);
  const auto g = renderGBuffer(scene, cam, w, h);
  SSAOSettings raw = neutralSSAOSettings(1.0f);
  SSAOSettings blurred = raw;
  blurred.BlurPassCount = 2;
  const auto ao_raw = runEffect(g, cam, raw);
  const auto ao_blur = runEffect(g, cam, blurred);

  // Wall pixels within 3 px of a sphere pixel, and the noisy crease band of the floor.
  std::vector<int> rim, crease;
  for (int y = 3; y < h - 3; ++y)
    for (int x = 3; x < w - 3; ++x) {
      const int i = y * w + x;
      const bool wall = std::fabs(g.normals[i].z - 1.0f) < 1e-4f && g.depth[i] > 10.0f;
      if (!wall) continue;
      bool near_sphere = false;
      for (int dy = -3; dy <= 3; ++dy)
        for (int dx = -3; dx <= 3; ++dx) near_sphere |= g.depth[i + dy * w + dx] < 7.0f;
      const glm::vec3 p = worldPosition(cam, w, h, x, y, g.depth[i]);
      if (near_sphere && p.y > -1.5f + 1.0f) rim.push_back(i);  // beyond R from the floor
      if (p.y < -1.5f + 0.5f && g.depth[i + 1] > 10.0f) crease.push_back(i);
    }
  ASSERT_GT(rim.size(), 50u);
  ASSERT_GT(crease.size(), 200u);
  double rim_raw = 0, rim_blur = 0;
  for (int i : rim) rim_raw += ao_raw[i] / rim.size(), rim_blur += ao_blur[i] / rim.size();
  EXPECT_GT(rim_raw, 0.99);              // the method casts no halo here ...
  EXPECT_GT(rim_blur, rim_raw - 0.005);  // ... and the blur brings none across the silhouette
  EXPECT_LT(roughness(ao_blur, crease), 0.5 * roughness(ao_raw, crease));
  std::printf("rim raw %.4f blurred %.4f; crease roughness raw %.4f blurred %.4f\n", rim_raw,
              rim_blur, roughness(ao_raw, crease), roughness(ao_blur, crease));
}

}  // namespace
}  // namespace ssao::testing
