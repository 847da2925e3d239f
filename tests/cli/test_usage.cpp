// End-to-end tests of the `ssao` command line, run as a subprocess in a fresh directory per
// test (CliTest, tests/support/cli_fixture.hpp): usage, --help, `ssao devices`, SSAO_DEVICE
// and running without any OpenCL platform.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "cli_fixture.hpp"

namespace ssao {
namespace {

namespace fs = std::filesystem;
using namespace ssao::testing;

class CliUsage : public CliTest {};

// --- usage --------------------------------------------------------------------------------

TEST_F(CliUsage, DevicesListsReference) {
  const RunResult r = ssao({"devices"});
  expectSuccess(r);
  const std::string out = capturedStdout();
  bool found = false;
  size_t start = 0;
  while (start < out.size()) {
    const size_t end = out.find('\n', start);
    const std::string line = out.substr(start, end == std::string::npos ? end : end - start);
    found = found || Contains(line, "reference");
    if (end == std::string::npos) break;
    start = end + 1;
  }
  EXPECT_TRUE(found) << out;
}

TEST_F(CliUsage, NoArgumentsIsUsageError) {
  const RunResult r = ssao({});
  EXPECT_TRUE(r.exited) << r;
  EXPECT_EQ(r.exit_code, 2) << r;
  // A usage error: the usage goes to stderr, nothing to stdout.
  EXPECT_TRUE(Contains(r.err, "usage")) << r;
  EXPECT_EQ(capturedStdout(), "");
}

// `ssao COMMAND --help` prints that command's usage on stdout and exits 0; that usage, the
// overall `ssao --help` and docs/CLI.md list every option the command takes.
TEST_F(CliUsage, EveryCommandHasHelpListingEveryOption) {
  const std::vector<std::pair<std::string, std::vector<std::string>>> commands = {
      {"render", {"-o",           "--output", "--png",    "--report",        "--camera",
                  "--fov-x",      "--depth",  "--normal", "--terrain-depth", "--normal-space",
                  "--no-normals", "--preset", "--set",    "--device",        "--sky-depth",
                  "--seed",       "--warmup", "--frames", "--keep-going",    "--skip-existing",
                  "--merge",      "--layer",  "--half",   "--compression",   "--depth-encoding"}},
      {"scene",
       {"-o", "--output", "--width", "--height", "--spp", "--seed", "--threads", "--progress"}},
      {"compare",
       {"--cand-channel", "--ref-channel", "--depth-channel", "--sky-depth", "--diff", "--diff-png",
        "--json"}},
      {"devices", {}},
  };
  const RunResult all = ssao({"--help"});
  expectSuccess(all);
  const std::string usage = capturedStdout();
  const std::string manual = readBytes(kDataDir.parent_path() / "docs" / "CLI.md");
  for (const auto& [command, options] : commands) {
    SCOPED_TRACE(command);
    for (const char* help : {"--help", "-h"}) {
      const RunResult r = ssao({command, help});
      expectSuccess(r);
      EXPECT_EQ(r.err, "");
      const std::string text = capturedStdout();
      EXPECT_EQ(text.rfind("usage: ssao " + command, 0), 0u) << text;
      for (const std::string& option : options) {
        EXPECT_TRUE(Contains(text, " " + option + " ") || Contains(text, " " + option + ","))
            << option << " is not in `ssao " << command << " --help`:\n"
            << text;
      }
    }
    EXPECT_TRUE(Contains(usage, "ssao " + command)) << usage;
    for (const std::string& option : options) {
      EXPECT_TRUE(Contains(usage, " " + option + " ") || Contains(usage, " " + option + ","))
          << option << " is not in `ssao --help`";
      EXPECT_TRUE(Contains(manual, option)) << option << " is not in docs/CLI.md";
    }
  }
}

// An empty or blank SSAO_DEVICE is ignored, as if unset; a set one is used.
TEST_F(CliUsage, EmptySsaoDeviceIsIgnored) {
  const auto deviceOf = [&](const std::vector<std::string>& env,
                            const std::vector<std::string>& extra = {}) {
    std::vector<std::string> args = {"render",     kBlenderExr.string(), "-o",
                                     p("out.exr"), "--report",           p("r.json")};
    args.insert(args.end(), extra.begin(), extra.end());
    const RunResult r = ssao(args, env);
    expectSuccess(r);
    return fs::exists(path("r.json")) ? readJson(path("r.json"))["device"].get<std::string>()
                                      : std::string("(no report)");
  };
  // The default choice: SSAO_DEVICE unset, whatever the suite runs with.
  const std::string by_default = deviceOf({"!SSAO_DEVICE"});
  EXPECT_NE(by_default, "(no report)");
  EXPECT_EQ(deviceOf({"SSAO_DEVICE="}), by_default);
  EXPECT_EQ(deviceOf({"SSAO_DEVICE=  "}), by_default);
  EXPECT_EQ(deviceOf({"SSAO_DEVICE="}, {"--device", "reference"}), "reference (scalar C++)");
  EXPECT_EQ(deviceOf({"SSAO_DEVICE=reference"}), "reference (scalar C++)");
  expectError(
      ssao({"render", kBlenderExr.string(), "-o", p("bad.exr")}, {"SSAO_DEVICE=no-such-device"}), 1,
      "no-such-device", {"bad.exr"});
  expectError(ssao({"render", kBlenderExr.string(), "-o", p("bad.exr"), "--device", " "}), 2,
              "--device", {"bad.exr"});
}

TEST_F(CliUsage, RenderWithoutOutputIsUsageError) {
  expectError(ssao({"render", kBlenderExr.string()}), 2, "-o");
}

TEST_F(CliUsage, UnknownOptionIsUsageError) {
  expectError(ssao({"render", kBlenderExr.string(), "-o", p("out.exr"), "--bogus"}), 2, "--bogus");
}

TEST_F(CliUsage, UnknownCommandIsUsageError) {
  expectError(ssao({"paint"}), 2, "paint");
}

// No OpenCL platform at all (the ICD loader pointed at an empty vendor directory, or at one
// that does not exist): `devices` says so, naming the package to install, still lists the
// reference and succeeds; a render on OpenCL fails with that message, the reference path
// still renders.
TEST_F(CliUsage, WithoutOpenCLTheReferencePathStillWorks) {
  fs::create_directories(root_ / "no-vendors");
  const std::vector<std::string> env = {"OCL_ICD_VENDORS=" + (root_ / "no-vendors").string()};
  for (const std::string& vendors :
       {(root_ / "no-vendors").string(), std::string("/nonexistent")}) {
    SCOPED_TRACE(vendors);
    const RunResult r = ssao({"devices"}, {"OCL_ICD_VENDORS=" + vendors});
    expectSuccess(r);
    EXPECT_EQ(r.err, "");
    const std::string out = capturedStdout();
    EXPECT_TRUE(Contains(out, "no OpenCL platform found")) << out;
    EXPECT_TRUE(Contains(out, "pocl-opencl-icd")) << out;
    EXPECT_TRUE(Contains(out, "reference (scalar C++")) << out;
    EXPECT_FALSE(Contains(out, "Portable Computing Language")) << out;
  }
  RunResult r = ssao({"render", kBlenderExr.string(), "-o", p("out.exr")}, env);
  expectError(r, 1, "pocl-opencl-icd");
  r = ssao({"render", kBlenderExr.string(), "-o", p("out.exr"), "--device", "reference"}, env);
  expectSuccess(r);
  EXPECT_TRUE(fs::exists(path("out.exr")));
}

}  // namespace
}  // namespace ssao
