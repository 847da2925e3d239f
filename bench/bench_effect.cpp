// Device time of the SSAO effect per kernel: median of repeated runs after warm-up, from OpenCL
// profiling events, on an analytic frame (a sphere and a box-like crease on a floor). With
// --reference it also times the scalar C++ reference on the same frame and prints the ratio.
//
//   ssao_bench [--width 1920] [--height 1080] [--repeat 15] [--warmup 3] [--device SUBSTRING]
//              [--preset NAME] [--set NAME=VALUE ...] [--reference]
// --preset and --set choose the settings and config variables exactly as `ssao render` does
// (ssao::configure): the preset defaults to the method of r_ssao_method. The frame's floor
// doubles as its terrain for r_double_depth_ssao.
#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <iomanip>
#include <iostream>
#include <map>
#include <string>
#include <vector>

#include "analytic_scene.hpp"
#include "ssao/device.hpp"
#include "ssao/effect.hpp"
#include "ssao/error.hpp"

namespace {

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const size_t m = v.size() / 2;
  return v.size() % 2 ? v[m] : 0.5 * (v[m - 1] + v[m]);
}

// A floor with two walls and two spheres; with floor_only, the floor alone (as "terrain").
ssao::testing::AnalyticScene benchScene(bool floor_only) {
  using namespace ssao::testing;
  AnalyticScene scene;
  scene.planes.push_back({{0, 0, 0}, {0, 1, 0}});  // floor
  if (floor_only) return scene;
  scene.planes.push_back({{0, 0, -4}, {0, 0, 1}, {0, 0, 0, 0}});  // back wall
  scene.planes.push_back({{-3, 0, 0}, {1, 0, 0}, {0, 0, 0, 0}});  // side wall
  scene.spheres.push_back({{0, 1, 0}, 1.0f});
  scene.spheres.push_back({{2, 0.5f, 1}, 0.5f});
  return scene;
}

// Per-kernel medians (kernels with the same name in one frame are summed first).
std::map<std::string, double> timeEffect(ssao::SSAOEffect& effect, const ssao::FrameInput& frame,
                                         const ssao::SSAOSettings& settings,
                                         const ssao::ConfigVars& vars, int warmup, int repeat,
                                         std::vector<double>* totals) {
  std::map<std::string, std::vector<double>> samples;
  for (int i = 0; i < warmup + repeat; ++i) {
    effect.RenderSSAOEffect(frame, settings, vars);
    effect.BlurSSAO(settings);
    std::map<std::string, double> frame_ms;
    double total = 0.0;
    for (const auto& t : effect.timings()) {
      frame_ms[t.name] += t.device_ms;
      total += t.device_ms;
    }
    if (i < warmup) continue;
    for (const auto& [name, ms] : frame_ms) samples[name].push_back(ms);
    totals->push_back(total);
  }
  std::map<std::string, double> out;
  for (auto& [name, v] : samples) out[name] = median(v);
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  int width = 1920, height = 1080, repeat = 15, warmup = 3;
  std::string device_selector, preset;
  bool with_reference = false;
  std::vector<std::pair<std::string, std::string>> sets;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&]() -> std::string {
      if (i + 1 >= argc) {
        std::cerr << "ssao_bench: " << a << " needs a value\n";
        std::exit(2);
      }
      return argv[++i];
    };
    if (a == "--width")
      width = std::atoi(next().c_str());
    else if (a == "--height")
      height = std::atoi(next().c_str());
    else if (a == "--repeat")
      repeat = std::max(1, std::atoi(next().c_str()));
    else if (a == "--warmup")
      warmup = std::max(0, std::atoi(next().c_str()));
    else if (a == "--device")
      device_selector = next();
    else if (a == "--preset")
      preset = next();
    else if (a == "--reference")
      with_reference = true;
    else if (a == "--set") {
      const std::string v = next();
      const size_t eq = v.find('=');
      if (eq == std::string::npos) {
        std::cerr << "ssao_bench: --set expects NAME=VALUE\n";
        return 2;
      }
      sets.emplace_back(v.substr(0, eq), v.substr(eq + 1));
    } else {
      std::cerr << "ssao_bench: unknown option " << a << "\n";
      return 2;
    }
  }
  ssao::EffectConfig config;
  try {
    config = ssao::configure(preset, sets);
  } catch (const std::exception& e) {
    std::cerr << "ssao_bench: " << e.what() << "\n";
    return 2;
  }
  const ssao::SSAOSettings& settings = config.settings;
  const ssao::ConfigVars& vars = config.vars;
  try {
    const ssao::Camera camera = ssao::testing::lookAt({2.5f, 2.5f, 6.0f}, {0, 0.8f, 0}, 70.0f);
    const auto g = ssao::testing::renderGBuffer(benchScene(false), camera, width, height);
    const auto terrain = ssao::testing::renderGBuffer(benchScene(true), camera, width, height);
    ssao::FrameInput frame;
    frame.width = width;
    frame.height = height;
    frame.depth = g.depth.data();
    frame.normals = g.normals.data();
    frame.camera = camera;
    frame.terrain_depth = terrain.depth.data();

    ssao::Device device(device_selector);
    auto effect = ssao::makeOpenCLEffect(device, width, height);
    std::vector<double> totals;
    const auto per_kernel = timeEffect(*effect, frame, settings, vars, warmup, repeat, &totals);
    const double total = median(totals);
    std::cout << "device: " << effect->deviceName() << "\n"
              << "frame: " << width << "x" << height << ", preset " << config.preset
              << ", median of " << repeat << " after " << warmup
              << " warm-up (OpenCL profiling events)\n";
    std::cout << "config:";
    for (const auto& v : ssao::configVarValues(vars)) std::cout << " " << v.name << "=" << v.value;
    std::cout << "\n";
    std::cout << std::fixed << std::setprecision(2);
    for (const auto& [name, ms] : per_kernel)
      std::cout << "  " << std::setw(8) << name << "  " << ms << " ms\n";
    std::cout << "  total     " << total << " ms\n";

    if (with_reference) {
      auto reference = ssao::makeReferenceEffect(width, height);
      std::vector<double> ref_totals;
      timeEffect(*reference, frame, settings, vars, 0, 3, &ref_totals);
      const double ref = median(ref_totals);
      std::cout << "reference (scalar C++, host wall clock, median of 3): " << ref << " ms, "
                << std::setprecision(1) << ref / total << "x the OpenCL device time\n";
    }
  } catch (const std::exception& e) {
    std::cerr << "ssao_bench: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
