#pragma once
// The configurations ssao_sweep measures, derived from the method table: every method (SSM_GTAO
// at each r_gtao_quality) x r_half_scale_ssao x r_optimized_ssao x BlurPassCount, plus a grid of
// ray and step counts (r_ssao_ray_count, r_ssao_step_count) for the default method.
#include <string>
#include <vector>

#include "ssao/method.hpp"
#include "ssao/settings.hpp"
#include "ssao/vars.hpp"

namespace ssao::bench {

struct SweepConfig {
  std::string name;    // unique, e.g. "default+half/b1", "gtao-high/b2", "default-r4s6/b1"
  std::string method;  // the method's preset name, with its quality for SSM_GTAO
  std::string preset;  // non-empty for the presets of the passes chart: "Default", "GTAO low"...
  ConfigVars vars;
  SSAOSettings settings;          // the method's instance with the configuration's BlurPassCount
  bool ray_grid = false;          // a point of the rays x steps scaling (full resolution, own blur)
  int gathers_per_pixel() const;  // depth-buffer gathers of the AO pass, per work pixel
};

// quick: a handful (the presets Default, HQ, GTAO medium, half, optimized and two ray grid
// points).
std::vector<SweepConfig> sweepConfigs(bool quick);

// The default method (r_ssao_method's default value) and the name of a method's row.
const Method& defaultMethod();
std::string methodLabel(const Method& method, int gtao_quality);

}  // namespace ssao::bench
