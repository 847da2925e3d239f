// The effect with neutral settings (Brightness = Contrast = DepthRange = 1, no radius expansion,
// no blur) on scenes whose ambient visibility is known in closed form. The Default method
// (r_ssao_method = 1) at full resolution throughout.
#include <gtest/gtest.h>

#include <cmath>

#include "analytic_scene.hpp"
#include "effect_runner.hpp"

namespace ssao::testing {
namespace {

constexpr int kW = 480, kH = 270;
constexpr float kR = 1.0f;  // AO distance

// Pixels this far from the image border are "interior": near the border the occluders that a
// ray would meet may lie off screen, which a screen-space method cannot see.
constexpr int kBorder = 24;

bool interior(int x, int y) {
  return x >= kBorder && x < kW - kBorder && y >= kBorder && y < kH - kBorder;
}

float minInterior(const std::vector<float>& ao, const GBuffer& g) {
  float m = 1.0f;
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x)
      if (interior(x, y) && !isSky(g.depth[y * kW + x])) m = std::min(m, ao[y * kW + x]);
  return m;
}

TEST(Analytic, OpenPlaneFacingTheCameraIsUnoccluded) {
  AnalyticScene scene;
  scene.planes.push_back({{0, 0, 0}, {0, 0, 1}});
  const Camera cam = lookAt({0, 0, 5}, {0, 0, 0}, 60.0f);
  const auto g = renderGBuffer(scene, cam, kW, kH);
  const auto ao = runEffect(g, cam, neutralSSAOSettings(kR));
  EXPECT_GE(minInterior(ao, g), 0.99f);
}

TEST(Analytic, OpenPlaneAtEightyDegreesIsUnoccluded) {
  // The plane's normal makes 80 degrees with the direction to the camera at the image centre.
  AnalyticScene scene;
  const float a = glm::radians(80.0f);
  scene.planes.push_back({{0, 0, 0}, {0, std::sin(a), std::cos(a)}});
  const Camera cam = lookAt({0, 0, 5}, {0, 0, 0}, 60.0f);
  const auto g = renderGBuffer(scene, cam, kW, kH);
  const auto ao = runEffect(g, cam, neutralSSAOSettings(kR));
  EXPECT_GE(minInterior(ao, g), 0.99f);
}

TEST(Analytic, OpenPlanesWithReconstructedNormalsAreUnoccluded) {
  for (float degrees : {0.0f, 60.0f, 80.0f}) {
    AnalyticScene scene;
    const float a = glm::radians(degrees);
    scene.planes.push_back({{0, 0, 0}, {0, std::sin(a), std::cos(a)}});
    const Camera cam = lookAt({0, 0, 5}, {0, 0, 0}, 60.0f);
    auto g = renderGBuffer(scene, cam, kW, kH);
    g.normals.clear();  // depth only
    const auto ao = runEffect(g, cam, neutralSSAOSettings(kR));
    EXPECT_GE(minInterior(ao, g), 0.99f) << degrees << " degrees";
  }
}

// Cosine-weighted visibility within R of a point on a floor at distance x from an infinite
// wall standing on it (the 90 degree crease). With Malley's method, a cosine-distributed
// direction is a uniform point (u, v) on the unit disk lifted to the hemisphere, and its
// horizontal component towards the wall is u. The ray reaches the wall at distance x / u, so it
// is blocked iff u > x / R = a. The blocked fraction is the area of the disk segment u > a
// over the disk's area pi:
//   AO(a) = 1 - (acos(a) - a sqrt(1 - a^2)) / pi  for a < 1, and 1 beyond.
double creaseVisibility(double a) {
  if (a >= 1.0) return 1.0;
  return 1.0 - (std::acos(a) - a * std::sqrt(1.0 - a * a)) / M_PI;
}

TEST(Analytic, CreaseMatchesTheAnalyticVisibility) {
  AnalyticScene scene;
  // Floor y = 0 in front of the wall (x >= 0); wall x = 0 above the floor (y >= 0).
  scene.planes.push_back({{0, 0, 0}, {0, 1, 0}, {1, 0, 0, 0}});
  scene.planes.push_back({{0, 0, 0}, {1, 0, 0}, {0, 1, 0, 0}});
  const Camera cam = lookAt({4.0f, 3.0f, 2.0f}, {0.5f, 0.0f, 0.0f}, 60.0f);
  const auto g = renderGBuffer(scene, cam, kW, kH);
  const auto ao = runEffect(g, cam, neutralSSAOSettings(kR));

  // Average the floor pixels in bins of a = x / R (the per-pixel estimate has only 9 levels).
  constexpr int kBins = 12;  // a in [0, 1.2)
  std::vector<double> sum(kBins, 0.0), count(kBins, 0.0), truth(kBins, 0.0);
  for (int y = 0; y < kH; ++y) {
    for (int x = 0; x < kW; ++x) {
      const int i = y * kW + x;
      if (!interior(x, y) || isSky(g.depth[i]) || g.normals[i].y < 0.5f) continue;  // floor only
      const glm::vec3 p = worldPosition(cam, kW, kH, x, y, g.depth[i]);
      const double a = p.x / kR;
      const int bin = static_cast<int>(a * 10.0);
      if (bin < 0 || bin >= kBins) continue;
      sum[bin] += ao[i];
      truth[bin] += creaseVisibility(a);
      count[bin] += 1;
    }
  }
  double mean_abs = 0.0;
  for (int b = 0; b < kBins; ++b) {
    ASSERT_GT(count[b], 50) << "bin " << b << " too small for the average to mean anything";
    const double got = sum[b] / count[b], want = truth[b] / count[b];
    // Per bin: the marching misses hits in its last step interval and near-tangent rays meet
    // the wall between steps, so it reads a little open: measured 0.034 at worst (a ~ 0.7).
    EXPECT_NEAR(got, want, 0.06) << "a in [" << b / 10.0 << ", " << (b + 1) / 10.0 << ")";
    mean_abs += std::fabs(got - want) / kBins;
    std::printf("crease a=%.2f  ssao %.3f  analytic %.3f  (n=%.0f)\n", (b + 0.5) / 10.0, got, want,
                count[b]);
  }
  EXPECT_LT(mean_abs, 0.03);  // measured 0.020
}

TEST(Analytic, SphereOnAPlaneDarkensTheContact) {
  AnalyticScene scene;
  scene.planes.push_back({{0, 0, 0}, {0, 1, 0}});
  scene.spheres.push_back({{0, 1, 0}, 1.0f});
  const Camera cam = lookAt({0.0f, 3.0f, 5.0f}, {0.0f, 0.5f, 0.0f}, 60.0f);
  const auto g = renderGBuffer(scene, cam, kW, kH);
  const auto ao = runEffect(g, cam, neutralSSAOSettings(kR));

  double near_sum = 0, near_n = 0, far_sum = 0, far_n = 0;
  for (int y = 0; y < kH; ++y) {
    for (int x = 0; x < kW; ++x) {
      const int i = y * kW + x;
      if (!interior(x, y) || isSky(g.depth[i]) || g.normals[i].y < 0.99f) continue;  // floor
      const glm::vec3 p = worldPosition(cam, kW, kH, x, y, g.depth[i]);
      const float r = std::hypot(p.x, p.z);  // distance from the contact point
      if (r > 0.9f && r < 1.1f) near_sum += ao[i], ++near_n;
      if (r > 2.5f) far_sum += ao[i], ++far_n;
    }
  }
  ASSERT_GT(near_n, 100);
  ASSERT_GT(far_n, 100);
  // Truth on the ring r = 1: the sphere (radius 1, centre at distance h = sqrt 2, 45 degrees
  // above the horizon) is a cap fully above the horizon, whose cosine-weighted form factor is
  // (1/h)^2 cos 45 = 0.354; every hit is within R = 1 (the tangent distance is exactly 1), so
  // AO = 0.646. A single depth layer sees only the sphere's front, so screen space under-
  // occludes here (measured 0.804 with thickness 0.35 R); it must still darken the contact
  // clearly and never over-darken it.
  const double ring = near_sum / near_n, open = far_sum / far_n;
  const double truth = 1.0 - 0.5 * std::cos(M_PI / 4);
  EXPECT_LT(ring, open - 0.15);
  EXPECT_GT(ring, truth - 0.05);
  EXPECT_GT(open, 0.98);
  std::printf("sphere contact ring %.3f (truth %.3f), open floor %.3f\n", ring, truth, open);
}

}  // namespace
}  // namespace ssao::testing

