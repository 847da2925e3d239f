// Speed against accuracy of the effect's configurations, in one run on one device:
//
//   ssao_sweep [--quick] [--out DIR] [--device SUBSTRING] [--data DATA_DIR] [--list]
//
// For every configuration of sweep_configs.cpp: the device time of each pass on the bench frame
// (1920x1080, median/min/max of 7 after 2 warm-ups, OpenCL profiling events) against the
// roofline of the same device (roofline.cpp), and the RMSE and MAE_open against the ground truth
// of every scene of DATA_DIR/scenes (640x360, 256 spp, cached in DIR/cache). Also the C++
// reference path for the presets (640x360, one run, scaled by pixel count) and the scaling with
// resolution and with rays x steps. Writes DIR/sweep.csv, sweep.json and the charts
// pareto, passes and scaling (.png, .svg); prints a summary. --quick: a handful of
// configurations on small frames, for the test suite.
#include <ctime>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <string>
#include <vector>

#include "bench_frame.hpp"
#include "ground_truth.hpp"
#include "progress.hpp"
#include "roofline.hpp"
#include "ssao/device.hpp"
#include "ssao/effect.hpp"
#include "sweep_accuracy.hpp"
#include "sweep_charts.hpp"
#include "sweep_output.hpp"
#include "sweep_timing.hpp"

namespace {

namespace fs = std::filesystem;
using namespace ssao::bench;

struct Options {
  bool quick = false;
  bool list = false;
  fs::path out = SSAO_BENCH_OUT_DIR;
  fs::path data = SSAO_DATA_DIR;
  std::string device;
};

struct Size {
  int width, height;
};

// What --quick changes.
struct Plan {
  Size time, accuracy, reference;
  std::vector<Size> scaling;
  int warmup, repeat, spp;
};

Plan planFor(bool quick) {
  if (quick)
    return {{320, 180}, {160, 90}, {160, 90}, {{160, 90}, {320, 180}, {640, 360}}, 1, 3, 16};
  return {{1920, 1080},
          {640, 360},
          {640, 360},
          {{640, 360}, {1280, 720}, {1920, 1080}, {3840, 2160}},
          2,
          7,
          256};
}

const char* kUsage =
    "usage: ssao_sweep [--quick] [--out DIR] [--device SUBSTRING] [--data DATA_DIR] [--list]\n"
    "  Times every configuration of the method table on the bench frame, measures its error\n"
    "  against the ground truth of DATA_DIR/scenes, and writes sweep.csv, sweep.json and the\n"
    "  charts pareto, passes, scaling (.png, .svg) into DIR (default bench/out).\n"
    "  --quick: a handful of configurations on small frames (seconds).\n"
    "  --list: print the names of the configurations, one a line, and exit.\n";

bool parse(int argc, char** argv, Options& o) {
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&]() -> std::string {
      if (i + 1 >= argc) throw std::runtime_error(a + " needs a value");
      return argv[++i];
    };
    if (a == "--quick")
      o.quick = true;
    else if (a == "--out")
      o.out = next();
    else if (a == "--list")
      o.list = true;
    else if (a == "--device")
      o.device = next();
    else if (a == "--data")
      o.data = next();
    else if (a == "--help" || a == "-h") {
      std::cout << kUsage;
      return false;
    } else
      throw std::runtime_error("unknown option " + a);
  }
  return true;
}

std::string now() {
  const std::time_t t = std::time(nullptr);
  char text[64];
  std::strftime(text, sizeof text, "%Y-%m-%d %H:%M %Z", std::localtime(&t));
  return text;
}

// The presets the reference path and the resolution scaling run: each method's own instance at
// full resolution (SSM_GTAO at its default quality).
bool isMethodPreset(const SweepConfig& c) {
  return !c.preset.empty() && !c.vars.r_half_scale_ssao && !c.vars.r_optimized_ssao &&
         c.vars.r_gtao_quality == ssao::ConfigVars{}.r_gtao_quality;
}

