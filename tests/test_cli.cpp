// End-to-end tests of the `ssao` command line: each test runs the built binary as a subprocess
// (no shell) in a fresh temporary directory and checks its exit code, its stderr and the files
// it writes.
#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfInputFile.h>
#include <OpenEXR/ImfStdIO.h>
#include <OpenEXR/ImfTiledOutputFile.h>
#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <random>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "cli_runner.hpp"
#include "ssao/camera.hpp"
#include "ssao/camera_source.hpp"
#include "ssao/effect.hpp"
#include "ssao/exr_io.hpp"
#include "ssao/method.hpp"
#include "ssao/settings.hpp"

extern char** environ;

namespace ssao {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const fs::path kCli = SSAO_CLI;
const fs::path kDataDir = SSAO_DATA_DIR;
const fs::path kBlenderExr = kDataDir / "blender" / "sphere_on_floor.exr";
const fs::path kBlenderJson = kDataDir / "blender" / "sphere_on_floor.json";
const fs::path kDepthOnlyExr = kDataDir / "depth_only" / "sphere_on_floor_depth.exr";
constexpr int kBlenderWidth = 640;
constexpr int kBlenderHeight = 360;
constexpr float kSkyDepth = ssao::kDefaultSkyDepth;  // the CLI's default --sky-depth

// --- running the CLI ----------------------------------------------------------------------

using RunResult = ssao::testing::CliRun;

std::string readBytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

void writeBytes(const fs::path& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  ASSERT_TRUE(out.good()) << "cannot write " << path;
}

// Non-empty, ends with its only '\n'.
::testing::AssertionResult IsOneLine(const std::string& text) {
  if (!text.empty() && text.find('\n') == text.size() - 1) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "expected exactly one line, got \"" << text << "\"";
}

bool Contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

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

// --- reading results ----------------------------------------------------------------------

// The AO image written by `render`: its only channel, "Y", must be FLOAT.
GBuffer readAo(const fs::path& path) {
  Imf::InputFile file(path.c_str());
  const Imf::ChannelList& channels = file.header().channels();
  const Imf::Channel* y = channels.findChannel("Y");
  EXPECT_NE(y, nullptr) << path << " has no channel Y";
  if (y != nullptr) {
    EXPECT_EQ(y->type, Imf::FLOAT) << path << ": channel Y is not FLOAT";
  }
  int count = 0;
  for (auto it = channels.begin(); it != channels.end(); ++it) ++count;
  EXPECT_EQ(count, 1) << path << " has other channels than Y";
  ChannelRequest request;
  request.depth = "Y";
  return readGBuffer(path.string(), request);
}

std::vector<float> readInputDepth(const fs::path& path) {
  return readGBuffer(path.string(), ChannelRequest{}).depth;
}

json readJson(const fs::path& path) {
  return json::parse(readBytes(path));
}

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

// --- fixture ------------------------------------------------------------------------------

// A fresh directory per test: work/ holds the test's inputs and outputs, the captured stdout
// and stderr live beside it so that listing work/ shows only what the CLI left there.
class CliTest : public ::testing::Test {
 protected:
  void SetUp() override {
    static std::atomic<unsigned> counter{0};
    const ::testing::TestInfo* info = ::testing::UnitTest::GetInstance()->current_test_info();
    root_ = fs::temp_directory_path() /
            ("ssao-cli-" + std::string(info->test_suite_name()) + "-" + info->name() + "-" +
             std::to_string(::getpid()) + "-" + std::to_string(counter++));
    fs::remove_all(root_);
    fs::create_directories(root_ / "work");
  }

  void TearDown() override {
    std::error_code ignored;
    fs::remove_all(root_, ignored);
  }

  fs::path dir() const { return root_ / "work"; }
  fs::path path(const std::string& name) const { return dir() / name; }
  std::string p(const std::string& name) const { return path(name).string(); }

  fs::path copyIn(const fs::path& from, const std::string& name) const {
    fs::copy_file(from, path(name), fs::copy_options::overwrite_existing);
    return path(name);
  }

  RunResult ssao(const std::vector<std::string>& args,
                 const std::vector<std::string>& extra_env = {}) const {
    return ssao::testing::runSsao(args, root_, extra_env);
  }
  std::string capturedStdout() const { return readBytes(root_ / "stdout"); }

  std::set<std::string> listing() const {
    std::set<std::string> names;
    for (const auto& entry : fs::directory_iterator(dir())) {
      names.insert(entry.path().filename().string());
    }
    return names;
  }

  // A failed run: exit code `code`, one line on stderr containing `mention`, and none of
  // `outputs` created.
  void expectError(const RunResult& r, int code, const std::string& mention,
                   const std::vector<std::string>& outputs = {"out.exr"}) const {
    EXPECT_TRUE(r.exited) << r;
    EXPECT_EQ(r.exit_code, code) << r;
    EXPECT_TRUE(IsOneLine(r.err));
    EXPECT_TRUE(Contains(r.err, mention)) << "stderr does not mention '" << mention << "': " << r;
    for (const std::string& name : outputs) EXPECT_FALSE(fs::exists(path(name))) << name;
  }

  void expectSuccess(const RunResult& r) const {
    EXPECT_TRUE(r.exited) << r;
    EXPECT_EQ(r.exit_code, 0) << r;
  }

