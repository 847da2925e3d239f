#pragma once
// Roofline bounds of the device, measured in the same run: memory bandwidth (a copy kernel) and
// the rate of the Default preset's depth-buffer gathers (bench/roofline.cl), and the bound each
// pass of the effect is held to: bytes moved / bandwidth, or gathers / gather rate.
#include <map>
#include <string>
#include <vector>

#include "ssao/device.hpp"
#include "ssao/effect.hpp"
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

// The lower bound on a pass's device time: bytes moved / bandwidth, or gathers / gather rate,
// from the cost in the pass's descriptor (frame/passes.hpp); the kind names it: "memory" or
// "gather" (kind empty and 0 for a pass without a model). By pass name, for the passes of
// `config` on `frame`; passes of one name add up.
struct PassBound {
  std::string kind;
  double ms = 0.0;
};
std::map<std::string, PassBound> passBounds(const FrameInput& frame, const SweepConfig& config,
                                            const Roofline& roofline);

}  // namespace ssao::bench
