#pragma once
// What ssao_sweep measured: per configuration its pass times and accuracy, the roofline, the
// reference path and the scaling series; and the two analyses of them (the Pareto front of mean
// RMSE against total time, power-law fits).
#include <string>
#include <vector>

#include "roofline.hpp"
#include "sweep_accuracy.hpp"
#include "sweep_configs.hpp"

namespace ssao::bench {

struct PassTime {
  std::string name;
  double median_ms = 0.0, min_ms = 0.0, max_ms = 0.0;
  PassBound bound;
};

struct ConfigResult {
  SweepConfig config;
  std::vector<PassTime> passes;                                   // in the order they ran
  double total_ms = 0.0, total_min_ms = 0.0, total_max_ms = 0.0;  // per frame: median, min, max
  double bound_ms = 0.0;                                          // the sum of the passes' bounds
  Accuracy accuracy;
  bool pareto = false;
  double passMs(const std::string& pass) const;  // median; 0 when the pass does not run
};

struct PowerLaw {
  double prefactor = 0.0, exponent = 0.0;  // y = prefactor * x^exponent
};
// Least squares on log y against log x.
PowerLaw fitPowerLaw(const std::vector<double>& x, const std::vector<double>& y);

struct ScalingSeries {
  std::string name;
  std::vector<double> x;   // pixels, or rays x steps
  std::vector<double> ms;  // median total (or pass) device time
  PowerLaw fit;
};

struct ReferenceTime {
  std::string preset;
  int width = 0, height = 0;  // where it ran
  double ms = 0.0;            // host wall clock, one run
  double scaled_ms = 0.0;     // scaled by pixel count to the timing frame
  double ratio = 0.0;         // scaled_ms / the OpenCL device time of the preset
};

struct SweepResult {
  std::string device, date;
  bool quick = false;
  int width = 0, height = 0, warmup = 0, repeat = 0;     // timing
  int accuracy_width = 0, accuracy_height = 0, spp = 0;  // accuracy
  std::vector<std::string> scenes;
  Accuracy no_ao;
  Roofline roofline;
  std::vector<ConfigResult> configs;
  std::vector<ReferenceTime> reference;
  std::vector<ScalingSeries> pixel_scaling, ray_scaling;
  std::vector<std::string> passNames() const;  // every pass that ran, in a first-seen order
};

// Marks the configurations no other is both faster than and at most as wrong as (total ms,
// mean RMSE): the lower-left frontier.
void markParetoFront(std::vector<ConfigResult>& configs);
// The front, by increasing time.
std::vector<const ConfigResult*> paretoFront(const std::vector<ConfigResult>& configs);

}  // namespace ssao::bench
