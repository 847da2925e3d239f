// Device time of the SSAO effect per kernel: median of repeated runs after warm-up, from OpenCL
// profiling events, on an analytic frame (a sphere and a box-like crease on a floor). With
// --reference it also times the scalar C++ reference on the same frame and prints the ratio.
//
//   ssao_bench [--width 1920] [--height 1080] [--input FILE.exr] [--repeat 15] [--warmup 3]
//              [--device SUBSTRING] [--preset NAME] [--set NAME=VALUE ...] [--reference]
// --preset and --set choose the settings and config variables exactly as `ssao render` does
// (ssao::configure): the preset defaults to the method of r_ssao_method. The frame's floor
// doubles as its terrain for r_double_depth_ssao. --input FILE.exr times a G-buffer of one's
// own instead, at its size, with its camera found as `ssao render` finds it.
#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <iomanip>
#include <iostream>
#include <map>
#include <string>
#include <vector>

#include "bench_frame.hpp"
#include "ssao/camera_source.hpp"
#include "ssao/device.hpp"
#include "ssao/effect.hpp"
#include "ssao/error.hpp"
#include "ssao/frame_io.hpp"

namespace {

// Per-pass medians.
std::map<std::string, double> passMedians(const ssao::bench::FrameSamples& samples) {
  std::map<std::string, double> out;
  for (const auto& [name, v] : samples.passes) out[name] = ssao::bench::median(v);
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  int width = 1920, height = 1080, repeat = 15, warmup = 3;
  std::string device_selector, preset, input;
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
    else if (a == "--input")
      input = next();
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
    ssao::bench::BenchFrame bench;
    if (input.empty()) {
      bench = ssao::bench::benchFrame(width, height);
    } else {
      bench.gbuffer = ssao::readFrame(input, {});
      bench.camera = ssao::resolveCamera({}, input, bench.gbuffer).camera;
      width = bench.width = bench.gbuffer.width;
      height = bench.height = bench.gbuffer.height;
    }
    const ssao::FrameInput frame = bench.input();

    ssao::Device device(device_selector);
    auto effect = ssao::makeOpenCLEffect(device, width, height);
    const auto samples = ssao::bench::timeEffect(*effect, frame, settings, vars, warmup, repeat);
    const auto per_kernel = passMedians(samples);
    const double total = ssao::bench::median(samples.totals);
    std::cout << "device: " << effect->deviceName() << "\n"
              << "frame: " << (input.empty() ? "" : input + ", ") << width << "x" << height
              << ", preset " << config.preset << ", median of " << repeat << " after " << warmup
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
      const double ref = ssao::bench::median(
          ssao::bench::timeEffect(*reference, frame, settings, vars, 0, 3).totals);
      std::cout << "reference (scalar C++, host wall clock, median of 3): " << ref << " ms, "
                << std::setprecision(1) << ref / total << "x the OpenCL device time\n";
    }
  } catch (const std::exception& e) {
    std::cerr << "ssao_bench: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
