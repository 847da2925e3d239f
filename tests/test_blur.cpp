// BlurSSAO's promise: it smooths the ray-casting noise within a surface but does not carry
// occlusion across a depth discontinuity.
#include <gtest/gtest.h>

#include <cmath>

#include "analytic_scene.hpp"
#include "cl_test_env.hpp"
#include "effect_runner.hpp"
#include "opencl/kernels.hpp"
#include "test_inputs.hpp"

namespace ssao::testing {
namespace {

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
  cl::Buffer d_depth(dev.state().context(), CL_MEM_READ_ONLY | CL_MEM_COPY_HOST_PTR, bytes,
                     depth.data());
  cl::Buffer a(dev.state().context(), CL_MEM_READ_WRITE | CL_MEM_COPY_HOST_PTR, bytes, ao.data());
  cl::Buffer b(dev.state().context(), CL_MEM_READ_WRITE, bytes);
  const BlurOp blur_h{blurParams(s, kDefaultSSAOSettings, true), Image::Ao, Image::Depth,
                      Image::AoScratch};
  const BlurOp blur_v{blurParams(s, kDefaultSSAOSettings, false), Image::AoScratch, Image::Depth,
                      Image::Ao};
  for (int pass = 0; pass < 4; ++pass) {
    kernels.run(blur_h, {&a, &d_depth, &b});
    kernels.run(blur_v, {&b, &d_depth, &a});
  }
  std::vector<float> out(w * h);
  dev.state().queue().enqueueReadBuffer(a, CL_TRUE, 0, bytes, out.data());
  for (int i = 0; i < w * h; ++i) {
    const float want = ao[i];  // each side is uniform: blurring within it changes nothing
    ASSERT_NEAR(out[i], want, 1e-5f) << "pixel " << i % w << "," << i / w;
  }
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
