// The accuracy metrics (ssao/compare.hpp) on small hand-made images whose answers are known,
// and `ssao compare` end to end through the built binary.
#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfInputFile.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <nlohmann/json.hpp>
#include <random>
#include <string>
#include <vector>

#include "cli_runner.hpp"
#include "ssao/compare.hpp"
#include "ssao/error.hpp"
#include "ssao/exr_io.hpp"

extern char** environ;

namespace ssao {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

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

std::vector<float> noisy(const std::vector<float>& v, float sigma, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<float> noise(0.0f, sigma);
  std::vector<float> out(v);
  for (float& x : out) x = std::clamp(x + noise(rng), 0.0f, 1.0f);
  return out;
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

// --- the command line ---------------------------------------------------------------------

const fs::path kCli = SSAO_CLI;
const fs::path kBlenderExr = fs::path(SSAO_DATA_DIR) / "blender" / "sphere_on_floor.exr";

using RunResult = ssao::testing::CliRun;

std::string readBytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

bool isOneLine(const std::string& text) {
  return !text.empty() && text.find('\n') == text.size() - 1;
}

class CompareCli : public ::testing::Test {
 protected:
  void SetUp() override {
    static std::atomic<unsigned> counter{0};
    root_ = fs::temp_directory_path() /
            ("ssao-compare-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
    fs::remove_all(root_);
    fs::create_directories(root_ / "work");
  }
  void TearDown() override {
    std::error_code ignored;
    fs::remove_all(root_, ignored);
  }

  std::string p(const std::string& name) const { return (root_ / "work" / name).string(); }

  std::vector<std::string> workFiles() const {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(root_ / "work"))
      names.push_back(e.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
  }

  // Runs `ssao compare ARGS...`, output captured in the test's directory.
  RunResult compare(const std::vector<std::string>& args) const {
    std::vector<std::string> all = {"compare"};
    all.insert(all.end(), args.begin(), args.end());
    return ssao::testing::runSsao(all, root_);
  }

  json compareJson(const std::vector<std::string>& args) const {
    std::vector<std::string> with_json(args);
    with_json.push_back("--json");
    const RunResult r = compare(with_json);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return r.exit_code == 0 ? json::parse(r.out) : json();
  }

 private:
  fs::path root_;
};

ExrChannels channels(int w, int h, const std::vector<std::string>& names,
                     const std::vector<std::vector<float>>& values) {
  ExrChannels e;
  e.width = w;
  e.height = h;
  e.names = names;
  e.values = values;
  return e;
}

TEST_F(CompareCli, FileAgainstItself) {
  const std::string exr = kBlenderExr.string();
  const json j = compareJson({exr, exr, "--cand-channel", "ViewLayer.AO.R"});
  EXPECT_EQ(j["reference"]["channel"], "ViewLayer.AO.R");
  EXPECT_EQ(j["depth_channel"], "ViewLayer.Depth.Z");
  EXPECT_EQ(j["width"], 640);
  EXPECT_EQ(j["height"], 360);
  for (const char* subset : {"interior", "silhouette"}) {
    EXPECT_GT(j[subset]["pixels"].get<int>(), 0) << subset;
    EXPECT_EQ(j[subset]["rmse"], 0.0) << subset;
    EXPECT_TRUE(j[subset]["psnr"].is_null()) << subset;
    EXPECT_DOUBLE_EQ(j[subset]["ssim"].get<double>(), 1.0) << subset;
  }
  EXPECT_EQ(j["nonfinite"], 0);
  EXPECT_EQ(j["out_of_range"], 0);
}

TEST_F(CompareCli, NoisyCandidateAgainstBlenderDefaults) {
  const ExrChannels blender =
      readExrChannels(kBlenderExr.string(), {"ViewLayer.AO.R", "ViewLayer.Depth.Z"});
  const int w = blender.width, h = blender.height;
  const std::vector<float> cand = noisy(blender["ViewLayer.AO.R"], 0.05f, 3);
  writeSingleChannelExr(p("cand.exr"), w, h, cand, "Y");

  const json j = compareJson({p("cand.exr"), kBlenderExr.string()});
  EXPECT_EQ(j["candidate"]["channel"], "Y");
  EXPECT_EQ(j["reference"]["channel"], "ViewLayer.AO.R");
  EXPECT_EQ(j["depth_channel"], "ViewLayer.Depth.Z");
  EXPECT_EQ(j["depth_file"], "reference");
  // The command reports what the library computes.
  const Comparison c =
      compareAO(w, h, cand, blender["ViewLayer.AO.R"], blender["ViewLayer.Depth.Z"]);
  EXPECT_EQ(j["interior"]["pixels"], c.interior.pixels);
  EXPECT_EQ(j["silhouette"]["pixels"], c.silhouette.pixels);
  EXPECT_EQ(j["geometry_pixels"], c.geometry_pixels);
  EXPECT_DOUBLE_EQ(j["interior"]["rmse"].get<double>(), *c.interior.rmse);
  EXPECT_DOUBLE_EQ(j["interior"]["ssim"].get<double>(), *c.interior.ssim);
  EXPECT_DOUBLE_EQ(j["silhouette"]["mae_open"].get<double>(), *c.silhouette.mae_open);
  // Noise of 0.05, a little less where clamping at 0 and 1 cuts it.
  EXPECT_GT(*c.interior.rmse, 0.03);
  EXPECT_LT(*c.interior.rmse, 0.051);
  EXPECT_LT(*c.interior.ssim, 1.0);
  EXPECT_GT(c.sky_pixels, 0u);  // the Blender file's sky (AO 0 there) is left out

  // The default output is a table.
  const RunResult r = compare({p("cand.exr"), kBlenderExr.string()});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("silhouette"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("ViewLayer.AO.R"), std::string::npos) << r.out;
  EXPECT_EQ(r.err, "");
}

TEST_F(CompareCli, DepthFromTheCandidateWhenTheReferenceHasNone) {
  const std::vector<float> ao = {0.5f, 0.75f, 1.0f, 0.25f}, z = {1, 1, 1, kCyclesSky};
  writeExr(p("cand.exr"), channels(2, 2, {"Y", "Z"}, {ao, z}));
  writeExr(p("ref.exr"), channels(2, 2, {"AO.Y"}, {ao}));
  const json j = compareJson({p("cand.exr"), p("ref.exr")});
  EXPECT_EQ(j["reference"]["channel"], "AO.Y");
  EXPECT_EQ(j["depth_channel"], "Z");
  EXPECT_EQ(j["depth_file"], "candidate");
  EXPECT_EQ(j["sky_pixels"], 1);

  // --depth-channel names one; the reference is searched first.
  writeExr(p("ref2.exr"), channels(2, 2, {"AO.Y", "dist"}, {ao, {1, 1, 1, 1}}));
  const json named = compareJson({p("cand.exr"), p("ref2.exr"), "--depth-channel", "dist"});
  EXPECT_EQ(named["depth_file"], "reference");
  EXPECT_EQ(named["sky_pixels"], 0);
}

TEST_F(CompareCli, ErrorsAreOneLine) {
  const std::vector<float> four(4, 1.0f), six(6, 1.0f);
  writeExr(p("small.exr"), channels(2, 2, {"Y"}, {four}));
  writeExr(p("wide.exr"), channels(3, 2, {"AO.Y", "Z"}, {six, six}));
  writeExr(p("nodepth.exr"), channels(2, 2, {"AO.Y"}, {four}));

  RunResult r = compare({p("small.exr"), p("wide.exr")});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_TRUE(isOneLine(r.err)) << r.err;
  EXPECT_NE(r.err.find("2x2"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("3x2"), std::string::npos) << r.err;

  r = compare({p("small.exr"), kBlenderExr.string(), "--cand-channel", "AO.Nope"});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_TRUE(isOneLine(r.err)) << r.err;
  EXPECT_NE(r.err.find("'AO.Nope'"), std::string::npos) << r.err;

  r = compare({p("small.exr"), p("small.exr")});  // no AO.Y nor ViewLayer.AO.R
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_TRUE(isOneLine(r.err)) << r.err;
  EXPECT_NE(r.err.find("AO.Y"), std::string::npos) << r.err;

  r = compare({p("small.exr"), p("nodepth.exr")});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_TRUE(isOneLine(r.err)) << r.err;
  EXPECT_NE(r.err.find("--depth-channel"), std::string::npos) << r.err;

  r = compare({p("small.exr"), p("missing.exr")});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_TRUE(isOneLine(r.err)) << r.err;

  EXPECT_EQ(workFiles(), (std::vector<std::string>{"nodepth.exr", "small.exr", "wide.exr"}));
}

TEST_F(CompareCli, UsageErrorsExitTwo) {
  const std::string exr = kBlenderExr.string();
  for (const std::vector<std::string>& args :
       std::vector<std::vector<std::string>>{{exr, exr, "--bogus"},
                                             {exr},
                                             {exr, exr, exr},
                                             {exr, exr, "--diff"},
                                             {exr, exr, "--ref-channel", ""},
                                             {exr, exr, "--sky-depth", "-1"}}) {
    const RunResult r = compare(args);
    EXPECT_EQ(r.exit_code, 2) << args.back() << ": " << r.err;
    EXPECT_TRUE(isOneLine(r.err)) << r.err;
    EXPECT_EQ(r.out, "");
  }
}

TEST_F(CompareCli, WritesTheDifferenceAsExrAndPng) {
  const std::vector<float> z = {1, 1, 1, kCyclesSky};
  writeExr(p("cand.exr"), channels(2, 2, {"Y"}, {{0.5f, 1.0f, 0.25f, 1.0f}}));
  writeExr(p("ref.exr"), channels(2, 2, {"AO.Y", "Z"}, {{0.75f, 0.5f, 0.25f, 0.0f}, z}));
  const RunResult r =
      compare({p("cand.exr"), p("ref.exr"), "--diff", p("d.exr"), "--diff-png", p("d.png")});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(workFiles(), (std::vector<std::string>{"cand.exr", "d.exr", "d.png", "ref.exr"}));

  Imf::InputFile file(p("d.exr").c_str());
  const Imf::ChannelList& list = file.header().channels();
  const Imf::Channel* y = list.findChannel("Y");
  ASSERT_NE(y, nullptr);
  EXPECT_EQ(y->type, Imf::FLOAT);
  int count = 0;
  for (auto it = list.begin(); it != list.end(); ++it) ++count;
  EXPECT_EQ(count, 1) << "channels other than Y";
  EXPECT_EQ(readExrChannels(p("d.exr"), {"Y"})["Y"],
            (std::vector<float>{-0.25f, 0.5f, 0.0f, 0.0f}));  // 0 on the sky

  const std::string png = readBytes(p("d.png"));
  ASSERT_GT(png.size(), 26u);
  EXPECT_EQ(png.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  EXPECT_EQ(png[25], 2) << "colour type RGB";

  // An output over an input is refused, and the input is left as it was.
  const std::string before = readBytes(p("cand.exr"));
  const RunResult over = compare({p("cand.exr"), p("ref.exr"), "--diff-png", p("cand.exr")});
  EXPECT_EQ(over.exit_code, 1);
  EXPECT_TRUE(isOneLine(over.err)) << over.err;
  EXPECT_EQ(readBytes(p("cand.exr")), before);
}

}  // namespace
}  // namespace ssao
