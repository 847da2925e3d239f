// The accuracy metrics (ssao/compare.hpp) on small hand-made images whose answers are known
// (`ssao compare` end to end: cli/test_compare.cpp).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "ssao/compare.hpp"
#include "ssao/error.hpp"
#include "test_inputs.hpp"

namespace ssao {
namespace {

using nlohmann::json;
using testing::noisy;

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
constexpr float kInf = std::numeric_limits<float>::infinity();
constexpr float kCyclesSky = 1e10f;

// A smooth, structured AO image in [0.2, 0.9]: SSIM needs structure to be meaningful.
std::vector<float> smoothImage(int w, int h) {
  std::vector<float> v(size_t(w) * size_t(h));
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      v[size_t(y) * size_t(w) + size_t(x)] =
          0.55f + 0.25f * std::sin(0.3f * float(x)) * std::cos(0.2f * float(y)) +
          0.1f * (float(x) / float(w) - 0.5f);
  return v;
}

// --- metrics ------------------------------------------------------------------------------

TEST(CompareMetrics, IdenticalImagesAgreeExactly) {
  const int w = 40, h = 30;
  const std::vector<float> ao = smoothImage(w, h);
  const std::vector<float> depth(ao.size(), 2.0f);
  const Comparison c = compareAO(w, h, ao, ao, depth);
  EXPECT_EQ(c.interior.pixels, size_t(w * h));
  EXPECT_EQ(c.silhouette.pixels, 0u);
  EXPECT_EQ(*c.interior.rmse, 0.0);
  EXPECT_EQ(*c.interior.mae, 0.0);
  EXPECT_EQ(*c.interior.bias, 0.0);
  EXPECT_TRUE(std::isinf(*c.interior.psnr) && *c.interior.psnr > 0);
  EXPECT_DOUBLE_EQ(*c.interior.ssim, 1.0);
  EXPECT_FALSE(c.silhouette.rmse.has_value());

  const json j = json::parse(comparisonJson(c));
  EXPECT_EQ(j["interior"]["rmse"], 0.0);
  EXPECT_TRUE(j["interior"]["psnr"].is_null());
  EXPECT_DOUBLE_EQ(j["interior"]["ssim"].get<double>(), 1.0);
  EXPECT_TRUE(j["silhouette"]["rmse"].is_null());
  EXPECT_EQ(j["silhouette"]["pixels"], 0);
}

TEST(CompareMetrics, ConstantOffset) {
  const int w = 16, h = 8;
  const std::vector<float> ref = smoothImage(w, h);
  std::vector<float> cand(ref);
  for (float& v : cand) v += 0.1f;
  const Comparison c = compareAO(w, h, cand, ref, std::vector<float>(ref.size(), 3.0f));
  EXPECT_NEAR(*c.interior.bias, 0.1, 1e-6);
  EXPECT_NEAR(*c.interior.mae, 0.1, 1e-6);
  EXPECT_NEAR(*c.interior.rmse, 0.1, 1e-6);
  EXPECT_NEAR(*c.interior.psnr, 20.0, 1e-4);

  const Comparison darker = compareAO(w, h, ref, cand, std::vector<float>(ref.size(), 3.0f));
  EXPECT_NEAR(*darker.interior.bias, -0.1, 1e-6);
  EXPECT_NEAR(*darker.interior.mae, 0.1, 1e-6);
}

TEST(CompareMetrics, OccludedAndOpenSubsets) {
  // ref 0.5 is occluded (< 0.9), 0.95 neither, 1.0 and 0.99 open (> 0.98).
  const std::vector<float> ref = {0.5f, 0.95f, 1.0f, 0.99f};
  const std::vector<float> cand = {0.625f, 0.5f, 0.75f, 0.99f};
  const Comparison c = compareAO(4, 1, cand, ref, std::vector<float>(4, 1.0f));
  EXPECT_EQ(c.interior.pixels, 4u);
  EXPECT_EQ(c.interior.pixels_occluded, 1u);
  EXPECT_EQ(c.interior.pixels_open, 2u);
  EXPECT_NEAR(*c.interior.mae_occluded, 0.125, 1e-6);
  EXPECT_NEAR(*c.interior.mae_open, 0.125, 1e-6);  // (0.25 + 0) / 2: false occlusion
  EXPECT_NEAR(*c.interior.mae, (0.125 + 0.45 + 0.25) / 4, 1e-6);

  // No occluded pixel: that metric is absent, not NaN.
  const std::vector<float> open = {1.0f, 1.0f, 0.99f, 0.99f};
  const Comparison o = compareAO(4, 1, open, open, std::vector<float>(4, 1.0f));
  EXPECT_EQ(o.interior.pixels_occluded, 0u);
  EXPECT_FALSE(o.interior.mae_occluded.has_value());
  EXPECT_EQ(*o.interior.mae_open, 0.0);
  EXPECT_TRUE(json::parse(comparisonJson(o))["interior"]["mae_occluded"].is_null());
}

// Expands a picture ('#' = 1) into a mask, for readable expectations.
std::vector<uint8_t> maskOf(const std::vector<std::string>& rows) {
  std::vector<uint8_t> m;
  for (const std::string& r : rows)
    for (char ch : r) m.push_back(ch == '#');
  return m;
}

TEST(CompareMasks, DepthStepMarksBothSides) {
  const int w = 6, h = 3;
  std::vector<float> depth(w * h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) depth[size_t(y * w + x)] = x < 3 ? 1.0f : 2.0f;
  EXPECT_EQ(silhouetteMask(w, h, depth), maskOf({"..##..", "..##..", "..##.."}));
}

TEST(CompareMasks, JumpThresholdIsFivePercentOfTheCentre) {
  auto step = [](float far) { return silhouetteMask(4, 1, {1.0f, 1.0f, far, far}); };
  EXPECT_EQ(step(1.04f), maskOf({"...."}));
  EXPECT_EQ(step(1.06f), maskOf({".##."}));  // 0.06 / 1.06 > 0.05 on the far side too
  // 1.0 -> 1.051: 5.1% of the near pixel, 4.85% of the far one.
  EXPECT_EQ(step(1.051f), maskOf({".#.."}));

  // A slope of 3% per pixel is a surface, not an edge.
  std::vector<float> slope(8);
  for (int x = 0; x < 8; ++x) slope[size_t(x)] = 1.0f + 0.03f * float(x);
  EXPECT_EQ(silhouetteMask(8, 1, slope), maskOf({"........"}));
}

TEST(CompareMasks, SkyNeighboursMakeSilhouettesAndSkyIsNeverOne) {
  // Every kind of sky: Cycles' 1e10, beyond the threshold, infinite, NaN, zero, negative.
  const std::vector<float> depth = {1.0f, 1.0f, 1.0f,       1.0f,  1.0f,  //
                                    1.0f, 1.0f, kCyclesSky, 1.0f,  1.0f,  //
                                    1.0f, 1.0f, 1.0f,       1.0f,  1.0f,  //
                                    1.0f, 1.0f, 1.0f,       1.0f,  1.0f,  //
                                    kInf, kNaN, 0.0f,       -1.0f, 2e9f};
  EXPECT_EQ(geometryMask(5, 5, depth), maskOf({"#####", "##.##", "#####", "#####", "....."}));
  EXPECT_EQ(silhouetteMask(5, 5, depth), maskOf({".###.", ".#.#.", ".###.", "#####", "....."}));
}

TEST(CompareMetrics, SkyIsMaskedByDepthNotByAO) {
  // Cycles writes AO 0 on the sky; the candidate has 1 there. Only geometry counts.
  const int w = 8, h = 6;
  std::vector<float> depth(w * h, 4.0f), ref = smoothImage(w, h);
  for (int x = 0; x < w; ++x) depth[size_t(x)] = kCyclesSky;  // the top row is sky
  std::vector<float> cand(ref);
  for (int x = 0; x < w; ++x) {
    ref[size_t(x)] = 0.0f;
    cand[size_t(x)] = 1.0f;
  }
  const Comparison c = compareAO(w, h, cand, ref, depth);
  EXPECT_EQ(c.sky_pixels, size_t(w));
  EXPECT_EQ(c.geometry_pixels, size_t(w * (h - 1)));
  EXPECT_EQ(c.silhouette.pixels, size_t(w));  // the row below the sky
  EXPECT_EQ(c.interior.pixels, size_t(w * (h - 2)));
  EXPECT_EQ(*c.interior.rmse, 0.0);
  EXPECT_EQ(*c.silhouette.rmse, 0.0);
  EXPECT_DOUBLE_EQ(*c.interior.ssim, 1.0);
  EXPECT_DOUBLE_EQ(*c.silhouette.ssim, 1.0);

  const std::vector<float> diff = aoDifference(w, h, cand, ref, depth);
  for (float v : diff) EXPECT_EQ(v, 0.0f);

  // A lower sky threshold (EEVEE writes 65504) turns far geometry into sky.
  std::fill(depth.begin(), depth.begin() + w, 65504.0f);
  CompareOptions eevee;
  eevee.sky_depth = 60000.0f;
  EXPECT_EQ(compareAO(w, h, cand, ref, depth, eevee).sky_pixels, size_t(w));
  EXPECT_EQ(compareAO(w, h, cand, ref, depth).sky_pixels, 0u);
}

TEST(CompareMetrics, NonFiniteAndOutOfRangeAreCountedNotAveraged) {
  const int w = 4, h = 2;
  // The last pixel is sky: its NaN still counts, as the counts cover every pixel.
  const std::vector<float> depth = {1, 1, 1, 1, 1, 1, 1, kCyclesSky};
  const std::vector<float> ref = {0.5f, 0.5f, 0.5f, 0.5f, 0.5f, 0.5f, kNaN, 0.0f};
  const std::vector<float> cand = {kNaN, kInf, -0.5f, 1.5f, 0.5f, 0.5f, 0.5f, kNaN};
  const Comparison c = compareAO(w, h, cand, ref, depth);
  EXPECT_EQ(c.nonfinite, 3u);
  EXPECT_EQ(c.out_of_range, 2u);
  EXPECT_EQ(c.reference_nonfinite, 1u);
  EXPECT_EQ(c.reference_out_of_range, 0u);
  // Left out: the two non-finite candidates and the non-finite reference. The two pixels
  // beside the sky with a finite reference are silhouette, two more are interior.
  EXPECT_EQ(c.silhouette.pixels, 2u);
  EXPECT_EQ(c.interior.pixels, 2u);
  // Out-of-range values are errors like any other: -1 and +1.
  EXPECT_NEAR(*c.silhouette.mae, 1.0, 1e-6);
  EXPECT_NEAR(*c.silhouette.bias, 0.0, 1e-6);
  EXPECT_EQ(*c.interior.mae, 0.0);
  for (const AOMetrics* m : {&c.interior, &c.silhouette})
    EXPECT_TRUE(!std::isnan(*m->rmse) && !std::isnan(*m->ssim) && !std::isnan(*m->psnr));
  const std::string text = comparisonJson(c);
  EXPECT_EQ(text.find("NaN"), std::string::npos) << text;
  EXPECT_EQ(text.find("nan"), std::string::npos) << text;
}

TEST(CompareSsim, ConstantImagesGiveTheLuminanceTerm) {
  // No variance: SSIM reduces to (2 mx my + C1) / (mx^2 + my^2 + C1).
  const std::vector<float> depth(100, 1.0f);
  const Comparison c =
      compareAO(10, 10, std::vector<float>(100, 0.5f), std::vector<float>(100, 0.625f), depth);
  EXPECT_NEAR(*c.interior.ssim, (2 * 0.5 * 0.625 + kSsimC1) / (0.25 + 0.390625 + kSsimC1), 1e-9);
}

TEST(CompareSsim, DecreasesWithNoise) {
  const int w = 64, h = 64;
  const std::vector<float> ref = smoothImage(w, h);
  const std::vector<float> depth(ref.size(), 5.0f);
  double previous = 1.0;
  for (float sigma : {0.01f, 0.03f, 0.1f, 0.3f}) {
    const double ssim = *compareAO(w, h, noisy(ref, sigma, 7), ref, depth).interior.ssim;
    EXPECT_LT(ssim, previous) << "sigma " << sigma;
    EXPECT_GT(ssim, 0.0) << "sigma " << sigma;
    previous = ssim;
  }
  EXPECT_LT(previous, 0.5);
}

TEST(CompareMetrics, RejectsMismatchedSizes) {
  const std::vector<float> four(4, 1.0f), five(5, 1.0f);
  EXPECT_THROW(compareAO(2, 2, four, five, four), Error);
  EXPECT_THROW(compareAO(2, 2, four, four, five), Error);
  EXPECT_THROW(compareAO(0, 0, {}, {}, {}), Error);
}

TEST(CompareDiff, ColourMap) {
  const std::vector<float> depth = {1, 1, 1, 1, 1, 1, kCyclesSky};
  const std::vector<float> diff = {0.0f, -0.25f, -1.0f, 0.5f, 0.125f, kNaN, 0.0f};
  const std::vector<uint8_t> rgb = diffColours(7, 1, diff, depth);
  const std::vector<uint8_t> expected = {255, 255, 255,   // agreement: white
                                         0,   0,   255,   // too dark: blue
                                         0,   0,   255,   // saturated
                                         255, 0,   0,     // too open: red
                                         255, 128, 128,   // half way
                                         255, 0,   255,   // non-finite: magenta
                                         128, 128, 128};  // sky: grey
  EXPECT_EQ(rgb, expected);
}

}  // namespace
}  // namespace ssao
