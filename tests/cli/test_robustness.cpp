// End-to-end tests of the `ssao` command line, run as a subprocess in a fresh directory per
// test (CliTest, tests/support/cli_fixture.hpp): what happens to the files around a run that is
// attacked, interrupted, given awkward names or a broken environment, or asked to skip work
// that is already done (docs/ROBUSTNESS.md, bad input).
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include "cli_fixture.hpp"

namespace ssao {
namespace {

namespace fs = std::filesystem;
using namespace ssao::testing;

class CliRobustness : public CliTest {
 protected:
  RunResult run(const std::vector<std::string>& args, const CliStreams& streams,
                const std::vector<std::string>& env = {}) const {
    return waitSsao(startSsao(args, root_, env, streams));
  }
  ino_t inode(const std::string& name) const {
    struct stat st {};
    return ::stat(p(name).c_str(), &st) == 0 ? st.st_ino : 0;
  }
  // The names in work/ that are not among `expected`.
  std::set<std::string> leftOver(const std::set<std::string>& expected) const {
    std::set<std::string> extra;
    for (const std::string& name : listing())
      if (!expected.count(name)) extra.insert(name);
    return extra;
  }
};

std::string join(const std::set<std::string>& names) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

// --- temporary files ----------------------------------------------------------------------

// A link planted at every temporary name a run could once be predicted to use (the output's
// name with the process id, as the shell's $$ is the id of the ssao it execs) must not be
// written through: the input it points to stays as it was.
TEST_F(CliRobustness, APlantedLinkNeverRedirectsATemporaryFile) {
  addInput("in.exr");
  const std::string before = readBytes(path("in.exr"));
  CliStreams streams;
  streams.program = {"/bin/sh", "-c",
                     "cd \"$1\" && ln -s in.exr o.exr.partial-$$ && "
                     "ln -s in.exr o.exr.partial-$$.tmp-$$-0 && ln -s in.exr o.exr.tmp-$$-0 && "
                     "exec \"$SSAO\" render in.exr -o o.exr",
                     "sh", dir().string()};
  expectSuccess(run({}, streams));
  EXPECT_EQ(readBytes(path("in.exr")), before) << "the input was written through a link";
  EXPECT_EQ(readAo(path("o.exr")).width, kBlenderWidth);
}

// Output names up to the file system's 255 bytes work: the temporary names beside them fit too.
TEST_F(CliRobustness, OutputNamesOf255BytesWork) {
  addInput("in.exr");
  const std::string stem(251, 'a');
  expectSuccess(ssao({"render", p("in.exr"), "-o", p(stem + ".exr"), "--png", p(stem + ".png"),
                      "--report", p(std::string(250, 'r') + ".json")}));
  EXPECT_EQ(readAo(path(stem + ".exr")).height, kBlenderHeight);
  EXPECT_TRUE(fs::exists(path(stem + ".png")));
  EXPECT_EQ(leftOver({"in.exr", "in.json", stem + ".exr", stem + ".png",
                      std::string(250, 'r') + ".json"}),
            std::set<std::string>{});
}

// SIGINT, SIGTERM and SIGHUP in the middle of writing remove the run's temporary files (beside
// the outputs, and in its private temporary directory) and end it with that signal. The run is
// held there by a FIFO output, which is written through at commit time and blocks until read.
TEST_F(CliRobustness, SignalsRemoveTheTemporaryFiles) {
  addInput("in.exr");
  const fs::path tmp = root_ / "tmp";
  fs::create_directories(tmp);
  for (const int signal : {SIGINT, SIGTERM, SIGHUP}) {
    ASSERT_EQ(::mkfifo(p("preview.png").c_str(), 0600), 0);
    const CliProcess process =
        startSsao({"render", p("in.exr"), "-o", p("o.exr"), "--png", p("preview.png")}, root_,
                  {"TMPDIR=" + tmp.string()});
    // Waiting for the preview staged in the private directory (the EXR is staged beside its
    // target before it): the run is then blocked on the FIFO.
    const auto staged = [&] {
      for (const auto& directory : fs::directory_iterator(tmp))
        if (!fs::is_empty(directory.path())) return true;
      return false;
    };
    for (int i = 0; i < 600 && !staged(); ++i)
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    ASSERT_TRUE(staged()) << "the run never staged its preview";
    bool beside = false;
    for (const std::string& name : listing()) beside |= name.rfind("o.exr.tmp-", 0) == 0;
    EXPECT_TRUE(beside) << join(listing());
    ::kill(process.pid, signal);
    const RunResult r = waitSsao(process);
    EXPECT_FALSE(r.exited) << r;
    EXPECT_EQ(r.signal, signal) << r;
    EXPECT_EQ(leftOver({"in.exr", "in.json", "preview.png"}), std::set<std::string>{})
        << "left behind after signal " << signal;
    EXPECT_TRUE(fs::is_empty(tmp)) << "the private directory was left in " << tmp;
    fs::remove(path("preview.png"));
  }
}

// --- names ----------------------------------------------------------------------------------

// One existing input and no --frames: '#' and '%' are parts of file names.
TEST_F(CliRobustness, NamesWithHashAndPercentAreLiteral) {
  addInput("take#2.exr");
  expectSuccess(ssao({"render", p("take#2.exr"), "-o", p("o.exr")}));
  EXPECT_TRUE(fs::exists(path("o.exr")));
  addInput("100%done.exr");
  expectSuccess(ssao({"render", p("100%done.exr"), "-o", p("x%d#.exr"), "--png", p("#%04d.png")}));
  EXPECT_TRUE(fs::exists(path("x%d#.exr")));
  EXPECT_TRUE(fs::exists(path("#%04d.png")));
  fs::create_directories(path("dir#1"));
  expectSuccess(ssao({"render", p("take#2.exr"), "-o", p("dir#1/o.exr")}));
  EXPECT_TRUE(fs::exists(path("dir#1/o.exr")));
}

// In a sequence's pattern "%%" is a literal '%', and a printf placeholder leaves '#' literal.
TEST_F(CliRobustness, PatternsWriteLiteralPercentAndHash) {
  addInput("shot.0001.exr");
  addInput("shot.0002.exr");
  expectSuccess(ssao({"render", p("shot.%04d.exr"), "-o", p("ao#%%.%04d.exr"), "--frames", "1-2"}));
  EXPECT_TRUE(fs::exists(path("ao#%.0001.exr")));
  EXPECT_TRUE(fs::exists(path("ao#%.0002.exr")));
  // "%%04d" is the text "%04d", not a placeholder.
  expectError(ssao({"render", p("shot.%04d.exr"), "-o", p("ao.%%04d.exr"), "--frames", "1-2"}), 2,
              "no frame placeholder", {"ao.%0001.exr", "ao.%04d.exr"});
}

// --- options and environment ------------------------------------------------------------------

TEST_F(CliRobustness, AnOptionGivenTwiceIsAUsageError) {
  addInput("shot.0001.exr");
  expectError(ssao({"render", p("shot.####.exr"), "-o", p("ao.####.exr"), "--frames", "1",
                    "--frames", "2"}),
              2, "--frames is given more than once", {"ao.0001.exr", "ao.0002.exr"});
  expectError(ssao({"render", p("shot.0001.exr"), "-o", p("a.exr"), "--output", p("b.exr")}), 2,
              "--output is given more than once", {"a.exr", "b.exr"});
}

TEST_F(CliRobustness, BadLlvmOptionsAreOneLineErrors) {
  addInput("in.exr");
  for (const char* bad :
       {"-help", "--version", "garbage", "--garbage-option", "-slp-threshold=abc",
        "-force-vector-width=-3", "-vectorize-slp=maybe", "-slp-threshold=1 -print-options"}) {
    const RunResult r = ssao({"render", p("in.exr"), "-o", p("out.exr")},
                             {std::string("SSAO_LLVM_OPTIONS=") + bad});
    expectError(r, 1, "SSAO_LLVM_OPTIONS");
    EXPECT_EQ(r.out, "") << bad;
  }
  // The tuned defaults, given by hand, and 'none' still render.
  for (const char* good : {"-slp-threshold=100000 -force-vector-width=16", "none"}) {
    expectSuccess(ssao({"render", p("in.exr"), "-o", p("out.exr")},
                       {std::string("SSAO_LLVM_OPTIONS=") + good}));
    fs::remove(path("out.exr"));
  }
}

TEST_F(CliRobustness, AWorkGroupShapeThatWouldWrapIsRefused) {
  addInput("in.exr");
  for (const char* bad : {"4294967307x5", "64x4294967300", "00064x4", "64x", "x4", "64x4x1"})
    expectError(
        ssao({"render", p("in.exr"), "-o", p("out.exr")}, {std::string("SSAO_LOCAL_SIZE=") + bad}),
        1, "SSAO_LOCAL_SIZE");
}

TEST_F(CliRobustness, LongOrControlCharacterLayersAreRefused) {
  addInput("in.exr");  // a Blender file: its AO channel is ViewLayer.LAYER.Y
  const std::vector<std::string> merge = {"render",     p("in.exr"), "-o",
                                          p("out.exr"), "--merge",   "--layer"};
  std::vector<std::string> args = merge;
  args.push_back(std::string(300, 'L'));
  expectError(ssao(args), 2, "--layer");
  args = merge;
  args.push_back("AO\tbad");
  expectError(ssao(args), 2, "--layer");
  // Within --layer's limit, but not with the view layer's prefix.
  args = merge;
  args.push_back(std::string(250, 'L'));
  expectError(ssao(args), 1, "255");
}

// A failed write to standard output is an error, whatever printed it.
TEST_F(CliRobustness, AFullStandardOutputIsAnError) {
  const std::string scene = (kDataDir / "scenes" / "contact.json").string();
  expectSuccess(
      ssao({"scene", scene, "-o", p("truth.exr"), "--width", "16", "--height", "9", "--spp", "1"}));
  CliStreams full;
  full.stdout_to = "/dev/full";
  const std::vector<std::vector<std::string>> printing = {
      {"compare", p("truth.exr"), p("truth.exr"), "--cand-channel", "AO.Y", "--json"},
      {"compare", p("truth.exr"), p("truth.exr"), "--cand-channel", "AO.Y"},
      {"devices"},
      {"--help"},
      {"render", "--help"},
      {"scene", scene, "-o", p("scene.exr"), "--width", "16", "--height", "9", "--spp", "1"}};
  for (const auto& args : printing) {
    const RunResult r = run(args, full);
    EXPECT_TRUE(r.exited) << args[0] << ": " << r;
    EXPECT_EQ(r.exit_code, 1) << args[0] << ": " << r;
    EXPECT_TRUE(IsOneLine(r.err)) << r;
    EXPECT_TRUE(Contains(r.err, "standard output")) << r;
  }
}

// --- --skip-existing ------------------------------------------------------------------------

TEST_F(CliRobustness, SkipExistingLeavesAWholeSingleOutputAlone) {
  addInput("in.exr");
  const std::vector<std::string> args = {
      "render",           p("in.exr"),      "-o", p("o.exr"), "--png", p("o.png"), "--report",
      p("o.report.json"), "--skip-existing"};
  expectSuccess(ssao(args));
  const ino_t exr = inode("o.exr"), png = inode("o.png"), report = inode("o.report.json");
  const RunResult again = ssao(args);
  expectSuccess(again);
  EXPECT_TRUE(Contains(again.err, "skipped")) << again;
  EXPECT_EQ(inode("o.exr"), exr);
  EXPECT_EQ(inode("o.png"), png);
  EXPECT_EQ(inode("o.report.json"), report);
  // A broken preview: the whole frame is rendered again, and the run says so.
  writeBytes(path("o.png"), readBytes(path("o.png")).substr(0, 100));
  const RunResult redone = ssao(args);
  expectSuccess(redone);
  EXPECT_TRUE(Contains(redone.err, "again")) << redone;
  EXPECT_NE(inode("o.exr"), exr);
  EXPECT_GT(fs::file_size(path("o.png")), 100u);
}

// Outputs that exist but are not whole files of the input's size (empty, cut short, garbage,
// another size; a broken preview or report) are rendered again; whole ones are left.
TEST_F(CliRobustness, SkipExistingRendersBrokenOutputsAgain) {
  for (int f = 1; f <= 7; ++f) addInput("shot.000" + std::to_string(f) + ".exr");
  const std::vector<std::string> args = {"render",
                                         p("shot.####.exr"),
                                         "-o",
                                         p("ao.####.exr"),
                                         "--png",
                                         p("ao.####.png"),
                                         "--report",
                                         p("r.####.json"),
                                         "--frames",
                                         "1-7",
                                         "--skip-existing"};
  expectSuccess(ssao(args));
  const std::string whole = readBytes(path("ao.0001.exr"));
  writeBytes(path("ao.0002.exr"), "");
  writeBytes(path("ao.0003.exr"), whole.substr(0, whole.size() / 2));
  writeBytes(path("ao.0004.exr"), std::string(whole.size(), 'x'));
  writeSingleChannelExr(p("ao.0005.exr"), 16, 9, std::vector<float>(16 * 9, 1.0f));
  writeBytes(path("ao.0006.png"), readBytes(path("ao.0006.png")).substr(0, 200));
  writeBytes(path("r.0007.json"), "{\"width\": 640,");
  const ino_t kept = inode("ao.0001.exr");
  const RunResult r = ssao(args);
  expectSuccess(r);
  EXPECT_TRUE(Contains(r.err, "1 skipped of 7 frames")) << r;
  EXPECT_TRUE(Contains(r.err, "6 rendered again")) << r;
  EXPECT_EQ(inode("ao.0001.exr"), kept);
  for (int f = 2; f <= 7; ++f) {
    const std::string n = "000" + std::to_string(f);
    EXPECT_TRUE(isCompleteExr(p("ao." + n + ".exr"), {kBlenderWidth, kBlenderHeight})) << f;
    EXPECT_GT(fs::file_size(path("ao." + n + ".png")), 200u) << f;
    EXPECT_EQ(readJson(path("r." + n + ".json"))["width"], kBlenderWidth) << f;
  }
}

// --- scenes ---------------------------------------------------------------------------------

TEST_F(CliRobustness, TerrainSizesBeyondTheirLimitsAreRefused) {
  const auto scene = [&](const std::string& terrain) {
    writeBytes(path("s.json"), R"({"camera": {"position": [0, 5, 10], "target": [0, 0, 0],
      "fov_x_deg": 60}, "ao_distance": 1, "primitives": [{"type": "terrain", "origin": [0, 0, 0], "size": [10, 10], )" +
                                   terrain + "}]}");
    return ssao({"scene", p("s.json"), "-o", p("out.exr"), "--width", "8", "--height", "8"});
  };
  expectError(scene(R"("tessellation": 16, "truth_tessellation": 4096)"), 1, "truth_tessellation");
  expectError(scene(R"("tessellation": 4096)"), 1, "tessellation");
  std::string sines;
  for (int i = 0; i < 33; ++i)
    sines += std::string(i ? "," : "") + R"({"amplitude": 0.1, "wavelength": 2})";
  expectError(scene(R"("height": {"sines": [)" + sines + "]}"), 1, "sines");
}

}  // namespace
}  // namespace ssao