namespace ssao::testing {
namespace {

// SSM_HQ's detail path darkens the crease, and its shadowing fades with depth as
// DetailFadeOut sets: gone entirely beyond depth 1 / DetailFadeOut.
TEST(AnalyticDetail, DetailShadowingFadesOutWithDistance) {
  AnalyticScene scene;
  scene.planes.push_back({{0, 0, 0}, {0, 1, 0}, {1, 0, 0, 0}});  // floor, x >= 0
  scene.planes.push_back({{0, 0, 0}, {1, 0, 0}, {0, 1, 0, 0}});  // wall x = 0, y >= 0
  // Looking along the crease (the -Z direction), so it recedes from depth ~1 to far away.
  const Camera cam = lookAt({1.5f, 1.2f, 2.0f}, {0.0f, 0.0f, -30.0f}, 70.0f);
  const auto g = renderGBuffer(scene, cam, kW, kH);
  ConfigVars hq;
  hq.r_ssao_method = SSM_HQ;
  SSAOSettings with = neutralSSAOSettings(kR);
  with.DetailPathEnable = 1;
  with.DetailStrength = 1.0f;
  with.DetailRadius = 0.3f;
  with.DetailFadeOut = 0.1f;  // no detail shadowing beyond depth 10
  SSAOSettings without = with;
  without.DetailStrength = 0.0f;
  const auto ao_with = runEffect(g, cam, with, hq), ao_without = runEffect(g, cam, without, hq);

  double near_diff = 0, near_n = 0, far_max = 0, far_n = 0;
  for (int i = 0; i < kW * kH; ++i) {
    if (isSky(g.depth[i])) continue;
    const glm::vec3 p = worldPosition(cam, kW, kH, i % kW, i / kW, g.depth[i]);
    if (p.x > 0.2f || g.normals[i].y < 0.5f) continue;  // floor within 0.2 of the crease
    const double diff = ao_without[i] - ao_with[i];
    ASSERT_GE(diff, -1e-6) << "the detail path only darkens";
    if (g.depth[i] > 2.0f && g.depth[i] < 5.0f) near_diff += diff, ++near_n;
    if (g.depth[i] > 10.0f) far_max = std::max(far_max, diff), ++far_n;
  }
  ASSERT_GT(near_n, 50);
  ASSERT_GT(far_n, 50);
  EXPECT_GT(near_diff / near_n, 0.05);  // measured 0.083 (the fade is 0.5..0.8 at depth 2..5)
  EXPECT_EQ(far_max, 0.0);
  std::printf("detail darkening near %.3f, beyond 1/DetailFadeOut %.3f\n", near_diff / near_n,
              far_max);
}

}  // namespace
}  // namespace ssao::testing
