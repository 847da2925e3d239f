// End-to-end tests of the `ssao` command line, run as a subprocess in a fresh directory per
// test (CliTest, tests/support/cli_fixture.hpp): the files `render`, `scene` and `compare`
// write: never over an input, nothing left behind by a failed run, FIFOs and devices written
// through.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "cli_fixture.hpp"

namespace ssao {
namespace {

namespace fs = std::filesystem;
using namespace ssao::testing;

class CliOutput : public CliTest {};

// Reads everything written to a FIFO, on a thread, until the writer closes it.
class FifoReader {
 public:
  explicit FifoReader(const fs::path& path) : path_(path) {
    if (::mkfifo(path.c_str(), 0644) != 0) {
      ADD_FAILURE() << "mkfifo " << path << ": " << std::strerror(errno);
      return;
    }
    hold_ = ::open(path.c_str(), O_RDONLY | O_NONBLOCK);  // keeps the FIFO itself reachable
    thread_ = std::thread([this] { bytes_ = readBytes(path_); });
  }
  // The bytes read. When nothing ever wrote to the FIFO (or it was replaced), a writer opened
  // through the held descriptor unblocks the reader first.
  const std::string& finish() {
    if (thread_.joinable()) {
      const std::string fifo = "/proc/self/fd/" + std::to_string(hold_);
      const int fd = ::open(fifo.c_str(), O_WRONLY | O_NONBLOCK);
      if (fd >= 0) ::close(fd);
      thread_.join();
    }
    if (hold_ >= 0) ::close(hold_);
    hold_ = -1;
    return bytes_;
  }
  ~FifoReader() { finish(); }

