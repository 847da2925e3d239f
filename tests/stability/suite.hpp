#pragma once
// The stability suite: failure cases of screen-space AO, each measured per method and mode
// against ray-traced ground truth, with one threshold per (case, mode) declared in the case's
// table entry. `ssao_stability` runs them and prints one table; the ctest label `stability`
// runs it once per group.
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <tuple>
#include <vector>

#include "modes.hpp"
#include "scene/scene.hpp"
#include "scene_frame.hpp"
#include "ssao/device.hpp"
#include "ssao/effect.hpp"

namespace ssao::stability {

// A ray-traced scene: its G-buffer and ground truth, ready to feed the effect.
using Frame = testing::SceneFrame;

// Optional changes to a run: settings on top of the mode's, normals dropped, a seed.
struct RunOptions {
  std::function<void(SSAOSettings&)> settings;
  std::function<void(ConfigVars&)> vars;
  bool reconstruct_normals = false;
  unsigned seed = 0;
  bool reference = false;  // the C++ reference instead of OpenCL
};

// What every run shares: the device, one effect per size, the frames rendered so far, and the
// count of invalid output pixels per mode (non-finite, outside [0, 1], sky not exactly 1).
class Context {
 public:
  explicit Context(const std::string& device_selector);

  // The frame stored under `key`, rendered by `make` on first use.
  const Frame& frame(const std::string& key, const std::function<Frame()>& make);
  // The effect of `mode` on `frame` (Radius = the frame's AO distance), checked for validity.
  std::vector<float> run(const Frame& frame, const Mode& mode, const RunOptions& options = {});

  // NAME=VALUE settings fields or config variables applied to every run, last (ssao_stability
  // --set: what a change would do to the table). Throws ssao::Error for a bad one.
  void setOverrides(const std::vector<std::pair<std::string, std::string>>& sets);

  size_t invalidPixels(const std::string& mode) const;
  size_t runs(const std::string& mode) const;

 private:
  Device device_;
  std::map<std::tuple<int, int, bool>, std::unique_ptr<SSAOEffect>> effects_;  // w, h, reference
  std::map<std::string, Frame> frames_;
  std::map<std::string, size_t> invalid_, runs_;
  std::vector<std::pair<std::string, std::string>> overrides_;
};

// A scene of data/scenes (`name`) or of data/scenes/stability (`stability/name`).
Scene loadSuiteScene(const std::string& name);
Frame renderFrame(const Scene& scene, int width, int height, int spp);
// The frame of a scene at a size, cached in the context under the scene's name and size.
const Frame& sceneFrame(Context& context, const std::string& name, int width, int height, int spp);

enum class Bound { AtMost, AtLeast, MagnitudeAtMost };  // the last: |figure| <= threshold

struct Limit {
  std::string mode;  // a column of modes()
  double threshold;
};

// The usual columns: every method, then the default method's half scale, optimized and no blur
// (double depth needs a terrain: only where a case has one).
std::vector<Limit> everyMode(double ssm_default, double ssm_hq, double ssm_gtao, double half_scale,
                             double optimized, double no_blur);

// One row of the table: a figure, measured in each mode it lists, against that mode's threshold.
struct Case {
  std::string group;   // the ctest test that runs it, e.g. "temporal"
  std::string name;    // e.g. "stairs, 0.4 px/frame"
  std::string figure;  // what the number is, e.g. "mean |ΔAO| / mean |Δtruth|"
  Bound bound;
  std::vector<Limit> limits;
  std::function<double(Context&, const Mode&)> measure;
  std::string note =
      "";  // what the figures show, for docs/ROBUSTNESS.md (no numbers: they are the table's)
};

// Every case, grouped (each file of case_*.cpp adds one group).
std::vector<Case> allCases();
std::vector<Case> discontinuityCases();
std::vector<Case> thinOccluderCases();
std::vector<Case> grazingCases();
std::vector<Case> screenEdgeCases();
std::vector<Case> farFieldCases();
std::vector<Case> temporalCases();
std::vector<Case> noiseCases();
std::vector<Case> resolutionCases();
std::vector<Case> extremeCases();
// Runs every mode once on a small frame, so that the kernel cache holds their programs before
// the groups, run side by side, would each build them (some 10 s a program on PoCL).
void buildEveryMode(Context& context);
// The validity of every run made before it (non-finite, out of range, sky not 1): last.
Case validityCase(const std::string& group);

}  // namespace ssao::stability
