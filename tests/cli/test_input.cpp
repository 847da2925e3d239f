// End-to-end tests of the `ssao` command line, run as a subprocess in a fresh directory per
// test (CliTest, tests/support/cli_fixture.hpp): inputs `ssao render` cannot use (missing
// channels, random bytes, truncated or lying EXRs) and depths it treats as sky.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "cli_fixture.hpp"
#include "ssao/exr_io.hpp"

namespace ssao {
namespace {

namespace fs = std::filesystem;
using namespace ssao::testing;

class CliChannels : public CliTest {};
class CliInput : public CliTest {};

// --- channels -----------------------------------------------------------------------------

TEST_F(CliChannels, MissingDepthChannelIsNamed) {
  const RunResult r =
      ssao({"render", kBlenderExr.string(), "-o", p("out.exr"), "--depth", "NoSuchChannel"});
  expectError(r, 1, "NoSuchChannel");
}

TEST_F(CliChannels, MissingNormalChannelsAreNamed) {
  const RunResult r =
      ssao({"render", kBlenderExr.string(), "-o", p("out.exr"), "--normal", "NoSuch"});
  expectError(r, 1, "NoSuch");
}

// --- bad inputs ---------------------------------------------------------------------------

TEST_F(CliInput, RandomBytesAreAnInputError) {
  std::mt19937 random(12345);
  std::string bytes(4096, '\0');
  for (char& c : bytes) c = static_cast<char>(random() & 0xff);
  writeBytes(path("x.exr"), bytes);
  const RunResult r = ssao({"render", p("x.exr"), "-o", p("out.exr"), "--fov-x", "60"});
  expectError(r, 1, "x.exr");
}

TEST_F(CliInput, TruncatedExrIsAnInputError) {
  const std::string whole = readBytes(kBlenderExr);
  ASSERT_GT(whole.size(), 1000u);
  writeBytes(path("half.exr"), whole.substr(0, whole.size() / 2));
  copyIn(kBlenderJson, "half.json");
  const RunResult r = ssao({"render", p("half.exr"), "-o", p("out.exr")});
  expectError(r, 1, "half.exr");
}

// A 9 KB EXR whose header declares 16384x16384: refused from the file's size at once, not
// after allocating gigabytes and reading to an early end of file.
TEST_F(CliInput, HugeDataWindowInASmallFileIsRefused) {
  std::mt19937 random(9);
  std::uniform_real_distribution<float> uniform(1.0f, 100.0f);
  std::vector<float> depth(48 * 48);
  for (float& d : depth) d = uniform(random);
  writeSingleChannelExr(p("small.exr"), 48, 48, depth, "Z");
  std::string bytes = readBytes(path("small.exr"));
  ASSERT_GT(bytes.size(), 1024u * 8) << "the offset table of 16384 rows must fit";
  const std::string tag("dataWindow\0box2i\0", 17);
  const size_t at = bytes.find(tag);
  ASSERT_NE(at, std::string::npos);
  for (int corner : {2, 3})  // xMax, yMax after the size and xMin, yMin
    for (int b = 0; b < 4; ++b)
      bytes[at + tag.size() + 4 + 4 * corner + b] = char((16383u >> (8 * b)) & 0xff);
  writeBytes(path("small.exr"), bytes);
  const auto start = std::chrono::steady_clock::now();
  const RunResult r = ssao({"render", p("small.exr"), "-o", p("out.exr"), "--fov-x", "60"});
  expectError(r, 1, "small.exr");
  EXPECT_TRUE(Contains(r.err, "16384x16384 data window")) << r;
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(3));
}

TEST_F(CliInput, NonFiniteAndNonPositiveDepthsAreSky) {
  constexpr int kWidth = 37;
  constexpr int kHeight = 23;
  const float kInvalid[] = {std::numeric_limits<float>::quiet_NaN(),
                            std::numeric_limits<float>::infinity(),
                            -std::numeric_limits<float>::infinity(),
                            0.0f,
                            -1.5f,
                            1e10f};
  std::vector<float> depth(size_t(kWidth) * kHeight);
  std::vector<bool> invalid(depth.size(), false);
  int next_invalid = 0;
  for (int y = 0; y < kHeight; ++y) {
    for (int x = 0; x < kWidth; ++x) {
      const size_t i = size_t(y) * kWidth + x;
      // A tilted plane from depth 2 to 5 with a bump, a sky band in the top two rows and
      // invalid depths scattered through it.
      depth[i] = 2.0f + 3.0f * float(x + y) / float(kWidth + kHeight - 2) +
                 0.3f * std::sin(0.5f * float(x)) * std::cos(0.4f * float(y));
      if (y < 2) {
        depth[i] = 1e10f;
        invalid[i] = true;
      } else if ((x * 7 + y * 3) % 11 == 0) {
        depth[i] = kInvalid[next_invalid++ % 6];
        invalid[i] = true;
      }
    }
  }
  ASSERT_GT(next_invalid, 12) << "every kind of invalid depth appears at least twice";
  writeSingleChannelExr(p("bad.exr"), kWidth, kHeight, depth, "Z");

  const RunResult r = ssao({"render", p("bad.exr"), "-o", p("out.exr"), "--fov-x", "50"});
  expectSuccess(r);
  ASSERT_TRUE(fs::exists(path("out.exr")));
  const GBuffer ao = readAo(path("out.exr"));
  EXPECT_EQ(ao.width, kWidth);
  EXPECT_EQ(ao.height, kHeight);
  ASSERT_EQ(ao.depth.size(), depth.size());
  expectAoValues(ao.depth, [&](size_t i) { return invalid[i]; });
}

}  // namespace
}  // namespace ssao