  fs::path root_;
};

class CliRender : public CliTest {};
class CliCamera : public CliTest {};
class CliChannels : public CliTest {};
class CliSettings : public CliTest {};
class CliOutput : public CliTest {};
class CliInput : public CliTest {};
class CliUsage : public CliTest {};

// --- rendering the bundled inputs -----------------------------------------------------------

TEST_F(CliRender, BlenderExrGivesUnitRangeAoWithOpenSky) {
  const RunResult r = ssao({"render", kBlenderExr.string(), "-o", p("out.exr")});
  expectSuccess(r);
  EXPECT_EQ(r.err, "");
  ASSERT_TRUE(fs::exists(path("out.exr")));

  const GBuffer ao = readAo(path("out.exr"));
  EXPECT_EQ(ao.width, kBlenderWidth);
  EXPECT_EQ(ao.height, kBlenderHeight);
  const std::vector<float> depth = readInputDepth(kBlenderExr);
  ASSERT_EQ(ao.depth.size(), depth.size());
  size_t sky = 0;
  for (float d : depth) sky += d >= kSkyDepth;
  ASSERT_GT(sky, 0u) << "the fixture has sky in its top rows";
  expectAoValues(ao.depth, [&](size_t i) { return depth[i] >= kSkyDepth; });
}

TEST_F(CliRender, PngPreviewHasPngSignature) {
  const RunResult r =
      ssao({"render", kBlenderExr.string(), "-o", p("out.exr"), "--png", p("out.png")});
  expectSuccess(r);
  EXPECT_TRUE(fs::exists(path("out.exr")));
  const std::string png = readBytes(path("out.png"));
  const std::string signature = "\x89PNG\r\n\x1a\n";
  ASSERT_GE(png.size(), signature.size());
  EXPECT_EQ(png.substr(0, signature.size()), signature);
}

TEST_F(CliRender, ReportDescribesTheRender) {
  const RunResult r =
      ssao({"render", kBlenderExr.string(), "-o", p("out.exr"), "--report", p("r.json")});
  expectSuccess(r);
  ASSERT_TRUE(fs::exists(path("r.json")));
  const json report = readJson(path("r.json"));

  ASSERT_TRUE(report.contains("kernels"));
  ASSERT_TRUE(report["kernels"].is_array());
  ASSERT_FALSE(report["kernels"].empty());
  double sum = 0.0;
  for (const json& kernel : report["kernels"]) {
    ASSERT_TRUE(kernel.contains("name") && kernel["name"].is_string()) << kernel;
    ASSERT_TRUE(kernel.contains("device_ms") && kernel["device_ms"].is_number()) << kernel;
    EXPECT_GE(kernel["device_ms"].get<double>(), 0.0) << kernel;
    sum += kernel["device_ms"].get<double>();
  }
  ASSERT_TRUE(report.contains("total_device_ms"));
  ASSERT_TRUE(report["total_device_ms"].is_number());
  const double total = report["total_device_ms"].get<double>();
  EXPECT_GT(total, 0.0);
  EXPECT_NEAR(total, sum, 1e-6 * total);

  ASSERT_TRUE(report.contains("settings") && report["settings"].is_object());
  EXPECT_EQ(report["settings"].size(), 17u);
  EXPECT_TRUE(report["settings"].contains("Radius"));

  ASSERT_TRUE(report.contains("config_vars") && report["config_vars"].is_object());
  ASSERT_TRUE(report["config_vars"].contains("r_ssao_method"));
  EXPECT_EQ(report["config_vars"]["r_ssao_method"], 1);

  ASSERT_TRUE(report.contains("camera_source") && report["camera_source"].is_string());
  EXPECT_TRUE(Contains(report["camera_source"].get<std::string>(), "sphere_on_floor.json"))
      << report["camera_source"];

  ASSERT_TRUE(report.contains("device") && report["device"].is_string());
  EXPECT_FALSE(report["device"].get<std::string>().empty());
}

TEST_F(CliRender, ReferenceDeviceAgreesWithOpenCL) {
  expectSuccess(ssao({"render", kBlenderExr.string(), "-o", p("cl.exr")}));
  expectSuccess(
      ssao({"render", kBlenderExr.string(), "-o", p("ref.exr"), "--device", "reference"}));
  const GBuffer cl = readAo(path("cl.exr"));
  const GBuffer ref = readAo(path("ref.exr"));
  ASSERT_EQ(ref.width, cl.width);
  ASSERT_EQ(ref.height, cl.height);
  ASSERT_EQ(ref.depth.size(), cl.depth.size());
  ASSERT_FALSE(cl.depth.empty());
  double total = 0.0;
  for (size_t i = 0; i < cl.depth.size(); ++i) total += std::fabs(cl.depth[i] - ref.depth[i]);
  EXPECT_LT(total / double(cl.depth.size()), 0.01);
}

// The work-group shape changes how the work is cut, never a pixel: a shape that is not a
// multiple of the vector width or of the image's width (16x1 on 60-wide rows...) included.
TEST_F(CliRender, AnyWorkGroupShapeGivesTheSameOutput) {
  expectSuccess(ssao(
      {"render", kBlenderExr.string(), "-o", p("default.exr"), "--set", "r_half_scale_ssao=1"}));
  const std::string want = readBytes(path("default.exr"));
  ASSERT_FALSE(want.empty());
  for (const std::string shape : {"32x8", "16x1", "128x2"}) {
    const std::string out = "shape_" + shape + ".exr";
    expectSuccess(
        ssao({"render", kBlenderExr.string(), "-o", p(out), "--set", "r_half_scale_ssao=1"},
             {"SSAO_LOCAL_SIZE=" + shape}));
    EXPECT_TRUE(readBytes(path(out)) == want) << shape;
  }
}

TEST_F(CliRender, AMalformedWorkGroupShapeIsNamed) {
  expectError(ssao({"render", kBlenderExr.string(), "-o", p("out.exr")}, {"SSAO_LOCAL_SIZE=64"}), 1,
              "SSAO_LOCAL_SIZE");
  expectError(
      ssao({"render", kBlenderExr.string(), "-o", p("out.exr")}, {"SSAO_LOCAL_SIZE=1024x1024"}), 1,
      "SSAO_LOCAL_SIZE");
}

// --- camera -------------------------------------------------------------------------------

TEST_F(CliCamera, DepthOnlyWithFovRenders) {
  const RunResult r = ssao({"render", kDepthOnlyExr.string(), "-o", p("out.exr"), "--fov-x", "60"});
  expectSuccess(r);
  ASSERT_TRUE(fs::exists(path("out.exr")));
  const GBuffer ao = readAo(path("out.exr"));
  const std::vector<float> depth = readInputDepth(kDepthOnlyExr);
  ASSERT_EQ(ao.depth.size(), depth.size());
  expectAoValues(ao.depth, [&](size_t i) { return depth[i] >= kSkyDepth; });
}

TEST_F(CliCamera, DepthOnlyWithoutCameraFails) {
  copyIn(kDepthOnlyExr, "depth.exr");
  const RunResult r = ssao({"render", p("depth.exr"), "-o", p("out.exr")});
  expectError(r, 1, "camera");
}

TEST_F(CliCamera, WorldNormalsWithoutCameraRotationFail) {
  const RunResult r = ssao({"render", kBlenderExr.string(), "-o", p("out.exr"), "--fov-x", "60"});
  expectError(r, 1, "normals");
}

TEST_F(CliCamera, FovWithNoNormalsRenders) {
  const RunResult r =
      ssao({"render", kBlenderExr.string(), "-o", p("out.exr"), "--fov-x", "60", "--no-normals"});
  expectSuccess(r);
  EXPECT_TRUE(fs::exists(path("out.exr")));
}

// A number out of range in the camera JSON beside the input, given with --camera, or in the
// EXR's Note, or in a scene: one line naming the file and the key, not the parser's own text.
TEST_F(CliCamera, OutOfRangeNumbersNameTheFileAndTheKey) {
  copyIn(kBlenderExr, "in.exr");
  std::string camera = readBytes(kBlenderJson);
  const size_t far = camera.find("\"far\": ");
  ASSERT_NE(far, std::string::npos);
  camera.replace(far, camera.find_first_of(",}", far) - far, "\"far\": 1e999");
  writeBytes(path("in.json"), camera);
  RunResult r = ssao({"render", p("in.exr"), "-o", p("out.exr")});
  expectError(r, 1, "camera file '" + p("in.json") + "': \"far\" is out of range (1e999");
  r = ssao({"render", kBlenderExr.string(), "--camera", p("in.json"), "-o", p("out.exr")});
  expectError(r, 1, "camera file '" + p("in.json") + "': \"far\" is out of range (1e999");

  writeSingleChannelExr(p("note.exr"), 4, 4, std::vector<float>(16, 2.0f), "Z", camera);
  r = ssao({"render", p("note.exr"), "-o", p("out.exr")});
  expectError(r, 1, "EXR Note attribute of '" + p("note.exr") + "': \"far\" is out of range");

  writeBytes(path("scene.json"), R"({"camera": {"position": [0, 1, 5], "target": [0, 0, 0],
      "fov_x_deg": 50}, "ao_distance": 1, "primitives": [{"type": "sphere", "center": [0, 0, 0],
      "radius": 1e999}]})");
  r = ssao({"scene", p("scene.json"), "-o", p("out.exr")});
  expectError(r, 1, "scene '" + p("scene.json") + "': \"primitives[0].radius\" is out of range");
}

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

