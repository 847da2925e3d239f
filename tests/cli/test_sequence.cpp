// End-to-end tests of the `ssao` command line, run as a subprocess in a fresh directory per
// test (CliTest, tests/support/cli_fixture.hpp): sequences of frames with `ssao render`
// (frame patterns, --frames, lists of inputs, --keep-going, --skip-existing, the progress
// bar).
#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "cli_fixture.hpp"
#include "ssao/exr_io.hpp"

namespace ssao {
namespace {

namespace fs = std::filesystem;
using namespace ssao::testing;

// --- sequences ----------------------------------------------------------------------------

class CliSequence : public CliTest {
 protected:
  // Lines of stderr that contain `part`.
  static int linesWith(const std::string& text, const std::string& part) {
    int count = 0;
    for (size_t at = 0; at < text.size();) {
      const size_t end = std::min(text.find('\n', at), text.size());
      count += text.substr(at, end - at).find(part) != std::string::npos;
      at = end + 1;
    }
    return count;
  }
  void expectAo(const std::string& name) const {
    ASSERT_TRUE(fs::exists(path(name))) << name;
    const GBuffer ao = readAo(path(name));
    EXPECT_EQ(ao.width, kBlenderWidth);
    expectAoValues(ao.depth, [](size_t) { return false; });
  }
};

TEST_F(CliSequence, HashPatternRendersEveryFrameOfTheRange) {
  for (const char* f : {"shot.0001.exr", "shot.0002.exr", "shot.0003.exr"}) addInput(f);
  const RunResult r =
      ssao({"render", p("shot.####.exr"), "-o", p("ao.####.exr"), "--frames", "1-3"});
  expectSuccess(r);
  for (const char* f : {"ao.0001.exr", "ao.0002.exr", "ao.0003.exr"}) expectAo(f);
  // Not a terminal: one plain line per frame, then the summary.
  EXPECT_EQ(linesWith(r.err, "-> '"), 3) << r;
  EXPECT_TRUE(Contains(r.err, "3 done, 0 failed, 0 skipped of 3 frames")) << r;
  EXPECT_TRUE(Contains(r.err, "ms device per frame done")) << r;
  // The same frame renders to the same AO as a single render of it.
  expectSuccess(ssao({"render", p("shot.0002.exr"), "-o", p("single.exr")}));
  EXPECT_EQ(readAo(path("ao.0002.exr")).depth, readAo(path("single.exr")).depth);
}

// On a terminal: one bar redrawn in place with frames/s and the time left, then the summary.
TEST_F(CliSequence, TerminalShowsAProgressBar) {
  for (const char* f : {"shot.0001.exr", "shot.0002.exr", "shot.0003.exr"}) addInput(f);
  const int master = ::posix_openpt(O_RDWR | O_NOCTTY);
  if (master < 0) GTEST_SKIP() << "no pseudo-terminal here: " << std::strerror(errno);
  ASSERT_EQ(::grantpt(master), 0);
  ASSERT_EQ(::unlockpt(master), 0);
  const std::string terminal = ::ptsname(master);
  const RunResult r = ssao::testing::runSsao(
      {"render", p("shot.####.exr"), "-o", p("ao.####.exr"), "--frames", "1-3"}, root_, {},
      terminal);
  expectSuccess(r);
  std::string shown;  // well below the terminal's buffer, so the run never blocked on it
  ::fcntl(master, F_SETFL, O_NONBLOCK);
  char buffer[4096];
  for (ssize_t got; (got = ::read(master, buffer, sizeof buffer)) > 0;) shown.append(buffer, got);
  ::close(master);
  EXPECT_TRUE(Contains(shown, "\r\033[K[")) << shown;
  EXPECT_TRUE(Contains(shown, "3/3 frame 3")) << shown;
  EXPECT_TRUE(Contains(shown, "frames/s")) << shown;
  EXPECT_TRUE(Contains(shown, "ETA")) << shown;
  EXPECT_FALSE(Contains(shown, "-> '")) << "plain per-frame lines on a terminal: " << shown;
  EXPECT_TRUE(Contains(shown, "3 done, 0 failed, 0 skipped of 3 frames")) << shown;
}

TEST_F(CliSequence, PrintfPatternWithAListOfFramesAndRanges) {
  for (const char* f : {"s.0007.exr", "s.0009.exr", "s.0010.exr", "s.0011.exr"}) addInput(f);
  expectSuccess(ssao({"render", p("s.%04d.exr"), "-o", p("o.%04d.exr"), "--frames", "7,9-11"}));
  for (const char* f : {"o.0007.exr", "o.0009.exr", "o.0010.exr", "o.0011.exr"}) expectAo(f);
  EXPECT_FALSE(fs::exists(path("o.0008.exr")));
  // %d without padding, # of a different width.
  expectSuccess(ssao({"render", p("s.0007.exr"), p("s.0009.exr"), "-o", p("n.%d.exr")}));
  expectAo("n.7.exr");
  expectAo("n.9.exr");
  expectSuccess(ssao({"render", p("s.%04d.exr"), "-o", p("w.######.exr"), "--frames", "10"}));
  expectAo("w.000010.exr");
}

// A frame of another size gets an effect of its size; each frame renders as it does alone.
TEST_F(CliSequence, FramesOfDifferentSizes) {
  const std::string scene = (fs::path(SSAO_DATA_DIR) / "scenes" / "contact.json").string();
  expectSuccess(ssao({"scene", scene, "-o", p("s.1.exr"), "--width", "64", "--spp", "4"}));
  expectSuccess(ssao({"scene", scene, "-o", p("s.2.exr"), "--width", "97", "--spp", "4"}));
  expectSuccess(ssao({"scene", scene, "-o", p("s.3.exr"), "--width", "64", "--spp", "4"}));
  expectSuccess(ssao({"render", p("s.#.exr"), "-o", p("ao.#.exr"), "--frames", "1-3"}));
  for (const char* frame : {"1", "2", "3"}) {
    SCOPED_TRACE(frame);
    expectSuccess(ssao({"render", p("s." + std::string(frame) + ".exr"), "-o", p("alone.exr")}));
    const GBuffer in_sequence = readAo(path("ao." + std::string(frame) + ".exr"));
    EXPECT_EQ(in_sequence.width, frame == std::string("2") ? 97 : 64);
    EXPECT_EQ(in_sequence.depth, readAo(path("alone.exr")).depth);
  }
}

TEST_F(CliSequence, ListOfInputsIsNumberedByTheirNames) {
  addInput("a_1001.exr");
  addInput("a_1002.exr");
  const RunResult r = ssao({"render", p("a_1001.exr"), p("a_1002.exr"), "-o", p("ao.#.exr"),
                            "--png", p("ao.#.png"), "--report", p("r.#.json")});
  expectSuccess(r);
  for (const char* f : {"ao.1001.exr", "ao.1002.exr"}) expectAo(f);
  for (const char* f : {"ao.1001.png", "ao.1002.png", "r.1001.json", "r.1002.json"})
    EXPECT_TRUE(fs::exists(path(f))) << f;
  // Each frame's camera is the JSON beside that frame.
  EXPECT_TRUE(
      Contains(readJson(path("r.1002.json"))["camera_source"].get<std::string>(), "a_1002.json"));
  EXPECT_EQ(readJson(path("r.1002.json"))["kernel_launch"], "steady state");
}

TEST_F(CliSequence, EachFrameReadsItsOwnCamera) {
  addInput("c.0001.exr");
  addInput("c.0002.exr");
  writeBytes(path("c.0002.json"), "{\"fov_x_deg\": 500}");  // frame 2's camera is broken
  const RunResult r =
      ssao({"render", p("c.####.exr"), "-o", p("o.####.exr"), "--frames", "1-2", "--keep-going"});
  EXPECT_EQ(r.exit_code, 1) << r;
  EXPECT_TRUE(fs::exists(path("o.0001.exr")));
  EXPECT_FALSE(fs::exists(path("o.0002.exr")));
  EXPECT_EQ(linesWith(r.err, "frame 2: camera file '" + p("c.0002.json") + "'"), 1) << r;
}

TEST_F(CliSequence, MissingFrameStopsTheRunUnlessKeepGoing) {
  addInput("shot.0001.exr");
  addInput("shot.0003.exr");
  const std::vector<std::string> args = {"render",         p("shot.####.exr"), "-o",
                                         p("ao.####.exr"), "--frames",         "1-3"};
  const RunResult stop = ssao(args);
  EXPECT_TRUE(stop.exited);
  EXPECT_EQ(stop.exit_code, 1) << stop;
  EXPECT_EQ(linesWith(stop.err, "frame 2: "), 1) << stop;
  EXPECT_TRUE(Contains(stop.err, "shot.0002.exr")) << stop;
  EXPECT_TRUE(Contains(stop.err, "1 done, 1 failed, 0 skipped of 3 frames")) << stop;
  EXPECT_TRUE(Contains(stop.err, "stopped at the first failure")) << stop;
  EXPECT_TRUE(fs::exists(path("ao.0001.exr")));
  EXPECT_FALSE(fs::exists(path("ao.0003.exr")));

  std::vector<std::string> keep = args;
  keep.push_back("--keep-going");
  const RunResult going = ssao(keep);
  EXPECT_EQ(going.exit_code, 1) << going;  // a frame failed: the run is not a success
  EXPECT_TRUE(Contains(going.err, "shot.0002.exr")) << going;
  EXPECT_TRUE(Contains(going.err, "2 done, 1 failed, 0 skipped of 3 frames")) << going;
  EXPECT_FALSE(Contains(going.err, "stopped")) << going;
  expectAo("ao.0003.exr");
  for (const std::string& name : listing())
    EXPECT_EQ(name.find("partial"), std::string::npos) << name << " left behind";
}

TEST_F(CliSequence, CorruptFrameIsNamedAndTheOthersRender) {
  addInput("shot.0001.exr");
  addInput("shot.0002.exr");
  writeBytes(path("shot.0002.exr"), readBytes(kBlenderExr).substr(0, 5000));  // truncated
  const RunResult r = ssao(
      {"render", p("shot.####.exr"), "-o", p("ao.####.exr"), "--frames", "2,1", "--keep-going"});
  EXPECT_EQ(r.exit_code, 1) << r;
  EXPECT_EQ(linesWith(r.err, "shot.0002.exr"), 1) << r;
  EXPECT_FALSE(fs::exists(path("ao.0002.exr")));
  expectAo("ao.0001.exr");
}

TEST_F(CliSequence, SkipExistingLeavesRenderedFramesAndRendersTheRest) {
  for (const char* f : {"shot.0001.exr", "shot.0002.exr", "shot.0003.exr"}) addInput(f);
  expectSuccess(ssao({"render", p("shot.####.exr"), "-o", p("ao.####.exr"), "--frames", "1-2"}));
  // A frame the first chunk wrote is not touched again: its file (renamed into place) is the
  // same inode with the same bytes.
  const std::string earlier = readBytes(path("ao.0002.exr"));
  const auto inode = [&](const char* name) {
    struct stat st {};
    ::stat(p(name).c_str(), &st);
    return st.st_ino;
  };
  const ino_t earlier_inode = inode("ao.0002.exr");
  const std::vector<std::string> args = {
      "render", p("shot.####.exr"), "-o", p("ao.####.exr"), "--frames", "1-3", "--skip-existing"};
  const RunResult r = ssao(args);
  expectSuccess(r);
  EXPECT_TRUE(Contains(r.err, "1 done, 0 failed, 2 skipped of 3 frames")) << r;
  EXPECT_EQ(readBytes(path("ao.0002.exr")), earlier);
  EXPECT_EQ(inode("ao.0002.exr"), earlier_inode);
  expectAo("ao.0003.exr");
  // Idempotent: the same chunk again does nothing.
  const RunResult again = ssao(args);
  expectSuccess(again);
  EXPECT_TRUE(Contains(again.err, "0 done, 0 failed, 3 skipped of 3 frames")) << again;
  // A frame counts as done only when every output it asks for exists.
  const RunResult with_png = ssao({"render", p("shot.####.exr"), "-o", p("ao.####.exr"), "--png",
                                   p("ao.####.png"), "--frames", "1-3", "--skip-existing"});
  expectSuccess(with_png);
  EXPECT_TRUE(Contains(with_png.err, "3 done, 0 failed, 0 skipped")) << with_png;
}

TEST_F(CliSequence, BadPatternsAndFrameListsAreOneLineUsageErrors) {
  addInput("shot.0001.exr");
  const std::string in = p("shot.####.exr"), out = p("ao.####.exr");
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
      {{in, "-o", out, "--frames", "5-1"}, "ends before it starts"},
      {{in, "-o", out, "--frames", "1,1"}, "listed twice"},
      {{in, "-o", out, "--frames", "a-3"}, "not a frame number"},
      {{in, "-o", out, "--frames", "-3"}, "not a frame number"},
      {{in, "-o", out, "--frames", "1-"}, "not a frame number"},
      {{in, "-o", out, "--frames", "0-99999999"}, "more than"},
      {{in, "-o", out}, "give its frames with --frames"},
      {{p("shot.0001.exr"), "-o", out, "--frames", "1-3"}, "--frames needs a frame pattern"},
      {{in, "-o", p("ao.exr"), "--frames", "1"}, "has no frame placeholder"},
      {{in, "-o", out, "--png", p("a.png"), "--frames", "1"}, "--png"},
      {{p("s.#.#.exr"), "-o", out, "--frames", "1"}, "2 frame placeholders"},
      {{in, "-o", p("ao.%5d.exr"), "--frames", "1"}, "-o: '%5d' in"},
      {{in, p("shot.0001.exr"), "-o", out}, "is one input"},
      {{p("shot.0001.exr"), p("shot.0001.exr"), "-o", p("x.exr")}, "2 inputs"},
      {{p("shot.0001.exr"), p("x.exr"), "-o", out}, "has no frame number"},
      {{p("shot.0001.exr"), p("b/shot.0001.exr"), "-o", out}, "two inputs have frame number 1"},
      {{p("shot.0001.exr"), "-o", p("o.exr"), "--layer", "X"}, "--merge only"},
      {{p("shot.0001.exr"), "-o", p("o.exr"), "--half"}, "--merge only"},
      {{p("shot.0001.exr"), "-o", p("o.exr"), "--merge", "--compression", "lzma"},
       "--compression must be one of"},
      {{p("shot.0001.exr"), "-o", p("o.exr"), "--merge", "--layer", "A..B"}, "--layer"},
  };
  for (const auto& [args, mention] : cases) {
    std::vector<std::string> all = {"render"};
    all.insert(all.end(), args.begin(), args.end());
    SCOPED_TRACE(all[1] + " ... " + mention);
    expectError(ssao(all), 2, mention, {"ao.0001.exr", "ao.exr", "o.exr", "x.exr"});
  }
}

TEST_F(CliSequence, NoFrameWritesOverAnInputOfTheSequence) {
  addInput("shot.0001.exr");
  addInput("shot.0002.exr");
  const std::string before = readBytes(path("shot.0001.exr"));
  // The output pattern names the inputs themselves, or another frame's camera file.
  expectError(ssao({"render", p("shot.####.exr"), "-o", p("shot.####.exr"), "--frames", "1-2"}), 1,
              "shot.0001.exr", {});
  expectError(ssao({"render", p("shot.####.exr"), "-o", p("out.####.exr"), "--report",
                    p("shot.####.json"), "--frames", "1-2"}),
              1, "shot.0001.json", {"out.0001.exr"});
  EXPECT_EQ(readBytes(path("shot.0001.exr")), before);
}

}  // namespace
}  // namespace ssao
