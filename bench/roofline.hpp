#pragma once
// Roofline bounds of the device, measured in the same run: memory bandwidth (a copy kernel) and
// the rate of the Default preset's depth-buffer gathers (bench/roofline.cl), and the bound each
// pass of the effect is held to: bytes moved / bandwidth, or gathers / gather rate.
#include <string>
#include <vector>

#include "ssao/device.hpp"
#include "sweep_configs.hpp"

namespace ssao::bench {

struct Roofline {
  double bandwidth_gbps = 0.0;            // GB/s (1e9 bytes), read + written
  double gather_rate_gps = 0.0;           // giga gathers per second
  int gather_rays = 0, gather_steps = 0;  // the pattern measured
};

// Median of `repeat` runs after `warmup`, on a width x height depth buffer (the bench frame's).
Roofline measureRoofline(Device& device, const std::vector<float>& depth, int width, int height,
                         float fov_x_deg, int warmup, int repeat);

// The lower bound on a pass's device time at a width x height frame; the kind names it:
// "memory" or "gather" (kind empty and 0 for a pass without a model).
struct PassBound {
  std::string kind;
  double ms = 0.0;
};
PassBound passBound(const std::string& pass, const SweepConfig& config, int width, int height,
                    const Roofline& roofline);

}  // namespace ssao::bench