// --- settings -----------------------------------------------------------------------------

TEST_F(CliSettings, BadSetOrPresetIsUsageError) {
  struct Case {
    std::vector<std::string> args;
    std::string mention;
  };
  const std::vector<Case> cases = {
      {{"--set", "Radius=-1"}, "Radius"},
      {{"--set", "NoSuchField=1"}, "NoSuchField"},
      {{"--set", "Radius"}, "Radius"},
      {{"--set", "r_ssao_quality=9"}, "r_ssao_quality"},
      {{"--set", "BlurTapCount=0"}, "BlurTapCount"},
      {{"--preset", "ultra"}, "ultra"},
  };
  for (const Case& c : cases) {
    std::vector<std::string> args = {"render",     kBlenderExr.string(), "-o",
                                     p("out.exr"), "--report",           p("r.json")};
    args.insert(args.end(), c.args.begin(), c.args.end());
    SCOPED_TRACE(c.args.front() + " " + c.args.back());
    expectError(ssao(args), 2, c.mention, {"out.exr", "r.json"});
  }
  EXPECT_TRUE(listing().empty());
}

// The method picks its settings instance and its sampling, as in the library and the bench:
// every row of the method table through the CLI, and its report.
TEST_F(CliSettings, EveryMethodRendersWithItsInstanceAndSampling) {
  for (const Method& m : methods()) {
    const std::string report_path = p(std::string("r_") + m.name + ".json");
    const RunResult r = ssao({"render", kBlenderExr.string(), "-o", p("out.exr"), "--set",
                              "r_ssao_method=" + std::to_string(m.id), "--report", report_path});
    expectSuccess(r);
    const json report = readJson(report_path);
    EXPECT_EQ(report["preset"], m.name);
    EXPECT_EQ(report["method"]["name"], m.spec_name);
    EXPECT_EQ(report["settings"]["BlurTapCount"].get<double>(), m.settings->BlurTapCount);
    std::vector<std::string> passes;
    for (const auto& k : report["kernels"]) passes.push_back(k["name"]);
    const bool horizon = m.algorithm == Algorithm::Horizon;
    EXPECT_EQ(std::count(passes.begin(), passes.end(), horizon ? "gtao" : "raycast"), 1) << m.name;
    if (horizon) {
      EXPECT_EQ(report["horizon_search"]["slice_count"], kGtaoQualities[1].slice_count);
      EXPECT_FALSE(report.contains("ray_march"));
    } else {
      EXPECT_EQ(report["ray_march"]["ray_count"], m.rays.ray_count);
      EXPECT_EQ(report.contains("detail_ray_march"), m.detail.ray_count > 0) << m.name;
    }
  }
}