void timeReference(SweepResult& r, const Plan& plan, Progress& progress) {
  const BenchFrame frame = benchFrame(plan.reference.width, plan.reference.height);
  auto effect = ssao::makeReferenceEffect(frame.width, frame.height);
  for (const ConfigResult& c : r.configs) {
    if (!isMethodPreset(c.config)) continue;
    progress.step("reference path " + c.config.name);
    ReferenceTime t;
    t.preset = c.config.preset;
    t.width = frame.width;
    t.height = frame.height;
    t.ms =
        median(timeEffect(*effect, frame.input(), c.config.settings, c.config.vars, 0, 1).totals);
    t.scaled_ms = t.ms * (double(r.width) * r.height) / (double(t.width) * t.height);
    t.ratio = t.scaled_ms / c.total_ms;
    r.reference.push_back(t);
  }
}

void timeScaling(SweepResult& r, ssao::Device& device, const Plan& plan, Progress& progress) {
  std::vector<ScalingSeries> series;
  std::vector<const SweepConfig*> configs;
  for (const ConfigResult& c : r.configs) {
    const ssao::Method& m = ssao::methodFor(c.config.vars.r_ssao_method);
    if (isMethodPreset(c.config) &&
        (&m == &defaultMethod() || m.algorithm == ssao::Algorithm::Horizon)) {
      configs.push_back(&c.config);
      series.push_back({c.config.method, {}, {}, {}});
    }
  }
  for (const Size& size : plan.scaling) {
    const BenchFrame frame = benchFrame(size.width, size.height);
    auto effect = ssao::makeOpenCLEffect(device, size.width, size.height);
    for (size_t i = 0; i < configs.size(); ++i) {
      progress.step("scaling " + configs[i]->name + " " + std::to_string(size.width) + "x" +
                    std::to_string(size.height));
      const auto s = timeEffect(*effect, frame.input(), configs[i]->settings, configs[i]->vars,
                                plan.warmup, plan.repeat);
      series[i].x.push_back(double(size.width) * size.height);
      series[i].ms.push_back(median(s.totals));
    }
  }
  for (ScalingSeries& s : series) s.fit = fitPowerLaw(s.x, s.ms);
  r.pixel_scaling = series;

  ScalingSeries total{"total", {}, {}, {}}, raycast{"raycast", {}, {}, {}};
  for (const ConfigResult& c : r.configs) {
    if (!c.config.ray_grid) continue;
    const double x = c.config.gathers_per_pixel();
    total.x.push_back(x), total.ms.push_back(c.total_ms);
    raycast.x.push_back(x), raycast.ms.push_back(c.passMs("raycast"));
  }
  total.fit = fitPowerLaw(total.x, total.ms);
  raycast.fit = fitPowerLaw(raycast.x, raycast.ms);
  r.ray_scaling = {total, raycast};
}

void printSummary(const SweepResult& r) {
  std::cout << std::fixed << "device: " << r.device << "\ndate: " << r.date << "\n"
            << "timing: " << r.width << "x" << r.height << ", median of " << r.repeat << " after "
            << r.warmup << " warm-up; accuracy: " << r.accuracy_width << "x" << r.accuracy_height
            << ", " << r.spp << " spp, " << r.scenes.size() << " scenes\n"
            << std::setprecision(2) << "roofline: copy " << r.roofline.bandwidth_gbps
            << " GB/s, depth gathers (" << r.roofline.gather_rays << "x" << r.roofline.gather_steps
            << ") " << r.roofline.gather_rate_gps << " G/s\n"
            << std::setprecision(4) << "no AO: mean RMSE " << r.no_ao.mean_rmse << "\n\n";
  std::cout << "| preset | configuration | ms | mean RMSE | mean MAE_open | roofline fraction | "
               "reference path |\n|---|---|---|---|---|---|---|\n";
  for (const ConfigResult& c : r.configs) {
    if (c.config.preset.empty()) continue;
    std::string ref = "–";
    for (const ReferenceTime& t : r.reference)
      if (t.preset == c.config.preset) {
        std::ostringstream s;
        s << std::fixed << std::setprecision(0) << t.scaled_ms << " ms (" << std::setprecision(1)
          << t.ratio << "x)";
        ref = s.str();
      }
    std::cout << "| " << c.config.preset << " | " << c.config.name << " | " << std::setprecision(1)
              << c.total_ms << " | " << std::setprecision(4) << c.accuracy.mean_rmse << " | "
              << c.accuracy.mean_mae_open << " | " << std::setprecision(2)
              << c.bound_ms / c.total_ms << " | " << ref << " |\n";
  }
  std::cout << "\nscaling (ms = a x^b):\n" << std::setprecision(3);
  for (const ScalingSeries& s : r.pixel_scaling)
    std::cout << "  " << s.name << " against pixels: b = " << s.fit.exponent << "\n";
  for (const ScalingSeries& s : r.ray_scaling)
    std::cout << "  " << s.name << " against rays x steps: b = " << s.fit.exponent << "\n";
  std::cout << "\nPareto front (total ms, mean RMSE):\n";
  for (const ConfigResult* c : paretoFront(r.configs))
    std::cout << "  " << c->config.name << "  " << std::setprecision(1) << c->total_ms << " ms  "
              << std::setprecision(4) << c->accuracy.mean_rmse << "\n";
}

