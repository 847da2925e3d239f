// `ssao compare` end to end: the built binary run as a subprocess in a fresh directory per test
// (CliTest, tests/support/cli_fixture.hpp), its JSON and table against what the library
// computes, its errors and its difference images.
#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfInputFile.h>
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

#include "cli_fixture.hpp"
#include "ssao/compare.hpp"
#include "ssao/exr_io.hpp"
#include "test_inputs.hpp"

namespace ssao {
namespace {

using nlohmann::json;
using namespace ssao::testing;

constexpr float kCyclesSky = 1e10f;

class CompareCli : public CliTest {
 protected:
  // The names in work/, sorted.
  std::vector<std::string> workFiles() const {
    const std::set<std::string> names = listing();
    return std::vector<std::string>(names.begin(), names.end());
  }

  // Runs `ssao compare ARGS...`, output captured in the test's directory.
  RunResult compare(const std::vector<std::string>& args) const {
    std::vector<std::string> all = {"compare"};
    all.insert(all.end(), args.begin(), args.end());
    return ssao(all);
  }

  json compareJson(const std::vector<std::string>& args) const {
    std::vector<std::string> with_json(args);
    with_json.push_back("--json");
    const RunResult r = compare(with_json);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return r.exit_code == 0 ? json::parse(r.out) : json();
  }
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
  EXPECT_TRUE(IsOneLine(r.err)) << r.err;
  EXPECT_NE(r.err.find("2x2"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("3x2"), std::string::npos) << r.err;

  r = compare({p("small.exr"), kBlenderExr.string(), "--cand-channel", "AO.Nope"});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_TRUE(IsOneLine(r.err)) << r.err;
  EXPECT_NE(r.err.find("'AO.Nope'"), std::string::npos) << r.err;

  r = compare({p("small.exr"), p("small.exr")});  // no AO.Y nor ViewLayer.AO.R
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_TRUE(IsOneLine(r.err)) << r.err;
  EXPECT_NE(r.err.find("AO.Y"), std::string::npos) << r.err;

  r = compare({p("small.exr"), p("nodepth.exr")});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_TRUE(IsOneLine(r.err)) << r.err;
  EXPECT_NE(r.err.find("--depth-channel"), std::string::npos) << r.err;

  r = compare({p("small.exr"), p("missing.exr")});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_TRUE(IsOneLine(r.err)) << r.err;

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
    EXPECT_TRUE(IsOneLine(r.err)) << r.err;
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
  EXPECT_TRUE(IsOneLine(over.err)) << over.err;
  EXPECT_EQ(readBytes(p("cand.exr")), before);
}

}  // namespace
}  // namespace ssao