// r_ssao_ray_count / r_ssao_step_count (beyond the specification) override the method's
// counts in the report's ray_march; 0 keeps them.
TEST_F(CliSettings, RayAndStepCountOverridesShowInTheReport) {
  auto rayMarch = [&](const std::vector<std::string>& sets) {
    std::vector<std::string> args = {"render",     kBlenderExr.string(), "-o",
                                     p("out.exr"), "--report",           p("r.json")};
    args.insert(args.end(), sets.begin(), sets.end());
    expectSuccess(ssao(args));
    return readJson(path("r.json"));
  };
  const RayMarch& method = methodFor(ConfigVars{}.r_ssao_method).rays;
  const json own = rayMarch({});
  EXPECT_EQ(own["ray_march"]["ray_count"], method.ray_count);
  EXPECT_EQ(own["config_vars"]["r_ssao_ray_count"], 0);
  const json four = rayMarch({"--set", "r_ssao_ray_count=4"});
  EXPECT_EQ(four["ray_march"]["ray_count"], 4);
  EXPECT_EQ(four["ray_march"]["step_count"], own["ray_march"]["step_count"]);
  EXPECT_EQ(four["config_vars"]["r_ssao_ray_count"], 4);
  const json steps = rayMarch({"--set", "r_ssao_step_count=12", "--set", "r_ssao_ray_count=0"});
  EXPECT_EQ(steps["ray_march"]["ray_count"], method.ray_count);
  EXPECT_EQ(steps["ray_march"]["step_count"], 12);
  expectError(ssao({"render", kBlenderExr.string(), "-o", p("bad.exr"), "--set",
                    "r_ssao_ray_count=" + std::to_string(kMaxRayCount + 1)}),
              2, "r_ssao_ray_count", {"bad.exr"});
}

TEST_F(CliSettings, SetsApplyOnTopOfPreset) {
  const RunResult r = ssao({"render", kBlenderExr.string(), "-o", p("out.exr"), "--set", "Radius=2",
                            "--set", "BlurPassCount=0", "--preset", "hq", "--report", p("r.json")});
  expectSuccess(r);
  ASSERT_TRUE(fs::exists(path("r.json")));
  const json report = readJson(path("r.json"));
  EXPECT_EQ(report["preset"], "hq");
  const json& settings = report["settings"];
  ASSERT_TRUE(settings.is_object());
  EXPECT_EQ(settings["Radius"], 2.0);
  EXPECT_EQ(settings["BlurPassCount"], 0.0);
  EXPECT_EQ(settings["DetailPathEnable"], 1.0);
  for (const SettingsFieldValue& field : settingsFields(kHQSSAOSettings)) {
    if (field.name == "Radius" || field.name == "BlurPassCount") continue;
    ASSERT_TRUE(settings.contains(field.name)) << field.name;
    EXPECT_EQ(settings[field.name].get<double>(), field.value) << field.name;
  }
}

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
  EXPECT_TRUE(Contains(capturedStdout(), "usage"));
}