int sweep(const Options& o) {
  const Plan plan = planFor(o.quick);
  const auto configs = sweepConfigs(o.quick);
  const auto scenes = sceneFiles(o.data / "scenes");
  size_t extra = 0;
  for (const SweepConfig& c : configs) extra += isMethodPreset(c);  // reference path runs
  Progress progress(static_cast<int>(1 + 2 * configs.size() + scenes.size() + extra +
                                     2 * plan.scaling.size() + 1));
  fs::create_directories(o.out);

  SweepResult r;
  ssao::Device device(o.device);
  r.device = device.info().platform + " / " + device.info().name;
  r.date = now();
  r.quick = o.quick;
  r.width = plan.time.width, r.height = plan.time.height;
  r.warmup = plan.warmup, r.repeat = plan.repeat;
  r.accuracy_width = plan.accuracy.width, r.accuracy_height = plan.accuracy.height;
  r.spp = plan.spp;

  const BenchFrame frame = benchFrame(r.width, r.height);
  progress.step("roofline");
  r.roofline = measureRoofline(device, frame.gbuffer.depth, r.width, r.height,
                               frame.camera.fov_x_deg, plan.warmup, plan.repeat);
  auto effect = ssao::makeOpenCLEffect(device, r.width, r.height);
  for (const SweepConfig& c : configs) {
    progress.step("timing " + c.name);
    r.configs.push_back(timeConfig(*effect, frame, c, plan.warmup, plan.repeat, r.roofline));
  }

  std::vector<TruthFrame> truth;
  for (const fs::path& scene : scenes) {
    progress.step("ground truth " + scene.stem().string());
    truth.push_back(
        truthFrame(scene, o.out / "cache", plan.accuracy.width, plan.accuracy.height, plan.spp));
    r.scenes.push_back(truth.back().name);
  }
  r.no_ao = noAoAccuracy(truth);
  auto small = ssao::makeOpenCLEffect(device, plan.accuracy.width, plan.accuracy.height);
  for (ConfigResult& c : r.configs) {
    progress.step("accuracy " + c.config.name);
    c.accuracy = measureAccuracy(*small, truth, c.config);
  }
  markParetoFront(r.configs);

  timeReference(r, plan, progress);
  timeScaling(r, device, plan, progress);

  progress.step("writing " + o.out.string());
  writeCsv(r, o.out / "sweep.csv");
  writeJson(r, o.out / "sweep.json");
  writeCharts(r, o.out);
  progress.finish();
  printSummary(r);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  Options options;
  try {
    if (!parse(argc, argv, options)) return 0;
  } catch (const std::exception& e) {
    std::cerr << "ssao_sweep: " << e.what() << "\n" << kUsage;
    return 2;
  }
  try {
    if (options.list) {
      for (const SweepConfig& c : sweepConfigs(options.quick)) std::cout << c.name << "\n";
      return 0;
    }
    return sweep(options);
  } catch (const std::exception& e) {
    std::cerr << "\nssao_sweep: " << e.what() << "\n";
    return 1;
  }
}
