// Horizon-based AO (SSM_GTAO, cl/gtao.cl) where its answer is known: open planes at any angle,
// the 90 degree crease against its closed form, and the thin-occluder heuristic behind a pole.
#include <gtest/gtest.h>

#include <cmath>

#include "analytic_scene.hpp"
#include "effect_runner.hpp"
#include "frame/plan.hpp"
#include "reference/kernels.hpp"
#include "test_inputs.hpp"

namespace ssao::testing {
namespace {

constexpr int kW = 480, kH = 270, kBorder = 24;
constexpr float kR = 1.0f;

ConfigVars gtao(int quality) {
  ConfigVars v;
  v.r_ssao_method = SSM_GTAO;
  v.r_gtao_quality = quality;
  return v;
}

bool interior(int x, int y) {
  return x >= kBorder && x < kW - kBorder && y >= kBorder && y < kH - kBorder;
}

// The ratio of the slices' visible to unoccluded integrals is exactly 1 on a plane, whatever
// the slices' angles: where a plain mean over slices would swing between cos(angle) and pi/2.
TEST(Gtao, OpenPlanesAreOpenAtEveryAngleAndQuality) {
  for (const float degrees : {0.0f, 60.0f, 80.0f, 85.0f}) {
    for (const bool given_normals : {true, false}) {
      AnalyticScene scene;
      const float a = glm::radians(degrees);
      scene.planes.push_back({{0, 0, 0}, {0, std::sin(a), std::cos(a)}});
      const Camera cam = lookAt({0, 0, 5}, {0, 0, 0}, 60.0f);
      auto g = renderGBuffer(scene, cam, kW, kH);
      if (!given_normals) g.normals.clear();
      for (int q = 0; q < kGtaoQualityCount; ++q) {
        const auto ao = runEffect(g, cam, neutralSSAOSettings(kR), gtao(q));
        float lowest = 1.0f;
        for (int y = kBorder; y < kH - kBorder; ++y)
          for (int x = kBorder; x < kW - kBorder; ++x)
            if (!isSky(g.depth[y * kW + x])) lowest = std::min(lowest, ao[y * kW + x]);
        EXPECT_GE(lowest, 0.999f) << degrees << " degrees, " << kGtaoQualities[q].name
                                  << (given_normals ? "" : ", normals from depth");
      }
    }
  }
}

// As tests/test_analytic.cpp: the floor's cosine-weighted visibility within R at distance
// a = x / R from the wall is 1 - (acos(a) - a sqrt(1 - a^2)) / pi.
double creaseVisibility(double a) {
  if (a >= 1.0) return 1.0;
  return 1.0 - (std::acos(a) - a * std::sqrt(1.0 - a * a)) / M_PI;
}

// Binned mean absolute error on the floor of the crease, and the worst bin.
std::pair<double, double> creaseError(int quality) {
  AnalyticScene scene;
  scene.planes.push_back({{0, 0, 0}, {0, 1, 0}, {1, 0, 0, 0}});
  scene.planes.push_back({{0, 0, 0}, {1, 0, 0}, {0, 1, 0, 0}});
  const Camera cam = lookAt({4.0f, 3.0f, 2.0f}, {0.5f, 0.0f, 0.0f}, 60.0f);
  const auto g = renderGBuffer(scene, cam, kW, kH);
  const auto ao = runEffect(g, cam, neutralSSAOSettings(kR), gtao(quality));
  constexpr int kBins = 12;
  std::vector<double> sum(kBins), truth(kBins), count(kBins);
  for (int y = 0; y < kH; ++y) {
    for (int x = 0; x < kW; ++x) {
      const int i = y * kW + x;
      if (!interior(x, y) || isSky(g.depth[i]) || g.normals[i].y < 0.5f) continue;
      const double a = worldPosition(cam, kW, kH, x, y, g.depth[i]).x / kR;
      const int bin = static_cast<int>(a * 10.0);
      if (bin < 0 || bin >= kBins) continue;
      sum[bin] += ao[i];
      truth[bin] += creaseVisibility(a);
      count[bin] += 1;
    }
  }
  double mean = 0.0, worst = 0.0;
  for (int b = 0; b < kBins; ++b) {
    const double err = std::fabs(sum[b] / count[b] - truth[b] / count[b]);
    mean += err / kBins;
    worst = std::max(worst, err);
  }
  return {mean, worst};
}

TEST(Gtao, CreaseApproachesTheAnalyticVisibilityWithMoreSamples) {
  const auto [low_mean, low_worst] = creaseError(0);
  const auto [ultra_mean, ultra_worst] = creaseError(kGtaoQualityCount - 1);
  std::printf("crease: low mean %.3f worst %.3f, ultra mean %.3f worst %.3f\n", low_mean, low_worst,
              ultra_mean, ultra_worst);
  // Few steps miss the highest point of the wall within R, so the search reads open; more
  // slices and steps find it.
  EXPECT_LT(ultra_mean, low_mean);
  EXPECT_LT(ultra_mean, 0.04);
  EXPECT_LT(ultra_worst, 0.08);
}

// A wall facing the camera at depth 10 with a pole two pixels wide standing 0.4 in front of
// it: within R = 1, so its elevation raises the horizon of the wall beside it. Behind the pole
// the wall goes on, lower: with the thin-occluder decay the horizon sinks back.
TEST(Gtao, ThinOccluderDecayLightensTheWallBesideAPole) {
  const int w = 160, h = 90, pole = 80;
  const ScreenParams s = testScreen(w, h);
  std::vector<float> depth(w * h, 10.0f);
  for (int y = 0; y < h; ++y) depth[y * w + pole] = depth[y * w + pole + 1] = 9.6f;
  const std::vector<glm::vec3> normals(w * h, glm::vec3(0, 0, 1));
  ConfigVars vars = gtao(kGtaoQualityCount - 1);
  HorizonSearch search = horizonSearchFor(vars);
  auto run = [&](float thin) {
    search.thin_occluder = thin;
    std::vector<float> ao(w * h);
    const SSAOSettings st = neutralSSAOSettings(kR);
    reference::gtao(gtaoParams(s, st, search, false, 3u), gtaoTables(st, search),
                    rayDepthOf(s, depth).data(), normals.data(), surfaceTilesOf(s, depth).data(),
                    ao.data());
    return ao;
  };
  const auto solid = run(0.0f), thin = run(1.0f);
  double solid_near = 0, thin_near = 0, n = 0, far_change = 0;
  for (int y = 10; y < h - 10; ++y) {
    for (int dx = 3; dx <= 6; ++dx) {  // the wall beside the pole, both sides
      for (const int x : {pole - dx, pole + 1 + dx}) {
        solid_near += solid[y * w + x];
        thin_near += thin[y * w + x];
        n += 1;
      }
    }
    far_change = std::max(far_change, double(std::fabs(thin[y * w + 20] - solid[y * w + 20])));
  }
  solid_near /= n;
  thin_near /= n;
  std::printf("beside the pole: AO %.3f without the decay, %.3f with it\n", solid_near, thin_near);
  EXPECT_LT(solid_near, 0.97) << "the pole must occlude the wall beside it to begin with";
  EXPECT_GT(thin_near, solid_near + 0.01);
  EXPECT_EQ(far_change, 0.0) << "an open wall is the same either way";
}

}  // namespace
}  // namespace ssao::testing