// `ssao COMMAND --help` prints that command's usage on stdout and exits 0; that usage, the
// overall `ssao --help` and the README list every option the command takes.
TEST_F(CliUsage, EveryCommandHasHelpListingEveryOption) {
  const std::vector<std::pair<std::string, std::vector<std::string>>> commands = {
      {"render", {"-o",           "--output", "--png",    "--report",        "--camera",
                  "--fov-x",      "--depth",  "--normal", "--terrain-depth", "--normal-space",
                  "--no-normals", "--preset", "--set",    "--device",        "--sky-depth",
                  "--seed",       "--warmup", "--frames", "--keep-going",    "--skip-existing",
                  "--merge",      "--layer",  "--half",   "--compression"}},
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
  const std::string readme = readBytes(kDataDir.parent_path() / "README.md");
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
      EXPECT_TRUE(Contains(readme, option)) << option << " is not in README.md";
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
  const std::string by_default = deviceOf({});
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

// Camera-space normals: the frame's normals rotated into camera space by hand give the same AO
// as the world-space ones.
TEST_F(CliRender, CameraSpaceNormalsMatchWorldSpaceOnes) {
  const GBuffer g = readGBuffer(kBlenderExr.string(), {});
  const ResolvedCamera cam = resolveCamera({}, kBlenderExr.string(), g);
  const glm::mat3 to_camera = worldToCameraRotation(cam.camera);
  ExrChannels image;
  image.width = g.width;
  image.height = g.height;
  image.names = {"Z", "N.X", "N.Y", "N.Z"};
  image.values.assign(4, std::vector<float>(g.depth.size()));
  for (size_t i = 0; i < g.depth.size(); ++i) {
    const glm::vec3 n = to_camera * g.normals[i];
    image.values[0][i] = g.depth[i];
    for (int c = 0; c < 3; ++c) image.values[1 + c][i] = n[c];
  }
  writeExr(p("camera_space.exr"), image);
  const std::string camera_json = (kBlenderExr.parent_path() / "sphere_on_floor.json").string();
  expectSuccess(ssao({"render", kBlenderExr.string(), "-o", p("world.exr")}));
  expectSuccess(ssao({"render", p("camera_space.exr"), "-o", p("camera.exr"), "--camera",
                      camera_json, "--normal-space", "camera"}));
  const GBuffer world = readAo(path("world.exr")), camera = readAo(path("camera.exr"));
  double mean_abs = 0;
  for (size_t i = 0; i < world.depth.size(); ++i)
    mean_abs += std::fabs(world.depth[i] - camera.depth[i]) / world.depth.size();
  EXPECT_LT(mean_abs, 0.002);  // identical up to the rounding of the rotated normals
}

// The ground-truth pipeline of the README: scene -> render -> compare, and every combination of
// method, half scale, optimized randomization and double depth through `ssao render`.
TEST_F(CliRender, ScenePipelineInEveryMode) {
  const std::string scene = (fs::path(SSAO_DATA_DIR) / "scenes" / "terrain_rocks.json").string();
  expectSuccess(
      ssao({"scene", scene, "-o", p("s.exr"), "--width", "97", "--height", "55", "--spp", "16"}));
  ASSERT_TRUE(fs::exists(path("s.json")));
  for (int method : {1, 2})
    for (int half : {0, 1})
      for (int optimized : {0, 1})
        for (int dd : {0, 1}) {
          const std::string tag = std::to_string(method) + std::to_string(half) +
                                  std::to_string(optimized) + std::to_string(dd);
          SCOPED_TRACE(tag);
          const std::string out = p("ao" + tag + ".exr");
          expectSuccess(ssao({"render", p("s.exr"), "-o", out, "--terrain-depth", "terrain.Z",
                              "--set", "r_ssao_method=" + std::to_string(method), "--set",
                              "r_half_scale_ssao=" + std::to_string(half), "--set",
                              "r_optimized_ssao=" + std::to_string(optimized), "--set",
                              "r_double_depth_ssao=" + std::to_string(dd)}));
          const GBuffer ao = readAo(out);
          for (float v : ao.depth) ASSERT_TRUE(v >= 0.0f && v <= 1.0f);
        }
  const RunResult r = ssao({"compare", p("ao1000.exr"), p("s.exr"), "--json"});
  expectSuccess(r);
  const auto report = nlohmann::json::parse(capturedStdout());
  EXPECT_GT(report["interior"]["pixels"].get<double>(), 1000);
  EXPECT_LT(report["interior"]["rmse"].get<double>(), 0.2);
}

// --- sequences ----------------------------------------------------------------------------

class CliSequence : public CliTest {
 protected:
  // The Blender fixture as frame `name` (e.g. "shot.0001.exr"), with its camera beside it.
  void addFrame(const std::string& name) const {
    copyIn(kBlenderExr, name);
    const std::string stem = name.substr(0, name.size() - 4);
    copyIn(kBlenderJson, stem + ".json");
  }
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
  for (const char* f : {"shot.0001.exr", "shot.0002.exr", "shot.0003.exr"}) addFrame(f);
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
  for (const char* f : {"shot.0001.exr", "shot.0002.exr", "shot.0003.exr"}) addFrame(f);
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
  for (const char* f : {"s.0007.exr", "s.0009.exr", "s.0010.exr", "s.0011.exr"}) addFrame(f);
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
  addFrame("a_1001.exr");
  addFrame("a_1002.exr");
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
  addFrame("c.0001.exr");
  addFrame("c.0002.exr");
  writeBytes(path("c.0002.json"), "{\"fov_x_deg\": 500}");  // frame 2's camera is broken
  const RunResult r =
      ssao({"render", p("c.####.exr"), "-o", p("o.####.exr"), "--frames", "1-2", "--keep-going"});
  EXPECT_EQ(r.exit_code, 1) << r;
  EXPECT_TRUE(fs::exists(path("o.0001.exr")));
  EXPECT_FALSE(fs::exists(path("o.0002.exr")));
  EXPECT_EQ(linesWith(r.err, "frame 2: camera file '" + p("c.0002.json") + "'"), 1) << r;
}

TEST_F(CliSequence, MissingFrameStopsTheRunUnlessKeepGoing) {
  addFrame("shot.0001.exr");
  addFrame("shot.0003.exr");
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
  addFrame("shot.0001.exr");
  addFrame("shot.0002.exr");
  writeBytes(path("shot.0002.exr"), readBytes(kBlenderExr).substr(0, 5000));  // truncated
  const RunResult r = ssao(
      {"render", p("shot.####.exr"), "-o", p("ao.####.exr"), "--frames", "2,1", "--keep-going"});
  EXPECT_EQ(r.exit_code, 1) << r;
  EXPECT_EQ(linesWith(r.err, "shot.0002.exr"), 1) << r;
  EXPECT_FALSE(fs::exists(path("ao.0002.exr")));
  expectAo("ao.0001.exr");
}

TEST_F(CliSequence, SkipExistingLeavesRenderedFramesAndRendersTheRest) {
  for (const char* f : {"shot.0001.exr", "shot.0002.exr", "shot.0003.exr"}) addFrame(f);
  expectSuccess(ssao({"render", p("shot.####.exr"), "-o", p("ao.####.exr"), "--frames", "1-2"}));
  // A frame the first chunk wrote is not touched again: mark it to tell.
  writeBytes(path("ao.0002.exr"), "rendered earlier");
  const std::vector<std::string> args = {
      "render", p("shot.####.exr"), "-o", p("ao.####.exr"), "--frames", "1-3", "--skip-existing"};
  const RunResult r = ssao(args);
  expectSuccess(r);
  EXPECT_TRUE(Contains(r.err, "1 done, 0 failed, 2 skipped of 3 frames")) << r;
  EXPECT_EQ(readBytes(path("ao.0002.exr")), "rendered earlier");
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
  addFrame("shot.0001.exr");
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
  addFrame("shot.0001.exr");
  addFrame("shot.0002.exr");
  const std::string before = readBytes(path("shot.0001.exr"));
  // The output pattern names the inputs themselves, or another frame's camera file.
  expectError(ssao({"render", p("shot.####.exr"), "-o", p("shot.####.exr"), "--frames", "1-2"}), 1,
              "shot.0001.exr", {});
  expectError(ssao({"render", p("shot.####.exr"), "-o", p("out.####.exr"), "--report",
                    p("shot.####.json"), "--frames", "1-2"}),
              1, "shot.0001.json", {"out.0001.exr"});
  EXPECT_EQ(readBytes(path("shot.0001.exr")), before);
}

// --- merging into the input -----------------------------------------------------------------

// Every channel of an EXR as its stored bytes, read at its own pixel type.
std::map<std::string, std::pair<Imf::PixelType, std::string>> rawChannels(const fs::path& file) {
  Imf::InputFile in(file.c_str());
  const Imath::Box2i window = in.header().dataWindow();
  const size_t pixels = size_t(window.max.x - window.min.x + 1) * (window.max.y - window.min.y + 1);
  std::map<std::string, std::pair<Imf::PixelType, std::string>> channels;
  Imf::FrameBuffer frame;
  for (auto it = in.header().channels().begin(); it != in.header().channels().end(); ++it) {
    const size_t size = it.channel().type == Imf::HALF ? 2 : 4;
    auto& [type, bytes] = channels[it.name()];
    type = it.channel().type;
    bytes.assign(pixels * size, '\0');
    frame.insert(it.name(), Imf::Slice::Make(type, bytes.data(), window, size));
  }
  in.setFrameBuffer(frame);
  in.readPixels(window.min.y, window.max.y);
  return channels;
}

// Every header attribute as its type and its value as stored.
std::map<std::string, std::string> attributes(const fs::path& file) {
  Imf::InputFile in(file.c_str());
  std::map<std::string, std::string> out;
  for (auto it = in.header().begin(); it != in.header().end(); ++it) {
    Imf::StdOSStream value;
    it.attribute().writeValueTo(value, 2);
    out[it.name()] = std::string(it.attribute().typeName()) + ":" + value.str();
  }
  return out;
}

class CliMerge : public CliTest {
 protected:
  // Renders `fixture` with --merge plus `extra`, checks every input channel and attribute came
  // through unchanged, and returns the merged file's channels.
  std::map<std::string, std::pair<Imf::PixelType, std::string>> mergeAndCompare(
      const fs::path& fixture, const std::vector<std::string>& extra,
      const std::set<std::string>& changed_attributes = {}) {
    const fs::path in = copyIn(fixture, fixture.filename().string());
    fs::copy_file(fs::path(fixture).replace_extension(".json"),
                  fs::path(in).replace_extension(".json"), fs::copy_options::overwrite_existing);
    std::vector<std::string> args = {"render", in.string(), "-o", p("merged.exr"), "--merge"};
    args.insert(args.end(), extra.begin(), extra.end());
    const RunResult r = ssao(args);
    expectSuccess(r);
    EXPECT_EQ(readBytes(in), readBytes(fixture)) << "the input was modified";
    const auto before = rawChannels(in), after = rawChannels(path("merged.exr"));
    EXPECT_EQ(after.size(), before.size() + 1);
    for (const auto& [name, channel] : before) {
      if (!after.count(name)) {
        ADD_FAILURE() << name << " is missing from the merged file";
        continue;
      }
      EXPECT_EQ(after.at(name).first, channel.first) << name << "'s pixel type changed";
      EXPECT_TRUE(after.at(name).second == channel.second) << name << "'s bytes changed";
    }
    const auto attributes_before = attributes(in),
               attributes_after = attributes(path("merged.exr"));
    for (const auto& [name, value] : attributes_before) {
      if (name == "channels" || changed_attributes.count(name)) continue;
      if (!attributes_after.count(name)) {
        ADD_FAILURE() << "attribute " << name << " is missing";
        continue;
      }
      EXPECT_EQ(attributes_after.at(name), value) << "attribute " << name << " changed";
    }
    return after;
  }
};

TEST_F(CliMerge, BlenderFixturesRoundTripWithTheAoAsAViewLayerPass) {
  for (const char* name : {"sphere_on_floor", "crease_box", "pillars_wall"}) {
    SCOPED_TRACE(name);
    const fs::path fixture = kDataDir / "blender" / (std::string(name) + ".exr");
    const auto merged = mergeAndCompare(fixture, {});
    ASSERT_TRUE(merged.count("ViewLayer.SSAO.Y")) << "no ViewLayer.SSAO.Y";
    EXPECT_EQ(merged.at("ViewLayer.SSAO.Y").first, Imf::FLOAT);
    // The AO is the one a plain render writes, to the bit.
    expectSuccess(ssao({"render", p(std::string(name) + ".exr"), "-o", p("plain.exr")}));
    const std::vector<float> plain = readAo(path("plain.exr")).depth;
    ASSERT_EQ(merged.at("ViewLayer.SSAO.Y").second.size(), plain.size() * sizeof(float));
    EXPECT_EQ(std::memcmp(merged.at("ViewLayer.SSAO.Y").second.data(), plain.data(),
                          plain.size() * sizeof(float)),
              0);
  }
}

TEST_F(CliMerge, LayerNameHalfAndCompression) {
  const auto merged = mergeAndCompare(
      kBlenderExr, {"--layer", "Occlusion", "--half", "--compression", "piz"}, {"compression"});
  ASSERT_TRUE(merged.count("ViewLayer.Occlusion.Y"));
  EXPECT_EQ(merged.at("ViewLayer.Occlusion.Y").first, Imf::HALF);
  Imf::InputFile out(path("merged.exr").c_str());
  EXPECT_EQ(out.header().compression(), Imf::PIZ_COMPRESSION);
  // HALF holds the FLOAT render's AO to within half's precision.
  expectSuccess(ssao({"render", p("sphere_on_floor.exr"), "-o", p("plain.exr")}));
  const std::vector<float> plain = readAo(path("plain.exr")).depth;
  ChannelRequest request;
  request.depth = "ViewLayer.Occlusion.Y";
  const std::vector<float> half = readGBuffer(p("merged.exr"), request).depth;
  ASSERT_EQ(half.size(), plain.size());
  for (size_t i = 0; i < half.size(); ++i) ASSERT_NEAR(half[i], plain[i], 1e-3f) << i;
}

TEST_F(CliMerge, ExistingLayerIsAnErrorNotReplaced) {
  copyIn(kBlenderExr, "in.exr");
  copyIn(kBlenderJson, "in.json");
  // Cycles' own AO pass is ViewLayer.AO.R/G/B.
  const RunResult r = ssao({"render", p("in.exr"), "-o", p("out.exr"), "--merge", "--layer", "AO"});
  expectError(r, 1, "'ViewLayer.AO'");
  EXPECT_TRUE(Contains(r.err, "--layer")) << r;
  // A second merge into a merged file collides with the first one's layer.
  expectSuccess(ssao({"render", p("in.exr"), "-o", p("once.exr"), "--merge"}));
  copyIn(kBlenderJson, "once.json");
  expectError(ssao({"render", p("once.exr"), "-o", p("out.exr"), "--merge"}), 1,
              "'ViewLayer.SSAO'");
}

TEST_F(CliMerge, SingleLayerFilesGetAnSsaoLayer) {
  copyIn(kDepthOnlyExr, "d.exr");
  expectSuccess(ssao({"render", p("d.exr"), "-o", p("out.exr"), "--merge", "--fov-x", "60"}));
  const auto merged = rawChannels(path("out.exr"));
  EXPECT_TRUE(merged.count("SSAO.Y"));
  EXPECT_EQ(merged.size(), rawChannels(kDepthOnlyExr).size() + 1);
}

// A tiled file whose data window does not start at 0, with HALF, FLOAT and UINT channels: each
// comes through bit for bit, the window stays, and the file is written as scan lines.
TEST_F(CliMerge, TiledOffsetWindowAndEveryPixelType) {
  const Imath::Box2i window({10, 5}, {73, 52});  // 64x48
  Imf::Header header(Imath::Box2i({0, 0}, {99, 59}), window);
  header.channels().insert("Z", Imf::Channel(Imf::FLOAT));
  header.channels().insert("C.R", Imf::Channel(Imf::HALF));
  header.channels().insert("id", Imf::Channel(Imf::UINT));
  header.setTileDescription(Imf::TileDescription(16, 16, Imf::ONE_LEVEL));
  header.compression() = Imf::PIZ_COMPRESSION;
  const size_t pixels = 64 * 48;
  std::vector<float> z(pixels);
  std::vector<half> c(pixels);
  std::vector<unsigned> id(pixels);
  std::mt19937 random(7);
  for (size_t i = 0; i < pixels; ++i) {
    z[i] = 2.0f + float(random() % 1000) / 100.0f;
    c[i] = half(float(random() % 4096) / 37.0f);
    id[i] = static_cast<unsigned>(random());
  }
  Imf::FrameBuffer frame;
  frame.insert("Z", Imf::Slice::Make(Imf::FLOAT, z.data(), window, sizeof(float)));
  frame.insert("C.R", Imf::Slice::Make(Imf::HALF, c.data(), window, sizeof(half)));
  frame.insert("id", Imf::Slice::Make(Imf::UINT, id.data(), window, sizeof(unsigned)));
  {
    Imf::TiledOutputFile out(p("tiled.exr").c_str(), header);
    out.setFrameBuffer(frame);
    out.writeTiles(0, out.numXTiles() - 1, 0, out.numYTiles() - 1);
  }
  const RunResult r =
      ssao({"render", p("tiled.exr"), "-o", p("out.exr"), "--merge", "--fov-x", "60"});
  expectSuccess(r);
  const auto before = rawChannels(path("tiled.exr")), after = rawChannels(path("out.exr"));
  ASSERT_EQ(after.size(), 4u);
  for (const auto& [name, channel] : before) {
    ASSERT_TRUE(after.count(name)) << name;
    EXPECT_EQ(after.at(name).first, channel.first) << name;
    EXPECT_TRUE(after.at(name).second == channel.second) << name << "'s bytes changed";
  }
  EXPECT_TRUE(after.count("SSAO.Y"));
  Imf::InputFile out(p("out.exr").c_str());
  EXPECT_EQ(out.header().dataWindow(), window);
  EXPECT_EQ(out.header().displayWindow(), header.displayWindow());
  EXPECT_EQ(out.header().compression(), Imf::PIZ_COMPRESSION);
  EXPECT_FALSE(out.header().hasTileDescription());
  // The AO sits where the plain render's does.
  expectSuccess(ssao({"render", p("tiled.exr"), "-o", p("plain.exr"), "--fov-x", "60"}));
  ChannelRequest request;
  request.depth = "SSAO.Y";
  EXPECT_EQ(readGBuffer(p("out.exr"), request).depth, readAo(path("plain.exr")).depth);
}

TEST_F(CliMerge, SequencesMergeEveryFrame) {
  for (const char* f : {"m.0001.exr", "m.0002.exr"}) {
    copyIn(kBlenderExr, f);
    copyIn(kBlenderJson, std::string(f).substr(0, 6) + ".json");
  }
  expectSuccess(ssao({"render", p("m.####.exr"), "-o", p("out.####.exr"), "--frames", "1-2",
                      "--merge", "--half"}));
  for (const char* f : {"out.0001.exr", "out.0002.exr"}) {
    const auto merged = rawChannels(path(f));
    ASSERT_TRUE(merged.count("ViewLayer.SSAO.Y")) << f;
    EXPECT_EQ(merged.at("ViewLayer.SSAO.Y").first, Imf::HALF);
    EXPECT_TRUE(merged.at("ViewLayer.Depth.Z").second ==
                rawChannels(kBlenderExr).at("ViewLayer.Depth.Z").second);
  }
}

// --- the report's wall time -------------------------------------------------------------------

TEST_F(CliRender, ReportHasWallTimesAndSaysWhetherKernelsWereWarm) {
  expectSuccess(
      ssao({"render", kBlenderExr.string(), "-o", p("out.exr"), "--report", p("r.json")}));
  const json first = readJson(path("r.json"));
  for (const char* phase :
       {"process_start", "options", "device_open", "exr_read", "camera", "effect", "exr_write"}) {
    ASSERT_TRUE(first["wall_ms"].contains(phase)) << phase << " in " << first["wall_ms"];
    EXPECT_GE(first["wall_ms"][phase].get<double>(), 0.0) << phase;
  }
  EXPECT_GT(first["total_wall_ms"].get<double>(), first["wall_ms"]["effect"].get<double>());
  EXPECT_EQ(first["effect_runs_before"], 0);
  EXPECT_TRUE(Contains(first["kernel_launch"].get<std::string>(), "first")) << first;

  expectSuccess(ssao({"render", kBlenderExr.string(), "-o", p("out.exr"), "--report", p("w.json"),
                      "--warmup", "2"}));
  const json warm = readJson(path("w.json"));
  EXPECT_EQ(warm["effect_runs_before"], 2);
  EXPECT_EQ(warm["kernel_launch"], "steady state");
  EXPECT_TRUE(warm["wall_ms"].contains("warmup"));
  // The warm-up leaves the result as it was.
  expectError(ssao({"render", kBlenderExr.string(), "-o", p("x.exr"), "--warmup", "-1"}), 2,
              "--warmup", {"x.exr"});
}

}  // namespace
}  // namespace ssao
