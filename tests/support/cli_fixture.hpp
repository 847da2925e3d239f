#pragma once
// What the end-to-end tests of the `ssao` command line share: the CliTest fixture (a fresh
// directory per test and the runner of the built binary), the bundled inputs, and readers of
// what the CLI writes.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

#include "bytes.hpp"
#include "cli_runner.hpp"
#include "ssao/effect.hpp"
#include "ssao/exr_io.hpp"
#include "temp_dir.hpp"

namespace ssao::testing {

using RunResult = CliRun;

// --- the bundled inputs -------------------------------------------------------------------

inline const std::filesystem::path kDataDir = SSAO_DATA_DIR;
inline const std::filesystem::path kBlenderExr = kDataDir / "blender" / "sphere_on_floor.exr";
inline const std::filesystem::path kBlenderJson = kDataDir / "blender" / "sphere_on_floor.json";
inline const std::filesystem::path kDepthOnlyExr =
    kDataDir / "depth_only" / "sphere_on_floor_depth.exr";
constexpr int kBlenderWidth = 640;
constexpr int kBlenderHeight = 360;
constexpr float kSkyDepth = ssao::kDefaultSkyDepth;  // the CLI's default --sky-depth

// --- checking text ------------------------------------------------------------------------

// Non-empty, ends with its only '\n'.
::testing::AssertionResult IsOneLine(const std::string& text);

bool Contains(const std::string& text, const std::string& part);

// --- reading results ----------------------------------------------------------------------

// The AO image written by `render`: its only channel, "Y", must be FLOAT.
GBuffer readAo(const std::filesystem::path& path);

// The depth `render` reads from an input, its channels detected.
std::vector<float> readInputDepth(const std::filesystem::path& path);

nlohmann::json readJson(const std::filesystem::path& path);

// Checks every value is finite and in [0, 1], and exactly 1 where `is_sky` says so.
template <typename IsSky>
void expectAoValues(const std::vector<float>& ao, IsSky is_sky) {
  int bad_range = 0;
  int bad_sky = 0;
  int sky = 0;
  for (size_t i = 0; i < ao.size(); ++i) {
    if (!(std::isfinite(ao[i]) && ao[i] >= 0.0f && ao[i] <= 1.0f)) {
      if (bad_range++ == 0) ADD_FAILURE() << "AO[" << i << "] = " << ao[i] << " outside [0, 1]";
    }
    if (is_sky(i)) {
      ++sky;
      if (ao[i] != 1.0f && bad_sky++ == 0) ADD_FAILURE() << "sky AO[" << i << "] = " << ao[i];
    }
  }
  EXPECT_EQ(bad_range, 0) << "values outside [0, 1]";
  EXPECT_EQ(bad_sky, 0) << "sky pixels that are not exactly 1, of " << sky;
}

// --- the fixture --------------------------------------------------------------------------

// A fresh directory per test: work/ holds the test's inputs and outputs, the captured stdout
// and stderr live beside it so that listing work/ shows only what the CLI left there. Derive
// a class per test suite from it (class CliThing : public CliTest {};) and use TEST_F.
class CliTest : public ::testing::Test {
 protected:
  void SetUp() override;
  void TearDown() override;

  // The test's work/ directory, a file in it, and that file's path as a string.
  std::filesystem::path dir() const { return root_ / "work"; }
  std::filesystem::path path(const std::string& name) const { return dir() / name; }
  std::string p(const std::string& name) const { return path(name).string(); }

  // Copies `from` into work/ as `name`, over any file there; returns its path.
  std::filesystem::path copyIn(const std::filesystem::path& from, const std::string& name) const;
  // The bundled Blender G-buffer as `name` (e.g. "shot.0001.exr"), with its camera beside it.
  void addInput(const std::string& name) const;

  // Runs `ssao ARGS...` (no shell), stdout and stderr captured; extra_env ("NAME=VALUE")
  // overrides the inherited environment.
  RunResult ssao(const std::vector<std::string>& args,
                 const std::vector<std::string>& extra_env = {}) const;
  // The last run's whole stdout, as written (RunResult::out holds the same).
  std::string capturedStdout() const;

  // The names of the files in work/.
  std::set<std::string> listing() const;

  // A failed run: exit code `code`, one line on stderr containing `mention`, and none of
  // `outputs` (names in work/) created.
  void expectError(const RunResult& r, int code, const std::string& mention,
                   const std::vector<std::string>& outputs = {"out.exr"}) const;
  // A run that exited with 0.
  void expectSuccess(const RunResult& r) const;

  // The test's directory: work/, stdout and stderr. Removed after the test.
  std::filesystem::path root_;

 private:
  std::unique_ptr<TempDir> temp_;
};

}  // namespace ssao::testing