 private:
  fs::path path_;
  int hold_ = -1;
  std::string bytes_;
  std::thread thread_;
};

bool isFifo(const fs::path& path) {
  struct stat st;
  return ::lstat(path.c_str(), &st) == 0 && S_ISFIFO(st.st_mode);
}

bool isCharDevice(const fs::path& path) {
  struct stat st;
  return ::lstat(path.c_str(), &st) == 0 && S_ISCHR(st.st_mode);
}

// A private node of /dev/null's device (1, 3), so that a regression harms only the test's own
// directory. False where devices cannot be made (not root).
bool makeNullDevice(const fs::path& path) {
  return ::mknod(path.c_str(), S_IFCHR | 0666, ::makedev(1, 3)) == 0;
}

const std::string kExrMagic = "\x76\x2f\x31\x01";
const std::string kPngMagic = "\x89PNG\r\n\x1a\n";

// --- outputs ------------------------------------------------------------------------------

TEST_F(CliOutput, RefusesToWriteOverInput) {
  const fs::path input = copyIn(kBlenderExr, "in.exr");
  copyIn(kBlenderJson, "in.json");
  const std::string original = readBytes(input);
  const std::vector<std::vector<std::string>> cases = {
      {"-o", p("in.exr")},
      {"-o", (dir() / "." / "in.exr").string()},
      {"-o", p("out.exr"), "--png", p("in.exr")},
      {"-o", p("out.exr"), "--report", p("in.exr")},
  };
  for (const auto& outputs : cases) {
    std::vector<std::string> args = {"render", input.string()};
    args.insert(args.end(), outputs.begin(), outputs.end());
    SCOPED_TRACE(outputs.back());
    expectError(ssao(args), 1, "input");
    EXPECT_EQ(readBytes(input), original) << "the input was modified";
  }
  EXPECT_EQ(listing(), (std::set<std::string>{"in.exr", "in.json"}));
}

// The camera file a render reads is an input too: --camera FILE, IN.json or IN.camera.json.
TEST_F(CliOutput, RefusesToWriteOverTheCameraFile) {
  copyIn(kBlenderExr, "in.exr");
  copyIn(kBlenderExr, "b.exr");
  copyIn(kBlenderJson, "in.json");
  copyIn(kBlenderJson, "b.camera.json");
  copyIn(kBlenderJson, "cam.json");
  const std::string camera = readBytes(kBlenderJson);
  const std::set<std::string> before = listing();
  struct Case {
    std::vector<std::string> args;
    std::string camera_file;
  };
  const std::vector<Case> cases = {
      {{"render", p("in.exr"), "-o", p("in.json")}, "in.json"},
      {{"render", p("in.exr"), "-o", p("out.exr"), "--png", p("in.json")}, "in.json"},
      {{"render", p("in.exr"), "-o", p("out.exr"), "--report", (dir() / "." / "in.json").string()},
       "in.json"},
      {{"render", p("b.exr"), "-o", p("out.exr"), "--report", p("b.camera.json")}, "b.camera.json"},
      {{"render", p("in.exr"), "--camera", p("cam.json"), "-o", p("out.exr"), "--report",
        p("cam.json")},
       "cam.json"},
      {{"compare", p("in.exr"), p("b.exr"), "--cand-channel", "ViewLayer.AO.R", "--diff",
        p("b.exr")},
       "b.exr"},
      {{"compare", p("in.exr"), p("b.exr"), "--cand-channel", "ViewLayer.AO.R", "--diff-png",
        p("in.exr")},
       "in.exr"},
  };
  const std::string exr = readBytes(path("in.exr"));
  for (const Case& c : cases) {
    SCOPED_TRACE(c.args.back());
    expectError(ssao(c.args), 1, c.camera_file);
    EXPECT_EQ(listing(), before);
    for (const char* name : {"in.json", "b.camera.json", "cam.json"})
      EXPECT_EQ(readBytes(path(name)), camera) << name;
    EXPECT_EQ(readBytes(path("in.exr")), exr);
    EXPECT_EQ(readBytes(path("b.exr")), exr);
  }
}

// The report and the preview are written after the AO image: when one of them cannot be
// written the render fails, and the AO image must not stay behind either.
TEST_F(CliOutput, LateWriteFailureLeavesNoOutput) {
  const std::vector<std::vector<std::string>> cases = {
      {"--png", p("missing/out.png")},
      {"--report", p("missing/r.json")},
  };
  for (const auto& extra : cases) {
    std::vector<std::string> args = {"render", kBlenderExr.string(), "-o", p("out.exr")};
    args.insert(args.end(), extra.begin(), extra.end());
    SCOPED_TRACE(extra.front());
    expectError(ssao(args), 1, "missing");
    EXPECT_TRUE(listing().empty());
    std::error_code ignored;
    fs::remove(path("out.exr"), ignored);  // keep the cases independent
  }
}

// Two outputs on one path would overwrite each other; the AO image must not end up replaced
// by the report or the preview.
TEST_F(CliOutput, OutputsOnTheSamePathAreRefused) {
  for (const char* option : {"--png", "--report"}) {
    SCOPED_TRACE(option);
    const RunResult r =
        ssao({"render", kBlenderExr.string(), "-o", p("out.exr"), option, p("out.exr")});
    EXPECT_TRUE(r.exited && r.exit_code != 0) << r;
    EXPECT_TRUE(IsOneLine(r.err));
    EXPECT_FALSE(fs::exists(path("out.exr")));
    std::error_code ignored;
    fs::remove(path("out.exr"), ignored);
  }
}

TEST_F(CliOutput, FailedRendersLeaveNoTemporaryFiles) {
  const fs::path depth_only = copyIn(kDepthOnlyExr, "depth.exr");
  writeBytes(path("x.exr"), std::string(1000, 'x'));
  const std::vector<std::string> outputs = {"-o",         p("out.exr"), "--png",
                                            p("out.png"), "--report",   p("r.json")};
  const std::vector<std::vector<std::string>> cases = {
      {depth_only.string()},                                     // no camera
      {kBlenderExr.string(), "--depth", "NoSuchChannel"},        // missing channel
      {kBlenderExr.string(), "--fov-x", "60"},                   // normals need a rotation
      {p("x.exr"), "--fov-x", "60"},                             // not an EXR
      {kBlenderExr.string(), "--set", "Radius=0"},               // bad setting
      {kBlenderExr.string(), "--set", "r_double_depth_ssao=1"},  // no terrain depth
  };
  for (const auto& input : cases) {
    std::vector<std::string> args = {"render"};
    args.insert(args.end(), input.begin(), input.end());
    args.insert(args.end(), outputs.begin(), outputs.end());
    SCOPED_TRACE(input.back());
    const RunResult r = ssao(args);
    EXPECT_TRUE(r.exited && r.exit_code != 0) << r;
    EXPECT_TRUE(IsOneLine(r.err));
    EXPECT_EQ(listing(), (std::set<std::string>{"depth.exr", "x.exr"}));
  }
}

// A later output that cannot be put in place (a directory, a missing directory) fails the run
// before anything is renamed: no new output appears and no old one is replaced.
TEST_F(CliOutput, UnusableLaterOutputLeavesNothingNewAndNothingReplaced) {
  writeBytes(path("out.exr"), "old output");
  writeBytes(path("d.exr"), "old diff");
  for (const char* name : {"dir.png", "dir.json", "s.json"}) fs::create_directories(path(name));
  const std::set<std::string> before = listing();
  const std::vector<std::vector<std::string>> cases = {
      {"render", kBlenderExr.string(), "-o", p("out.exr"), "--png", p("dir.png")},
      {"render", kBlenderExr.string(), "-o", p("out.exr"), "--report", p("dir.json")},
      {"render", kBlenderExr.string(), "-o", p("out.exr"), "--png", p("new.png"), "--report",
       p("missing/r.json")},
      {"scene", (kDataDir / "scenes" / "contact.json").string(), "-o", p("s.exr"), "--width", "8",
       "--height", "6", "--spp", "1"},
      {"compare", kBlenderExr.string(), kBlenderExr.string(), "--cand-channel", "ViewLayer.AO.R",
       "--diff", p("d.exr"), "--diff-png", p("dir.png")},
  };
  const std::vector<std::string> mentions = {"dir.png", "dir.json", "missing", "s.json", "dir.png"};
  for (size_t i = 0; i < cases.size(); ++i) {
    SCOPED_TRACE(cases[i].front() + " " + mentions[i]);
    expectError(ssao(cases[i]), 1, mentions[i], {"new.png", "s.exr"});
    EXPECT_EQ(listing(), before);
    EXPECT_EQ(readBytes(path("out.exr")), "old output");
    EXPECT_EQ(readBytes(path("d.exr")), "old diff");
  }
}

// An output that exists and is not a regular file (a FIFO, a device) is written through, not
// replaced by a regular file renamed over it.
TEST_F(CliOutput, FifoAndDeviceOutputsAreWrittenThrough) {
  const bool have_null = makeNullDevice(path("null"));
  {
    FifoReader exr(path("ao.fifo")), png(path("png.fifo"));
    const RunResult r = ssao({"render", kBlenderExr.string(), "-o", p("ao.fifo"), "--png",
                              p("png.fifo"), "--report", have_null ? p("null") : p("r.json")});
    expectSuccess(r);
    EXPECT_EQ(exr.finish().substr(0, 4), kExrMagic);
    EXPECT_EQ(png.finish().substr(0, 8), kPngMagic);
    EXPECT_TRUE(isFifo(path("ao.fifo")));
    EXPECT_TRUE(isFifo(path("png.fifo")));
    if (have_null) {
      EXPECT_TRUE(isCharDevice(path("null")));
    }
  }
  if (have_null) {  // two outputs may share a device
    const RunResult r = ssao({"render", kBlenderExr.string(), "-o", p("null"), "--png", p("null"),
                              "--report", p("null"), "--device", "reference"});
    expectSuccess(r);
    EXPECT_TRUE(isCharDevice(path("null")));
  }
  {
    const std::string scene = (kDataDir / "scenes" / "contact.json").string();
    FifoReader exr(path("scene.fifo"));
    const RunResult r = ssao(
        {"scene", scene, "-o", p("scene.fifo"), "--width", "8", "--height", "6", "--spp", "1"});
    expectSuccess(r);
    EXPECT_EQ(exr.finish().substr(0, 4), kExrMagic);
    EXPECT_TRUE(isFifo(path("scene.fifo")));
  }
  expectSuccess(ssao({"render", kBlenderExr.string(), "-o", p("ao.exr")}));
  {
    FifoReader diff(path("diff.fifo")), diff_png(path("diff_png.fifo"));
    const RunResult r =
        ssao({"compare", p("ao.exr"), kBlenderExr.string(), "--ref-channel", "ViewLayer.AO.R",
              "--diff", p("diff.fifo"), "--diff-png", p("diff_png.fifo")});
    expectSuccess(r);
    EXPECT_EQ(diff.finish().substr(0, 4), kExrMagic);
    EXPECT_EQ(diff_png.finish().substr(0, 8), kPngMagic);
    EXPECT_TRUE(isFifo(path("diff.fifo")));
    EXPECT_TRUE(isFifo(path("diff_png.fifo")));
  }
  std::set<std::string> expected = {"ao.fifo", "png.fifo",  "scene.fifo",
                                    "ao.exr",  "diff.fifo", "diff_png.fifo"};
  expected.insert(have_null ? "null" : "r.json");
  EXPECT_EQ(listing(), expected);  // no temporary files, no camera JSON beside the FIFO
  // /dev/null itself, only once the private device survived the same run.
  if (have_null && !HasFailure()) {
    expectSuccess(ssao({"render", kBlenderExr.string(), "-o", "/dev/null", "--report", "/dev/null",
                        "--device", "reference"}));
    EXPECT_TRUE(isCharDevice("/dev/null"));
  }
}

}  // namespace
}  // namespace ssao
